//! Scene `vortex`: 2-D vortex particle methods (notes ch.2 sec.4.3.1, with
//! sec.2-4). Vorticity carried by particles, the velocity by the direct
//! sum, the treecode or vortex-in-cell, diffusion by PSE, random walk or
//! core spreading, remeshing every k steps, and the time schemes of ch.1;
//! each flow a preset with its known answer beside the run. The numerics
//! are `vortex` (the presets, the solvers, the measurements); this module
//! chooses, records and draws.

mod figure;
mod history;
mod readings;
mod setup;
mod solvers;
mod twin;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::choice::Switch;
use crate::choice_enum;
use crate::kernels::Kernel;
use crate::render::Figure;
use crate::vortex::compare::Comparison;
use crate::vortex::{Diffusion, Preset, Scheme, Simulation, SolverKind};
use history::History;
use std::cell::Cell;

choice_enum! {
    /// What the figure shows.
    pub enum View {
        Flow = ("flow", "the flow, its known answer and its invariants"),
        Solvers = ("solvers", "the three solvers on these particles, against N"),
    }
}

choice_enum! {
    /// The sign of a blob a tap drops (the sandbox).
    pub enum Sign {
        Positive = ("positive", "counter-clockwise (Γ > 0)"),
        Negative = ("negative", "clockwise (Γ < 0)"),
    }
}

/// `("auto", ...)` before a list of options.
const fn with_auto<const N: usize, const M: usize>(
    list: [(&'static str, &'static str); N],
) -> [(&'static str, &'static str); M] {
    assert!(M == N + 1);
    let mut out = [("auto", "the flow's own"); M];
    let mut i = 0;
    while i < N {
        out[i + 1] = list[i];
        i += 1;
    }
    out
}

const fn scheme_options() -> [(&'static str, &'static str); 4] {
    let mut out = [("", ""); 4];
    let mut i = 0;
    while i < 4 {
        out[i] = (Scheme::ALL[i].name(), Scheme::ALL[i].label());
        i += 1;
    }
    out
}

const SOLVERS: [SolverKind; 3] = [
    SolverKind::Direct,
    SolverKind::Treecode {
        theta: 0.5,
        order: 4,
    },
    SolverKind::Vic { mesh_h: 0.1 },
];

const fn solver_options() -> [(&'static str, &'static str); 3] {
    let mut out = [("", ""); 3];
    let mut i = 0;
    while i < 3 {
        out[i] = (SOLVERS[i].name(), SOLVERS[i].label());
        i += 1;
    }
    out
}

const fn remesh_options() -> [(&'static str, &'static str); Kernel::ALL.len() + 2] {
    let mut out = [("auto", "the flow's own"); Kernel::ALL.len() + 2];
    out[1] = ("off", "never");
    let mut i = 0;
    while i < Kernel::ALL.len() {
        out[i + 2] = Kernel::OPTIONS[i];
        i += 1;
    }
    out
}

const SOLVER_OPTIONS: [(&str, &str); 4] = with_auto(solver_options());
const SCHEME_OPTIONS: [(&str, &str); 5] = with_auto(scheme_options());
const TWIN_OPTIONS: [(&str, &str); 5] = {
    let mut out = with_auto::<4, 5>(scheme_options());
    out[0] = ("off", "no twin");
    out
};
const DIFFUSION_OPTIONS: [(&str, &str); 5] = with_auto(Diffusion::OPTIONS);
const REMESH_OPTIONS: [(&str, &str); Kernel::ALL.len() + 2] = remesh_options();

