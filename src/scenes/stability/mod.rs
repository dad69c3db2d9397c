//! Scene `stability`: stability regions in the z = alpha dt plane, the
//! model problem's trajectory, and the oscillator's amplification matrix
//! (notes ch.1 sec.5).

pub(crate) mod figure;
pub mod loaded;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::integrators::catalogue::options;
use crate::numerics::Complex;
use crate::render::Figure;
use crate::stability::axes::extent_along;
use crate::stability::geometry;
use crate::stability::model_problem::{exact, Trajectory};
use crate::stability::oscillator::{
    eigenvalues, frequency_ratio, leapfrog_amplification_matrix, spectral_radius,
};
use crate::stability::region::{is_stable, max_root_modulus};
use crate::stability::{characteristic, CharPoly, Scheme, SCHEMES};
use std::collections::VecDeque;

/// The schemes whose regions are drawn: every one with a model form.
const SCHEME_OPTIONS: [(&str, &str); SCHEMES.len()] = options(SCHEMES);

use super::integrators::{
    ProblemChoice, AMPLITUDE, DAMPING, ECCENTRICITY, ENERGY, PROBLEM, STIFFNESS,
};
use loaded::{Loaded, Points, AT_T, POINTS};

static PARAMS: [ParamSpec; 13] = [
    ParamSpec::set("scheme", "schemes", "euler,ab2,rk4", &SCHEME_OPTIONS)
        .aliases(&[("leapfrog", "two_step_leapfrog")])
        .help("Schemes whose stability regions and trajectories are shown."),
    ParamSpec::number("alpha_re", "Re alpha", "-1", -20.0, 20.0)
        .unit("1/time")
        .help("Real part of alpha in dx/dt = alpha x: decay (< 0) or growth (> 0)."),
    ParamSpec::number("alpha_im", "Im alpha", "2", -20.0, 20.0)
        .unit("1/time")
        .help("Imaginary part of alpha: the oscillation frequency of the exact solution."),
    ParamSpec::number("dt", "time step dt", "0.5", 1e-3, 10.0)
        .log()
        .unit("time")
        .help("The time step: z = alpha dt moves along a ray as dt grows."),
    ParamSpec::number("omega_dt", "Omega dt", "1", 0.0, 3.0)
        .help("Oscillator x'' = -Omega^2 x under leapfrog/Verlet: stable up to Omega dt = 2."),
    POINTS,
    PROBLEM,
    ECCENTRICITY,
    AMPLITUDE,
    ENERGY,
    DAMPING,
    STIFFNESS,
    AT_T,
];

pub const SPEC: SceneSpec = SceneSpec {
    name: "stability",
    title: "Stability regions",
    lesson: "Where z = alpha dt must lie for a scheme not to blow up, and why leapfrog needs Omega dt <= 2.",
    try_this: "Drag the black point z = αδt out of a shaded region, or raise δt, and press Play: that scheme's |x_n| leaves the exact line and grows without bound. Then move Ω δt past 2 and watch the Verlet eigenvalues leave the unit circle.",
    units: "",
    notes: "ch.1 sec.5",
    params: &PARAMS,
    thumbnail: (0, 0),
    speed: 1,
    settle: super::nothing_to_settle,
    build: |p| Box::new(Stability::new(p)),
};

/// How many trajectory points are kept for the plot and the series.
const HISTORY: usize = 4000;

/// One selected scheme: its polynomial and its trajectory on the model problem.
struct Track {
    scheme: Scheme,
    cp: CharPoly,
    trajectory: Trajectory,
    history: VecDeque<(u64, Complex)>,
}

pub struct Stability {
    tracks: Vec<Track>,
    /// A real problem's z = lambda dt, when the points choice asks for it.
    loaded: Option<Loaded>,
    points: Points,
    problem: ProblemChoice,
    alpha: Complex,
    dt: f64,
    omega_dt: f64,
}

