//! Scene `integrators`: the schemes of notes ch.1 side by side on problems
//! chosen for how they break schemes. Views: the phase portrait, energy
//! error, phase-space area and reversibility (overview); global and local
//! error against dt (convergence); error against force evaluations and
//! wall time (work-precision). The measurements are `crate::experiments`.

mod figure;
mod readings;
mod region_figure;
mod samples;
mod sweep_figure;
mod tracks;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::choice_enum;
use crate::experiments::sweep::{Kind, Sweep};
use crate::integrators::catalogue::options;
use crate::integrators::Scheme;
use crate::problems::*;
use crate::render::Figure;
use crate::work::slice;
use samples::Samples;
use tracks::Track;

choice_enum! {
    /// The test problems, each with what makes it hard.
    pub enum ProblemChoice {
        Oscillator = ("oscillator", "harmonic oscillator (exact)"),
        Pendulum = ("pendulum", "pendulum near the separatrix"),
        Kepler = ("kepler", "Kepler orbit (exact)"),
        LjDimer = ("lj_dimer", "Lennard-Jones dimer"),
        Damped = ("damped", "damped oscillator (exact)"),
        Stiff = ("stiff", "stiff damped pair (exact)"),
    }
}

choice_enum! {
    /// What the figure shows.
    pub enum View {
        Overview = ("overview", "portrait, energy, area, reversibility"),
        Convergence = ("convergence", "error against dt"),
        WorkPrecision = ("work-precision", "error against work"),
        Stability = ("stability", "z = λδt on each scheme's region"),
    }
}

const SCHEME_OPTIONS: [(&str, &str); 16] = options(Scheme::ALL);

/// The problem picker, shared with the stability scene (same names, so a
/// link carries a problem from one scene to the other).
pub const PROBLEM: ParamSpec =
    ParamSpec::choice("problem", "problem", "kepler", &ProblemChoice::OPTIONS)
        .help("What is integrated, and what makes it hard.");

/// The problems' own parameters, shared with the stability scene.
pub const ECCENTRICITY: ParamSpec =
    ParamSpec::number("eccentricity", "eccentricity e", "0.5", 0.0, 0.9)
        .help("Kepler: 0 is a circle; 0.9 makes close, fast perihelion passes.");
pub const AMPLITUDE: ParamSpec = ParamSpec::number(
    "amplitude",
    "amplitude θ0",
    "3",
    0.1,
    std::f64::consts::PI - 1e-3,
)
.unit("rad")
.help("Pendulum: released at rest at θ0; near π it creeps over the top.");
pub const ENERGY: ParamSpec = ParamSpec::number("energy", "dimer energy E", "2", -0.9, 20.0)
    .unit("ε")
    .help("LJ dimer: total energy; high E drives the pair into the r^-12 wall.");
pub const DAMPING: ParamSpec = ParamSpec::number("damping", "damping γ", "0.1", 0.0, 2.0)
    .unit("1/time")
    .help("Damped oscillator: x'' = -x - γ x' (a velocity-dependent force).");
pub const STIFFNESS: ParamSpec =
    ParamSpec::number("stiffness", "bond stiffness k_f", "1000", 1.0, 1e5)
        .log()
        .help("Stiff pair: the fast bond; explicit schemes need dt below ~0.6/sqrt(k_f).");

static PARAMS: [ParamSpec; 11] = [
    ParamSpec::set(
        "scheme",
        "schemes",
        "euler,velocity_verlet,rk4",
        &SCHEME_OPTIONS,
    )
    .aliases(&[("leapfrog", "staggered_leapfrog")])
    .help("Schemes run side by side."),
    PROBLEM,
    ParamSpec::choice("view", "view", "overview", &View::OPTIONS)
        .help("Which measurements are drawn."),
    ParamSpec::number("dt", "time step dt", "0.01", 1e-4, 3.0)
        .log()
        .unit("time")
        .help("The step every scheme takes; steps per frame set the speed."),
    ECCENTRICITY,
    AMPLITUDE,
    ENERGY,
    DAMPING,
    STIFFNESS,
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
    try_this: "Press Play and watch explicit Euler spiral off the Kepler orbit while velocity Verlet's energy error stays bounded. Then pick the convergence view: each scheme's error falls with dt at the slope of its order.",
    units: "Each problem in its own natural units: unit masses; Kepler GM = 1 with semi-major axis 1 (period 2π); the dimer in Lennard-Jones ε and σ. Errors are Euclidean distances in the state (x, v).",
    notes: "ch.1 sec.2-4, 6.1, 7.1-7.2",
    params: &PARAMS,
    thumbnail: (600, 0),
    speed: 1,
    settle: super::nothing_to_settle,
    build: |p| Box::new(Integrators::new(p)),
};

/// The problem named by the parameters.
pub fn problem_from(p: &Params) -> Box<dyn TestProblem> {
    match p.pick::<ProblemChoice>("problem") {
        ProblemChoice::Oscillator => Box::new(Oscillator { omega: 1.0 }),
        ProblemChoice::Pendulum => Box::new(Pendulum {
            amplitude: p.number("amplitude"),
        }),
        ProblemChoice::Kepler => Box::new(Kepler {
            eccentricity: p.number("eccentricity"),
        }),
        ProblemChoice::LjDimer => Box::new(LjDimer {
            energy: p.number("energy"),
        }),
        ProblemChoice::Damped => Box::new(DampedOscillator {
            omega: 1.0,
            gamma: p.number("damping"),
        }),
        ProblemChoice::Stiff => Box::new(StiffPair {
            stiffness: p.number("stiffness"),
        }),
    }
}

