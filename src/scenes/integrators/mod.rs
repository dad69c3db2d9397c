//! Scene `integrators`: the schemes of notes ch.1 side by side on problems
//! chosen for how they break schemes. Views: the phase portrait, energy
//! error, phase-space area and reversibility (overview); global and local
//! error against dt (convergence); error against force evaluations and
//! wall time (work-precision).

mod figure;
mod samples;
mod sweeps;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::integrators::experiments::{distance, PhaseLoop};
use crate::integrators::{build, Counted, Integrator, SchemeInfo};
use crate::problems::*;
use crate::render::Figure;
use samples::Samples;
use sweeps::Sweeps;

const SCHEMES: &[(&str, &str)] = &[
    ("euler", "explicit Euler"),
    ("implicit_euler", "implicit Euler"),
    ("trapezoidal", "trapezoidal"),
    ("ab2", "Adams-Bashforth 2"),
    ("ab3", "Adams-Bashforth 3"),
    ("two_step_leapfrog", "two-step leapfrog"),
    ("leapfrog", "leapfrog (staggered)"),
    ("stormer_verlet", "Stormer-Verlet"),
    ("velocity_verlet", "velocity Verlet"),
    ("position_verlet", "position Verlet"),
    ("velocity_corrected_verlet", "velocity-corrected Verlet"),
    ("rk4", "RK4 (4N)"),
    ("williamson_rk3", "Williamson RK3 (2N)"),
    ("respa", "r-RESPA"),
];

const PROBLEMS: &[(&str, &str)] = &[
    ("oscillator", "harmonic oscillator (exact)"),
    ("pendulum", "pendulum near the separatrix"),
    ("kepler", "Kepler orbit (exact)"),
    ("lj_dimer", "Lennard-Jones dimer"),
    ("damped", "damped oscillator (exact)"),
    ("stiff", "stiff damped pair (exact)"),
];

const VIEWS: &[(&str, &str)] = &[
    ("overview", "portrait, energy, area, reversibility"),
    ("convergence", "error against dt"),
    ("work-precision", "error against work"),
];

static PARAMS: [ParamSpec; 11] = [
    ParamSpec::set("scheme", "schemes", "euler,velocity_verlet,rk4", SCHEMES)
        .help("Schemes run side by side."),
    ParamSpec::choice("problem", "problem", "kepler", PROBLEMS)
        .help("What is integrated, and what makes it hard."),
    ParamSpec::choice("view", "view", "overview", VIEWS).help("Which measurements are drawn."),
    ParamSpec::number("dt", "time step dt", "0.01", 1e-4, 1.0)
        .log()
        .unit("time")
        .help("The step every scheme takes; steps per frame set the speed."),
    ParamSpec::number("eccentricity", "eccentricity e", "0.5", 0.0, 0.9)
        .help("Kepler: 0 is a circle; 0.9 makes close, fast perihelion passes."),
    ParamSpec::number(
        "amplitude",
        "amplitude θ0",
        "3",
        0.1,
        std::f64::consts::PI - 1e-3,
    )
    .unit("rad")
    .help("Pendulum: released at rest at θ0; near π it creeps over the top."),
    ParamSpec::number("energy", "dimer energy E", "2", -0.9, 20.0)
        .unit("ε")
        .help("LJ dimer: total energy; high E drives the pair into the r^-12 wall."),
    ParamSpec::number("damping", "damping γ", "0.1", 0.0, 2.0)
        .unit("1/time")
        .help("Damped oscillator: x'' = -x - γ x' (a velocity-dependent force)."),
    ParamSpec::number("stiffness", "bond stiffness k_f", "1000", 1.0, 1e5)
        .log()
        .help("Stiff pair: the fast bond; explicit schemes need dt below ~0.6/sqrt(k_f)."),
    ParamSpec::integer("substeps", "r-RESPA substeps M", "8", 1.0, 64.0)
        .help("r-RESPA: fast-force substeps per step (the stiff pair's bond is fast)."),
    ParamSpec::number("t_final", "sweep final time", "20", 1.0, 1000.0)
        .log()
        .unit("time")
        .help("Convergence and work-precision: the time the error is measured at."),
];

