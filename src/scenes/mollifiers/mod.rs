//! Scene `mollifiers`: point particles (eq. 40) and smoothed particles
//! (eq. 45) approximating a function on a lattice of spacing h with core
//! eps, and the error bound of eq. 46, C1 eps^r + C2 (h/eps)^m eps: order r
//! while particles overlap, breakdown once h/eps passes 1.

mod figure;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::kernels::approximation::{l2_error_1d, Smoothing};
use crate::kernels::{Convention, Mollifier};
use crate::numerics::fit::log_log_slope;
use crate::render::Figure;

const FUNCTIONS: &[(&str, &str)] = &[
    ("bump", "Gaussian bump e^(-4|x|^2)"),
    ("sine", "sine sin(pi x)"),
    ("kink", "kink max(0, 1 - |x|)"),
];
const MOLLIFIERS: &[(&str, &str)] = &[
    ("gaussian", "Gaussian (r = 2)"),
    ("high_order_gaussian", "high-order Gaussian (r = 4)"),
    ("algebraic", "algebraic (r = 3, 2-D only)"),
];
const DIMENSIONS: &[(&str, &str)] = &[("1", "one dimension"), ("2", "two dimensions")];

static PARAMS: [ParamSpec; 5] = [
    ParamSpec::choice("function", "function", "bump", FUNCTIONS).help("The field the particles carry."),
    ParamSpec::choice("mollifier", "mollifier", "gaussian", MOLLIFIERS)
        .help("zeta in the notes' convention (2 pi)^(-d/2) e^(-rho^2/2); the algebraic kernel is 2-D only (it switches to 2-D)."),
    ParamSpec::number("h", "particle spacing h", "0.1", 0.01, 1.0).log().help("The lattice spacing of the particles."),
    ParamSpec::number("eps", "core size eps", "0.2", 0.01, 1.0).log().help("The mollifier's width: overlap needs h/eps below ~1."),
    ParamSpec::choice("dimension", "dimension", "1", DIMENSIONS).help("1-D curves, or a 2-D field."),
];

pub const SPEC: SceneSpec = SceneSpec {
    name: "mollifiers",
    title: "Mollifiers",
    lesson: "Point and smoothed particle approximations, moment conditions, and the overlap condition h/eps < 1.",
    try_this: "",
    units: "",
    notes: "ch.2 sec.2.1-2.3",
    params: &PARAMS,
    thumbnail: (0, 0),
    speed: 1,
    settle: super::nothing_to_settle,
    build: |p| Box::new(Mollifiers::new(p)),
};

/// h/eps ratios of the error sweep, and its core sizes.
pub const RATIOS: [f64; 4] = [0.25, 0.5, 1.0, 2.0];
pub const SWEEP_EPS: [f64; 9] = [0.5, 0.35, 0.25, 0.18, 0.125, 0.09, 0.0625, 0.045, 0.03];
/// The window the 1-D error is measured over.
const WINDOW: f64 = 1.5;

pub fn function(name: &str) -> fn(f64) -> f64 {
    match name {
        "sine" => |x| libm::sin(std::f64::consts::PI * x),
        "kink" => |x| (1.0 - x.abs()).max(0.0),
        _ => |x| libm::exp(-4.0 * x * x),
    }
}

pub struct Mollifiers {
    u: fn(f64) -> f64,
    smoothing: Smoothing,
    h: f64,
    dimension: u32,
    /// L2 errors of the sweep, [ratio][eps], NaN until computed.
    sweep: Vec<Vec<f64>>,
    next: usize,
}

impl Mollifiers {
    pub fn new(p: &Params) -> Self {
        let mollifier = match p.choice("mollifier") {
            "high_order_gaussian" => Mollifier::HighOrderGaussian,
            "algebraic" => Mollifier::Algebraic,
            _ => Mollifier::Gaussian,
        };
        let dimension = if mollifier == Mollifier::Algebraic {
            2
        } else {
            p.choice("dimension").parse().unwrap_or(1)
        };
        Mollifiers {
            u: function(p.choice("function")),
            smoothing: Smoothing {
                mollifier,
                eps: p.number("eps"),
                convention: Convention::Notes,
            },
            h: p.number("h"),
            dimension,
            sweep: vec![vec![f64::NAN; SWEEP_EPS.len()]; RATIOS.len()],
            next: 0,
        }
    }

    /// The 1-D sweep uses the Gaussian when the algebraic (2-D) kernel is chosen.
    fn sweep_smoothing(&self, eps: f64) -> Smoothing {
        let mollifier = match self.smoothing.mollifier {
            Mollifier::Algebraic => Mollifier::Gaussian,
            m => m,
        };
        Smoothing {
            mollifier,
            eps,
            ..self.smoothing
        }
    }

    fn total_jobs() -> usize {
        RATIOS.len() * SWEEP_EPS.len()
    }

    /// The slope of the error against eps at h/eps = 0.25 (the smoothing term).
    fn fitted_order(&self) -> f64 {
        let pts: Vec<(f64, f64)> = SWEEP_EPS
            .iter()
            .copied()
            .zip(self.sweep[0].iter().copied())
            .skip(3)
            .collect();
        log_log_slope(&pts)
    }
}

impl Scene for Mollifiers {
    /// Nothing moves: the scene is a function of its parameters.
    fn step(&mut self) -> Result<(), String> {
        Ok(())
    }

    fn work(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> Option<f64> {
        let total = Self::total_jobs();
        if self.next >= total {
            return None;
        }
        let begin = clock();
        while self.next < total && clock() - begin < budget_ms {
            let (r, e) = (self.next / SWEEP_EPS.len(), self.next % SWEEP_EPS.len());
            let eps = SWEEP_EPS[e];
            self.sweep[r][e] = l2_error_1d(
                &self.u,
                self.sweep_smoothing(eps),
                RATIOS[r] * eps,
                WINDOW,
                300,
            );
            self.next += 1;
        }
        (self.next < total).then(|| self.next as f64 / total as f64)
    }

    fn observables(&self) -> Vec<Observable> {
        let mut out = vec![
            Observable::legacy(
                "h_over_eps",
                "h / eps (overlap needs < 1)",
                self.h / self.smoothing.eps,
            ),
            Observable::legacy(
                "order",
                "mollifier order r",
                self.smoothing.mollifier.order() as f64,
            ),
            Observable::legacy(
                "l2_error",
                "L2 error of the smoothed approximation",
                figure::current_error(self),
            ),
        ];
        if self.next >= Self::total_jobs() {
            out.push(Observable::legacy(
                "fitted_order",
                "fitted slope in eps at h/eps = 0.25",
                self.fitted_order(),
            ));
        }
        out.push(Observable::legacy(
            "sweep_progress",
            "error sweep progress",
            self.next as f64 / Self::total_jobs() as f64,
        ));
        out
    }

    fn series(&self) -> Vec<Series> {
        let mut columns = vec!["eps".to_string()];
        columns.extend(RATIOS.iter().map(|r| format!("error_h_over_eps_{r}")));
        let rows = (0..SWEEP_EPS.len())
            .map(|e| {
                std::iter::once(SWEEP_EPS[e])
                    .chain(RATIOS.iter().enumerate().map(|(r, _)| self.sweep[r][e]))
                    .collect()
            })
            .collect();
        vec![
            Series {
                name: "error_sweep".into(),
                columns,
                rows,
            },
            figure::profile_series(self),
        ]
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }
}