static PARAMS: [ParamSpec; 23] = [
    ParamSpec::choice("flow", "flow", "co_rotating", &Preset::OPTIONS)
        .help("Each flow with its known answer shown beside the run."),
    ParamSpec::choice("view", "view", "flow", &View::OPTIONS)
        .live()
        .help("The run, or the three velocity solvers on its particles: time and error against N."),
    ParamSpec::choice("solver", "velocity solver", "auto", &SOLVER_OPTIONS)
        .live()
        .help("Switching keeps the run. auto: the flow's own (sized for a 16 ms frame)."),
    ParamSpec::number("theta", "treecode: opening angle θ", "0.5", 0.0, 0.95)
        .live()
        .help("A cell is summed as a multipole if its size / distance < θ."),
    ParamSpec::integer("order", "treecode: multipole order p", "4", 1.0, 16.0).live(),
    ParamSpec::choice("scheme", "time scheme", "auto", &SCHEME_OPTIONS)
        .help("dx/dt = u(x) by the schemes of ch.1; try euler against rk4 on one flow."),
    ParamSpec::choice("twin", "twin with the scheme", "off", &TWIN_OPTIONS)
        .help("The same flow stepped beside the run with another scheme: its answer and energy drift beside the run's."),
    ParamSpec::number("dt", "time step dt (0 = the flow's own)", "0", 0.0, 2.0).unit("time"),
    ParamSpec::choice("diffusion", "diffusion", "auto", &DIFFUSION_OPTIONS)
        .help("Viscous splitting (notes sec.3): PSE, random walk or core spreading."),
    ParamSpec::number("nu", "viscosity ν", "0.005", 1e-6, 0.05)
        .log()
        .help("Used when diffusion is not auto."),
    ParamSpec::choice("remesh", "remeshing kernel", "auto", &REMESH_OPTIONS)
        .help("Particles back onto the lattice every k steps (notes sec.2.3)."),
    ParamSpec::integer("remesh_every", "remesh every k steps", "10", 1.0, 200.0),
    ParamSpec::number("h", "lattice spacing h (0 = auto)", "0", 0.0, 0.5)
        .help("The particles' spacing; VIC's mesh has the same."),
    ParamSpec::number("overlap", "blob core ε / h", "1.5", 0.5, 4.0)
        .help("Blobs must overlap (ε/h ≥ 1) for the smoothed field to converge."),
    ParamSpec::number("core", "vortex core a (0 = the flow's own)", "0", 0.0, 2.0)
        .help("The Gaussian vortices' core; merger above a/d ≈ 0.22-0.24."),
    ParamSpec::number("aspect", "ellipse a/b (0 = the flow's own)", "0", 0.0, 10.0)
        .help("Kirchhoff's ellipse is stable below a/b = 3 (Love 1893)."),
    ParamSpec::number("delta", "sheet: Krasny's δ", "0.25", 0.0, 1.0)
        .help("δ = 0: point vortices, whose sheet forms a singularity near t = 0.375."),
    ParamSpec::integer("points", "sheet: points N", "400", 8.0, 4000.0),
    ParamSpec::choice(
        "blob_sign",
        "sandbox: a tap drops",
        "positive",
        &Sign::OPTIONS,
    )
    .help("Tap the field to drop a Gaussian blob; drag to move the vorticity you hold."),
    ParamSpec::number("blob_x", "sandbox: last tap x", "0", -10.0, 10.0).live(),
    ParamSpec::number("blob_y", "sandbox: last tap y", "0", -10.0, 10.0).live(),
    ParamSpec::switch("particles", "draw the particles", Switch::On).live(),
    ParamSpec::integer("seed", "random walk: seed", "1", 0.0, 1e9),
];

pub const SPEC: SceneSpec = SceneSpec {
    name: "vortex",
    title: "Vortex particle methods",
    lesson: "Vorticity carried by particles, the velocity from a Poisson equation by direct summation, a treecode or vortex-in-cell, diffusion, remeshing: each flow against its known answer.",
    try_this: "Press Play and watch the pair turn; its period appears beside 2π²d²/Γ. Then switch the solver to vic while it runs and compare the cost and the error against the direct sum, or pick the merger and watch a/b reach the critical ratio.",
    units: "Dimensionless: circulations Γ = 1, lengths in units of the separation d = 1 (the ellipse: area π).",
    notes: "ch.2 sec.4.3.1 (with sec.2.3, sec.3, sec.4)",
    params: &PARAMS,
    thumbnail: (40, 0),
    speed: 1,
    settle: setup::settle,
    build: |p| Box::new(Vortex::new(p)),
};