pub const SPEC: SceneSpec = SceneSpec {
    name: "integrators",
    title: "Time integrators",
    lesson: "Order, energy drift, reversibility, phase-space area, storage and cost against error of every scheme in the notes.",
    try_this: "",
    units: "",
    notes: "ch.1 sec.2-4, 6.1, 7.1-7.2",
    params: &PARAMS,
    thumbnail: (600, 0),
    speed: 1,
    settle: super::nothing_to_settle,
    build: |p| Box::new(Integrators::new(p)),
};

/// Members of the loop of initial conditions carried for the area view.
const LOOP_POINTS: usize = 64;
/// Its radius, relative to the size of the initial state. The flow shears
/// the loop into a filament: a large loop then feels the nonlinearity, and
/// chords across the curved filament lose area; a tiny loop's width
/// eventually reaches round-off. Measured at 1e-6 on Kepler (e = 0.5,
/// dt = 0.01): area-preserving schemes stay within 1.5e-5 of 1 for 8 orbits
/// and within 1e-3 for 30, every scheme alike; on the oscillator, 1e-10.
const LOOP_RADIUS: f64 = 1e-6;
/// A state beyond this size counts as blown up.
const BLOW_UP: f64 = 1e100;

/// The problem named by the parameters.
pub fn problem_from(p: &Params) -> Box<dyn TestProblem> {
    match p.choice("problem") {
        "oscillator" => Box::new(Oscillator { omega: 1.0 }),
        "pendulum" => Box::new(Pendulum {
            amplitude: p.number("amplitude"),
        }),
        "lj_dimer" => Box::new(LjDimer {
            energy: p.number("energy"),
        }),
        "damped" => Box::new(DampedOscillator {
            omega: 1.0,
            gamma: p.number("damping"),
        }),
        "stiff" => Box::new(StiffPair {
            stiffness: p.number("stiffness"),
        }),
        _ => Box::new(Kepler {
            eccentricity: p.number("eccentricity"),
        }),
    }
}

/// One scheme running on the problem.
struct Track {
    info: &'static SchemeInfo,
    integrator: Box<dyn Integrator>,
    area: Option<PhaseLoop>,
    forces: u64,
}

pub struct Integrators {
    problem: Box<dyn TestProblem>,
    tracks: Vec<Track>,
    view: String,
    dt: f64,
    e0: f64,
    steps: u64,
    /// Sampled (t, energy error, portrait x, portrait y, area ratio) per track.
    samples: Samples,
    sweeps: Sweeps,
}

impl Integrators {
    pub fn new(p: &Params) -> Self {
        let problem = problem_from(p);
        let (x0, v0) = problem.initial();
        let dt = p.number("dt");
        let substeps = p.number("substeps") as u32;
        let view = p.choice("view").to_string();
        let size = x0
            .iter()
            .chain(&v0)
            .fold(0.0_f64, |m, y| m.max(y.abs()))
            .max(1.0);
        let tracks: Vec<Track> = p
            .set("scheme")
            .iter()
            .filter_map(|name| {
                let info = crate::integrators::info(name)?;
                let mut integrator = build(name, substeps)?;
                // A start that fails (Newton at t = 0) shows up at the first step.
                let _ = integrator.start(problem.as_ref(), &x0, &v0, dt);
                let make = || build(name, substeps).expect("a known scheme");
                let area = (view == "overview")
                    .then(|| {
                        PhaseLoop::new(problem.as_ref(), &make, dt, LOOP_POINTS, LOOP_RADIUS * size)
                            .ok()
                    })
                    .flatten();
                Some(Track {
                    info,
                    integrator,
                    area,
                    forces: 0,
                })
            })
            .collect();
        let sweeps = Sweeps::plan(
            &view,
            &tracks.iter().map(|t| t.info).collect::<Vec<_>>(),
            p,
            problem.period(),
            dt,
            substeps,
        );
        let mut scene = Integrators {
            e0: problem.energy(&x0, &v0),
            problem,
            samples: Samples::new(tracks.len()),
            tracks,
            view,
            dt,
            steps: 0,
            sweeps,
        };
        scene.sample();
        scene
    }

