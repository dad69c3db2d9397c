//! Scene `stability`: stability regions in the z = alpha dt plane, the
//! model problem's trajectory, and the oscillator's amplification matrix
//! (notes ch.1 sec.5).

mod figure;
mod geometry;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::numerics::Complex;
use crate::render::Figure;
use crate::stability::model_problem::{exact, Trajectory};
use crate::stability::oscillator::{
    eigenvalues, frequency_ratio, leapfrog_amplification_matrix, spectral_radius,
};
use crate::stability::region::{is_stable, max_root_modulus};
use crate::stability::{CharPoly, Scheme};
use std::collections::VecDeque;

const SCHEMES: &[(&str, &str)] = &[
    ("euler", "explicit Euler"),
    ("implicit_euler", "implicit Euler"),
    ("trapezoidal", "trapezoidal"),
    ("ab2", "Adams-Bashforth 2"),
    ("ab3", "Adams-Bashforth 3"),
    ("leapfrog", "two-step leapfrog"),
    ("rk2", "RK2 (Heun)"),
    ("rk3", "RK3 (Kutta)"),
    ("rk4", "RK4 (classical)"),
    ("williamson_rk3", "Williamson RK3 (2N)"),
];

static PARAMS: [ParamSpec; 5] = [
    ParamSpec::set("scheme", "schemes", "euler,ab2,rk4", SCHEMES)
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
];

pub const SPEC: SceneSpec = SceneSpec {
    name: "stability",
    title: "Stability regions",
    lesson: "Where z = alpha dt must lie for a scheme not to blow up, and why leapfrog needs Omega dt <= 2.",
    try_this: "",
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
            .set("scheme")
            .iter()
            .filter_map(|name| Scheme::from_name(name))
            .map(|scheme| {
                let cp = scheme.characteristic();
                let trajectory = Trajectory::new(&cp, z);
                let history = VecDeque::from([(0, trajectory.current())]);
                Track {
                    scheme,
                    cp,
                    trajectory,
                    history,
                }
            })
            .collect();
        Stability {
            tracks,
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
        let z = self.z();
        let mut failure = None;
        for t in &mut self.tracks {
            let x = match t.trajectory.step() {
                Ok(x) => x,
                Err(why) => {
                    let g = max_root_modulus(&t.cp, z);
                    let reason = format!(
                        "{}: {why} (largest root |zeta| = {g:.4} > 1: z is outside its region)",
                        t.scheme.label()
                    );
                    failure.get_or_insert(reason);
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
            Observable::legacy("z_re", "Re z", z.re),
            Observable::legacy("z_im", "Im z", z.im),
        ];
        for t in &self.tracks {
            let (n, l) = (t.scheme.name(), t.scheme.label());
            let g = geometry::of(t.scheme);
            out.push(Observable::legacy(
                format!("amplification_{n}"),
                format!("{l}: |R(z)| (max |zeta|)"),
                max_root_modulus(&t.cp, z),
            ));
            out.push(Observable::legacy(
                format!("stable_{n}"),
                format!("{l}: stable (1) or not (0)"),
                is_stable(&t.cp, z) as u8 as f64,
            ));
            out.push(Observable::legacy(
                format!("real_intercept_{n}"),
                format!("{l}: real-axis intercept"),
                g.real_intercept.unwrap_or(f64::NEG_INFINITY),
            ));
            out.push(Observable::legacy(
                format!("imag_extent_{n}"),
                format!("{l}: imaginary-axis extent"),
                g.imag_extent.unwrap_or(f64::INFINITY),
            ));
        }
        let [l1, l2] = eigenvalues(leapfrog_amplification_matrix(self.omega_dt, 1.0));
        out.extend([
            Observable::legacy(
                "spectral_radius",
                "Verlet spectral radius max |lambda|",
                spectral_radius(self.omega_dt),
            ),
            Observable::legacy(
                "frequency_ratio",
                "numerical frequency w / Omega",
                frequency_ratio(self.omega_dt).unwrap_or(f64::NAN),
            ),
            Observable::legacy("lambda1_re", "lambda1 re", l1.re),
            Observable::legacy("lambda1_im", "lambda1 im", l1.im),
            Observable::legacy("lambda2_re", "lambda2 re", l2.re),
            Observable::legacy("lambda2_im", "lambda2 im", l2.im),
        ]);
        out
    }

    fn series(&self) -> Vec<Series> {
        let mut out: Vec<Series> = self
            .tracks
            .iter()
            .map(|t| boundary_series(t.scheme))
            .collect();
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
        let mut columns = vec![
            "n".to_string(),
            "t".into(),
            "exact_re".into(),
            "exact_im".into(),
        ];
        for t in &self.tracks {
            columns.push(format!("{}_re", t.scheme.name()));
            columns.push(format!("{}_im", t.scheme.name()));
        }
        let len = self.tracks.first().map_or(0, |t| t.history.len());
        let rows = (0..len)
            .map(|i| {
                let n = self.tracks[0].history[i].0;
                let e = exact(self.z(), n);
                let mut row = vec![n as f64, n as f64 * self.dt, e.re, e.im];
                for t in &self.tracks {
                    let x = t.history[i].1;
                    row.extend([x.re, x.im]);
                }
                row
            })
            .collect();
        Series {
            name: "trajectory".into(),
            columns,
            rows,
        }
    }
}

fn boundary_series(scheme: Scheme) -> Series {
    let rows = geometry::of(scheme)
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
    Series {
        name: format!("boundary_{}", scheme.name()),
        columns: vec!["branch".into(), "theta".into(), "re".into(), "im".into()],
        rows,
    }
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
    Series {
        name: "eigenvalues".into(),
        columns: [
            "omega_dt",
            "lambda1_re",
            "lambda1_im",
            "lambda2_re",
            "lambda2_im",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    }
}