impl Stability {
    pub fn new(p: &Params) -> Self {
        let alpha = Complex::new(p.number("alpha_re"), p.number("alpha_im"));
        let dt = p.number("dt");
        let z = alpha.scale(dt);
        let tracks = p
            .picks::<Scheme>("scheme")
            .into_iter()
            .filter_map(|scheme| {
                let cp = characteristic(scheme)?;
                let trajectory = Trajectory::new(&cp, z);
                let history = VecDeque::from([(0, trajectory.current())]);
                Some(Track {
                    scheme,
                    cp,
                    trajectory,
                    history,
                })
            })
            .collect();
        Stability {
            tracks,
            loaded: Loaded::from(p, dt),
            points: p.pick("points"),
            problem: p.pick("problem"),
            alpha,
            dt,
            omega_dt: p.number("omega_dt"),
        }
    }

    fn z(&self) -> Complex {
        self.alpha.scale(self.dt)
    }
}

impl Scene for Stability {
    fn step(&mut self) -> Result<(), String> {
        // Every track steps, so the histories stay aligned; the first failure is reported.
        let (z, alpha) = (self.z(), self.alpha);
        let mut failure = None;
        for t in &mut self.tracks {
            let x = match t.trajectory.step() {
                Ok(x) => x,
                Err(why) => {
                    failure.get_or_insert_with(|| {
                        format!("{}: {why}; {}", t.scheme.label(), step_limit(t, z, alpha))
                    });
                    t.trajectory.current()
                }
            };
            if t.history.len() == HISTORY {
                t.history.pop_front();
            }
            t.history.push_back((t.trajectory.n, x));
        }
        failure.map_or(Ok(()), Err)
    }

    fn observables(&self) -> Vec<Observable> {
        let z = self.z();
        let mut out = vec![
            Observable::count("z_re", "Re z", z.re),
            Observable::count("z_im", "Im z", z.im),
        ];
        for t in &self.tracks {
            out.extend(scheme_readings(t, z));
        }
        out.extend(oscillator_readings(self.omega_dt));
        if let Some(l) = &self.loaded {
            let schemes: Vec<Scheme> = self.tracks.iter().map(|t| t.scheme).collect();
            out.extend(l.readings(&schemes));
        }
        out
    }

    fn inactive(&self) -> Vec<(&'static str, &'static str)> {
        loaded::inactive(self.points, self.problem)
    }

    fn series(&self) -> Vec<Series> {
        let mut out: Vec<Series> = self.tracks.iter().map(boundary_series).collect();
        out.push(self.trajectory_series());
        out.push(eigenvalue_series());
        out
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }

    fn drag(&self, panel: &str, x: f64, y: f64) -> Vec<(&'static str, String)> {
        match panel {
            // The point z = alpha dt is dragged; dt stays as set, alpha follows.
            "zplane" => vec![
                ("alpha_re", (x / self.dt).to_string()),
                ("alpha_im", (y / self.dt).to_string()),
            ],
            _ => Vec::new(),
        }
    }
}

impl Stability {
    fn trajectory_series(&self) -> Series {
        let history: Vec<u64> = self
            .tracks
            .first()
            .map_or(Vec::new(), |t| t.history.iter().map(|h| h.0).collect());
        let n: Vec<f64> = history.iter().map(|&n| n as f64).collect();
        let t: Vec<f64> = n.iter().map(|n| n * self.dt).collect();
        let exact: Vec<Complex> = history.iter().map(|&k| exact(self.z(), k)).collect();
        let mut groups = vec!["exact"];
        groups.extend(self.tracks.iter().map(|t| t.scheme.name()));
        Series::wide(
            "trajectory",
            &[("n", &n), ("t", &t)],
            &groups,
            &["re", "im"],
            |g, row, f| {
                let x = match g {
                    0 => exact[row],
                    _ => self.tracks[g - 1].history[row].1,
                };
                [x.re, x.im][f]
            },
        )
    }
}