    fn energy_error(&self, t: f64, x: &[f64], v: &[f64]) -> f64 {
        let want = self
            .problem
            .exact(t)
            .map_or(self.e0, |(xe, ve)| self.problem.energy(&xe, &ve));
        (self.problem.energy(x, v) - want).abs() / self.e0.abs().max(1e-300)
    }

    fn sample(&mut self) {
        let t = self.steps as f64 * self.dt;
        let rows: Vec<[f64; 4]> = self
            .tracks
            .iter()
            .map(|tr| {
                let (_, x, v) = tr.integrator.state();
                let (px, py) = self.problem.portrait(x, v);
                let area = tr.area.as_ref().map_or(f64::NAN, PhaseLoop::ratio);
                [self.energy_error(t, x, v), px, py, area]
            })
            .collect();
        self.samples.push(self.steps, t, rows);
    }
}

impl Scene for Integrators {
    fn step(&mut self) -> Result<(), String> {
        let p = self.problem.as_ref();
        let mut failure = None;
        for tr in &mut self.tracks {
            let counted = Counted::new(p);
            let result = tr.integrator.step(&counted);
            tr.forces += counted.forces();
            if let Some(l) = tr.area.as_mut() {
                if l.step(p).is_err() {
                    tr.area = None;
                }
            }
            let (_, x, v) = tr.integrator.state();
            let size = x.iter().chain(v).fold(0.0_f64, |m, y| m.max(y.abs()));
            let why = match result {
                Err(e) => Some(e.to_string()),
                Ok(()) if !size.is_finite() || size >= BLOW_UP => {
                    Some(format!("|state| = {size:.3e} blew up"))
                }
                Ok(()) => None,
            };
            if let Some(why) = why {
                failure.get_or_insert(format!("{}: {why}", tr.info.label));
            }
        }
        self.steps += 1;
        if failure.is_none() {
            self.sample();
        }
        failure.map_or(Ok(()), Err)
    }

    fn work(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> Option<f64> {
        self.sweeps.work(self.problem.as_ref(), clock, budget_ms)
    }

    fn observables(&self) -> Vec<Observable> {
        let t = self.steps as f64 * self.dt;
        let mut out = vec![Observable::legacy("t", "time t", t)];
        let exact = self.problem.exact(t);
        for (i, tr) in self.tracks.iter().enumerate() {
            let (n, l) = (tr.info.name, tr.info.label);
            let (_, x, v) = tr.integrator.state();
            out.push(Observable::legacy(
                format!("energy_error_{n}"),
                format!("{l}: |ΔE|/|E0|"),
                self.energy_error(t, x, v),
            ));
            if let Some((xe, ve)) = &exact {
                out.push(Observable::legacy(
                    format!("error_{n}"),
                    format!("{l}: error against the exact solution"),
                    distance(x, v, xe, ve),
                ));
            }
            if let Some(a) = &tr.area {
                out.push(Observable::legacy(
                    format!("area_ratio_{n}"),
                    format!("{l}: phase-space area ratio"),
                    a.ratio(),
                ));
            }
            let per_step = if self.steps > 0 {
                tr.forces as f64 / self.steps as f64
            } else {
                f64::NAN
            };
            out.push(Observable::legacy(
                format!("forces_per_step_{n}"),
                format!("{l}: force evaluations per step"),
                per_step,
            ));
            out.push(Observable::legacy(
                format!("order_{n}"),
                format!("{l}: declared order"),
                tr.info.order as f64,
            ));
            out.push(Observable::legacy(
                format!("storage_{n}"),
                format!("{l}: storage, words per dof"),
                tr.info.storage,
            ));
            for (name, label, value) in self.sweeps.observables(i) {
                out.push(Observable::legacy(
                    format!("{name}_{n}"),
                    format!("{l}: {label}"),
                    value,
                ));
            }
        }
        out.push(Observable::legacy(
            "sweep_progress",
            "sweep progress",
            self.sweeps.progress(),
        ));
        out
    }

    fn series(&self) -> Vec<Series> {
        let names: Vec<&str> = self.tracks.iter().map(|t| t.info.name).collect();
        let mut out = self.samples.series(&names);
        out.extend(self.sweeps.series(&names));
        out
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }
}