/// What the last press began (the sandbox): a drop, or holding vorticity.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Gesture {
    None,
    Drop([f64; 2]),
    Hold([f64; 2]),
    Move { from: [f64; 2], to: [f64; 2] },
}

pub struct Vortex {
    sim: Option<Simulation>,
    /// Why the run could not start.
    failure: Option<String>,
    view: View,
    history: History,
    comparison: Option<Comparison>,
    /// The comparison's failure, if it could not be made.
    comparison_failure: Option<String>,
    particles: bool,
    sign: f64,
    /// The solver "auto" means for this flow.
    auto_solver: SolverKind,
    /// The same flow with another scheme, or why it could not start.
    twin: Option<Result<twin::Twin, String>>,
    /// Where a drag holds vorticity from, and what the pointer did.
    gesture: Cell<Gesture>,
    held: Option<[f64; 2]>,
}

impl Vortex {
    pub fn new(p: &Params) -> Self {
        let (sim, failure, auto_solver) = match setup::simulation(p) {
            Ok((sim, auto)) => (Some(sim), None, auto),
            Err(f) => (
                None,
                Some(format!("{}: {}", f.param, f.message)),
                SolverKind::Direct,
            ),
        };
        let history = sim.as_ref().map(History::new).unwrap_or_default();
        let mut scene = Vortex {
            sim,
            failure,
            view: View::Flow,
            history,
            comparison: None,
            comparison_failure: None,
            particles: true,
            sign: 1.0,
            auto_solver,
            twin: twin::Twin::new(p),
            gesture: Cell::new(Gesture::None),
            held: None,
        };
        scene.sign = match p.pick::<Sign>("blob_sign") {
            Sign::Positive => 1.0,
            Sign::Negative => -1.0,
        };
        scene.set_view(p);
        scene
    }

    fn set_view(&mut self, p: &Params) {
        self.view = p.pick::<View>("view");
        self.particles = p.flag("particles");
        if self.view == View::Solvers && self.comparison.is_none() {
            if let Some(sim) = &self.sim {
                match solvers::comparison(sim) {
                    Ok(c) => self.comparison = Some(c),
                    Err(e) => self.comparison_failure = Some(e),
                }
            }
        }
        if self.view == View::Flow {
            self.comparison = None;
            self.comparison_failure = None;
        }
    }

    /// The sandbox's tap or drag, taken by `retune`.
    fn pointer(&mut self) -> Result<(), String> {
        let Some(sim) = &mut self.sim else {
            return Ok(());
        };
        let gesture = self.gesture.replace(Gesture::None);
        self.held = match gesture {
            Gesture::None => return Ok(()),
            Gesture::Drop(at) | Gesture::Hold(at) | Gesture::Move { to: at, .. } => Some(at),
        };
        if !apply(sim, gesture, self.sign)? {
            return Ok(());
        }
        // A new flow: its invariants are measured from here.
        self.history = History::new(sim);
        if let Some(Ok(t)) = &mut self.twin {
            apply(&mut t.sim, gesture, self.sign)?;
            t.history = History::new(&t.sim);
        }
        Ok(())
    }
}

/// A drop or a move on `sim`; whether the flow changed.
fn apply(sim: &mut Simulation, gesture: Gesture, sign: f64) -> Result<bool, String> {
    match gesture {
        Gesture::None | Gesture::Hold(_) => Ok(false),
        Gesture::Drop(at) => sim.add_blob(at, sign * 0.5, sandbox_core()).map(|_| true),
        Gesture::Move { from, to } => sim.move_near(from, to, 2.0 * sandbox_core()).map(|_| true),
    }
}

/// The core of a blob the sandbox drops (the sandbox's own vortices').
fn sandbox_core() -> f64 {
    Preset::Sandbox.defaults().core
}