/// Why z is unstable for a track, and the dt that would bring z = alpha dt
/// back inside its region along alpha's ray.
fn step_limit(t: &Track, z: Complex, alpha: Complex) -> String {
    let g = max_root_modulus(&t.cp, z);
    let head = format!("largest root |ζ| = {g:.4} > 1: z is outside its region");
    if alpha.abs() == 0.0 {
        return head;
    }
    let ray = alpha.scale(1.0 / alpha.abs());
    match extent_along(&t.cp, &geometry::of(t.scheme, &t.cp).locus, ray, 1e3) {
        Some(e) if e > 0.0 => format!(
            "{head}; along this α it reaches |z| = {e:.4}, so dt < {:.4e} keeps it inside",
            e / alpha.abs()
        ),
        Some(_) => format!("{head}, which meets this α's ray only at 0: no dt > 0 is stable"),
        None => head,
    }
}

/// A scheme's readings at z: its amplification, whether z is stable, and
/// where its region meets the axes.
fn scheme_readings(t: &Track, z: Complex) -> Vec<Observable> {
    let (n, l) = (t.scheme.name(), t.scheme.label());
    let g = geometry::of(t.scheme, &t.cp);
    vec![
        Observable::count(
            format!("amplification_{n}"),
            format!("{l}: |R(z)| (max |ζ|)"),
            max_root_modulus(&t.cp, z),
        ),
        Observable::flag(
            format!("stable_{n}"),
            format!("{l}: z inside the region"),
            is_stable(&t.cp, z),
        ),
        Observable::maybe(
            format!("real_intercept_{n}"),
            format!("{l}: real-axis intercept"),
            g.real_intercept,
            "",
            "none: the whole negative real axis is stable",
        ),
        Observable::maybe(
            format!("imag_extent_{n}"),
            format!("{l}: imaginary-axis extent"),
            g.imag_extent,
            "",
            "none: the whole imaginary axis is stable",
        ),
    ]
}

/// The oscillator's G under leapfrog/Verlet at Omega dt (notes sec.5.2).
fn oscillator_readings(omega_dt: f64) -> Vec<Observable> {
    let [l1, l2] = eigenvalues(leapfrog_amplification_matrix(omega_dt, 1.0));
    let why = if omega_dt > 2.0 {
        "none: past Ω δt = 2 the scheme does not oscillate, it blows up"
    } else {
        "none at Ω δt = 0: no step is taken"
    };
    vec![
        Observable::count(
            "spectral_radius",
            "Verlet spectral radius max |λ|",
            spectral_radius(omega_dt),
        ),
        Observable::maybe(
            "frequency_ratio",
            "numerical frequency ω / Ω",
            frequency_ratio(omega_dt),
            "",
            why,
        ),
        Observable::count("lambda1_re", "λ1 real part", l1.re),
        Observable::count("lambda1_im", "λ1 imaginary part", l1.im),
        Observable::count("lambda2_re", "λ2 real part", l2.re),
        Observable::count("lambda2_im", "λ2 imaginary part", l2.im),
    ]
}

fn boundary_series(t: &Track) -> Series {
    let rows = geometry::of(t.scheme, &t.cp)
        .locus
        .iter()
        .enumerate()
        .flat_map(|(b, branch)| {
            branch
                .iter()
                .flatten()
                .map(move |(th, z)| vec![b as f64, *th, z.re, z.im])
        })
        .collect();
    Series::new(
        format!("boundary_{}", t.scheme.name()),
        &["branch", "theta", "re", "im"],
        rows,
    )
}

/// The eigenvalues of G as Omega dt sweeps [0, 3].
fn eigenvalue_series() -> Series {
    let rows = (0..=300)
        .map(|i| {
            let w = i as f64 * 0.01;
            let [a, b] = eigenvalues(leapfrog_amplification_matrix(w, 1.0));
            vec![w, a.re, a.im, b.re, b.im]
        })
        .collect();
    Series::new(
        "eigenvalues",
        &[
            "omega_dt",
            "lambda1_re",
            "lambda1_im",
            "lambda2_re",
            "lambda2_im",
        ],
        rows,
    )
}