/// The problem parameters that `problem` does not take, each with why.
pub fn problem_inactive(problem: ProblemChoice) -> Vec<(&'static str, &'static str)> {
    [
        (
            "eccentricity",
            ProblemChoice::Kepler,
            "only the Kepler problem has an eccentricity",
        ),
        (
            "amplitude",
            ProblemChoice::Pendulum,
            "only the pendulum has an amplitude",
        ),
        (
            "energy",
            ProblemChoice::LjDimer,
            "only the Lennard-Jones dimer takes an energy",
        ),
        (
            "damping",
            ProblemChoice::Damped,
            "only the damped oscillator is damped",
        ),
        (
            "stiffness",
            ProblemChoice::Stiff,
            "only the stiff pair has a bond stiffness",
        ),
    ]
    .into_iter()
    .filter(|(_, p, _)| *p != problem)
    .map(|(name, _, why)| (name, why))
    .collect()
}

pub struct Integrators {
    problem: ProblemChoice,
    /// The problem's own parameter (name, raw value), for links.
    problem_param: Option<(&'static str, f64)>,
    tracks: Vec<Track>,
    view: View,
    dt: f64,
    e0: f64,
    steps: u64,
    /// Sampled (t, energy error, portrait x, portrait y, area ratio) per track.
    samples: Samples,
    /// The view's background sweep; it owns the problem the tracks run on.
    sweep: Sweep,
}

impl Integrators {
    pub fn new(p: &Params) -> Self {
        let view = p.pick::<View>("view");
        let schemes = p.picks::<Scheme>("scheme");
        let dt = p.number("dt");
        let substeps = p.number("substeps") as u32;
        let kind = match view {
            View::Overview | View::Stability => Kind::Reversibility,
            View::Convergence => Kind::Convergence,
            View::WorkPrecision => Kind::WorkPrecision,
        };
        let sweep = Sweep::new(
            kind,
            problem_from(p),
            &schemes,
            (dt, p.number("t_final"), substeps),
        );
        let problem = sweep.problem();
        let tracks: Vec<Track> = schemes
            .iter()
            .map(|&s| Track::new(s, problem, dt, substeps, view == View::Overview))
            .collect();
        let (x0, v0) = problem.initial();
        let taken = problem_inactive(p.pick("problem"));
        let problem_param = [ECCENTRICITY, AMPLITUDE, ENERGY, DAMPING, STIFFNESS]
            .iter()
            .map(|spec| spec.name)
            .find(|name| taken.iter().all(|(n, _)| n != name))
            .map(|name| (name, p.number(name)));
        let mut scene = Integrators {
            problem: p.pick("problem"),
            problem_param,
            e0: problem.energy(&x0, &v0),
            samples: Samples::new(),
            tracks,
            view,
            dt,
            steps: 0,
            sweep,
        };
        scene.sample();
        scene
    }

    fn problem(&self) -> &dyn TestProblem {
        self.sweep.problem()
    }

    fn t(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    fn energy_error(&self, t: f64, x: &[f64], v: &[f64]) -> f64 {
        let p = self.problem();
        let want = p.exact(t).map_or(self.e0, |(xe, ve)| p.energy(&xe, &ve));
        (p.energy(x, v) - want).abs() / self.e0.abs().max(1e-300)
    }

    fn sample(&mut self) {
        let t = self.t();
        let rows: Vec<[f64; 5]> = self
            .tracks
            .iter()
            .map(|tr| {
                let (_, x, v) = tr.integrator.state();
                let (px, py) = self.problem().portrait(x, v);
                [
                    self.energy_error(t, x, v),
                    px,
                    py,
                    tr.area_ratio(),
                    tr.margin(),
                ]
            })
            .collect();
        self.samples.push(self.steps, t, rows);
    }
}

impl Scene for Integrators {
    fn step(&mut self) -> Result<(), String> {
        let (p, dt, t) = (self.sweep.problem(), self.dt, self.t() + self.dt);
        // Every track steps, so the samples stay aligned; the first failure is reported.
        let mut failure = None;
        for tr in &mut self.tracks {
            if let Err(why) = tr.step(p, dt, t) {
                failure.get_or_insert(why);
            }
        }
        self.steps += 1;
        if failure.is_none() {
            self.sample();
        }
        failure.map_or(Ok(()), Err)
    }

    fn work(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> Option<f64> {
        slice(&mut self.sweep, clock, budget_ms)
    }

    fn work_label(&self) -> &'static str {
        match self.view {
            View::Overview | View::Stability => "running the reversibility sweep",
            View::Convergence => "computing errors against dt",
            View::WorkPrecision => "timing runs for error against work",
        }
    }

    fn observables(&self) -> Vec<Observable> {
        readings::all(self)
    }

    fn series(&self) -> Vec<Series> {
        let names: Vec<&str> = self.tracks.iter().map(|t| t.scheme.name()).collect();
        let mut out = self.samples.series(&names);
        out.extend(readings::sweep_series(&self.sweep, &names));
        out
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }

    fn inactive(&self) -> Vec<(&'static str, &'static str)> {
        let mut out = problem_inactive(self.problem);
        if !self.tracks.iter().any(|t| t.scheme == Scheme::Respa) {
            out.push(("substeps", "only r-RESPA takes substeps"));
        }
        if matches!(self.view, View::Overview | View::Stability) {
            out.push((
                "t_final",
                "only the convergence and work-precision sweeps use it",
            ));
        } else {
            out.push(("dt", "the sweeps of this view choose their own dt"));
        }
        out
    }

    fn links(&self) -> Vec<(String, String)> {
        readings::links(self)
    }

    fn still(&self) -> Option<&'static str> {
        matches!(self.view, View::Convergence | View::WorkPrecision).then_some(
            "this view shows sweeps over dt, computed in the background; stepping does not change them (the overview view shows the runs)",
        )
    }
}