impl Scene for Vortex {
    fn step(&mut self) -> Result<(), String> {
        if let Some(why) = &self.failure {
            return Err(why.clone());
        }
        let sim = self.sim.as_mut().ok_or("no flow")?;
        sim.step()?;
        self.history.record(sim);
        if let Some(Ok(t)) = &mut self.twin {
            t.step();
        }
        Ok(())
    }

    fn retune(&mut self, p: &Params) -> bool {
        let Some(sim) = &mut self.sim else {
            return false;
        };
        let kind = match (p.choice("solver"), sim.particles.spacing) {
            ("vic", Some(h)) => SolverKind::Vic { mesh_h: h },
            ("vic", None) => return false,
            ("direct", _) => SolverKind::Direct,
            ("treecode", _) => SolverKind::Treecode {
                theta: p.number("theta"),
                order: p.number("order") as usize,
            },
            _ => self.auto_solver,
        };
        if kind != sim.solver_kind() {
            if sim.set_solver(kind).is_err() {
                return false;
            }
            if let Some(Ok(t)) = &mut self.twin {
                if t.set_solver(kind).is_err() {
                    return false;
                }
            }
            self.history.solver_switched();
            self.comparison = None;
        }
        if self.pointer().is_err() {
            return false;
        }
        self.set_view(p);
        true
    }

    fn work(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> Option<f64> {
        let sim = self.sim.as_ref()?;
        if let Some(c) = &mut self.comparison {
            match c.advance(clock, budget_ms) {
                Ok(Some(f)) => return Some(f),
                Ok(None) => {}
                Err(e) => {
                    self.comparison_failure = Some(e);
                    self.comparison = None;
                }
            }
            if self.view == View::Solvers {
                return None;
            }
        }
        if let Some(Ok(t)) = &mut self.twin {
            if t.due() {
                t.measure();
                return Some(0.5);
            }
        }
        if !self.history.due(sim) {
            return None;
        }
        if let Err(e) = self.history.measure(sim, clock, budget_ms) {
            self.comparison_failure = Some(e);
        }
        self.history.due(sim).then_some(0.5)
    }

    fn work_label(&self) -> &'static str {
        match self.view {
            View::Solvers => "timing the three solvers against N",
            View::Flow => "measuring the energy and the solver against the direct sum",
        }
    }

    fn observables(&self) -> Vec<Observable> {
        readings::all(self)
    }

    fn series(&self) -> Vec<Series> {
        readings::series(self)
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }

    fn inactive(&self) -> Vec<(&'static str, &'static str)> {
        readings::inactive(self)
    }

    fn press(&self, panel: &str, x: f64, y: f64) -> Vec<(&'static str, String)> {
        let Some(sim) = &self.sim else {
            return Vec::new();
        };
        if panel != "field" || sim.preset != Preset::Sandbox {
            return Vec::new();
        }
        // Holding: a particle of at least 5% of the largest strength
        // within one core of the tap.
        let (a, p) = (sandbox_core(), &sim.particles);
        let strongest = p.gamma.iter().fold(0.0f64, |m, g| m.max(g.abs()));
        let near = p.x.iter().zip(&p.gamma).any(|(q, g)| {
            let s = sim.domain.separation(*q, [x, y]);
            g.abs() > 0.05 * strongest && s[0] * s[0] + s[1] * s[1] < a * a
        });
        self.gesture.set(if near {
            Gesture::Hold([x, y])
        } else {
            Gesture::Drop([x, y])
        });
        vec![("blob_x", format!("{x:.4}")), ("blob_y", format!("{y:.4}"))]
    }

    fn drag(&self, panel: &str, x: f64, y: f64) -> Vec<(&'static str, String)> {
        let (Some(sim), Some(from)) = (&self.sim, self.held) else {
            return Vec::new();
        };
        if panel != "field" || sim.preset != Preset::Sandbox {
            return Vec::new();
        }
        self.gesture.set(Gesture::Move { from, to: [x, y] });
        vec![("blob_x", format!("{x:.4}")), ("blob_y", format!("{y:.4}"))]
    }
}
