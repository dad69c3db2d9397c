//! Scene `lyapunov`: Example 1.5 of the notes (ch.1 sec.7.3). Two copies of
//! a 1,000-atom Lennard-Jones liquid, one with two atoms' velocities changed
//! by eps, integrated side by side; their separation D(t) = sum_i |r_i -
//! r'_i|^2 on a log axis, the exponent fitted over a window the student
//! drags, the predictability horizon it implies, the atoms coloured by how
//! far each has drifted from its twin, and the reversal experiment.

mod figure;
mod view;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::lyapunov::exponent::{self, Fit};
use crate::lyapunov::liquid::{self, Liquid};
use crate::lyapunov::reversal::Reversal;
use crate::lyapunov::twins::{Precision, Twins};
use crate::md::lattice::simple_cubic_geometry;
use crate::md::nve::Scheme;
use crate::md::{Cutoff, LennardJones};
use crate::render::Figure;
use std::cell::Cell;

const TWIN: &[(&str, &str)] = &[
    ("perturbed", "two velocities changed by ±eps"),
    ("identical", "identical (eps = 0, same seed)"),
];
const SCHEMES: &[(&str, &str)] = &[
    ("velocity_verlet", "velocity Verlet"),
    ("position_verlet", "position Verlet"),
    ("rk4", "RK4 (not reversible)"),
];
const PRECISIONS: &[(&str, &str)] = &[
    ("f64", "both f64"),
    ("f32", "both f32"),
    ("f32_twin", "reference f64, twin f32"),
];
const WINDOW: &[(&str, &str)] = &[
    ("auto", "automatic"),
    ("manual", "from / to below (drag on the plot)"),
];
const SWITCH: &[(&str, &str)] = &[("off", "off"), ("on", "on")];

static PARAMS: [ParamSpec; 20] = [
    ParamSpec::number("eps", "perturbation eps", "1e-10", 1e-14, 1e-2)
        .log()
        .help("Added to v_x of atom 0 and subtracted from atom N/2 (the momentum stays zero)."),
    ParamSpec::choice("twin", "twin", "perturbed", TWIN)
        .help("Identical: the twin is the same state; it must stay equal bit for bit."),
    ParamSpec::choice("scheme", "integrator", "velocity_verlet", SCHEMES)
        .help("Both copies use it (notes sec.7.1)."),
    ParamSpec::choice("precision", "precision", "f64", PRECISIONS)
        .help("The arithmetic of the two copies; f64 against f32 separates even identical twins."),
    ParamSpec::number("dt", "time step dt", "0.005", 5e-4, 0.02)
        .log()
        .unit("τ"),
    ParamSpec::integer("atoms", "atoms N", "1000", 64.0, 4000.0)
        .help("On a simple cubic lattice, melted before the twins start (10^3 in Example 1.5)."),
    ParamSpec::number("density", "density", "0.8442", 0.3, 1.1)
        .help("Near the triple point: 0.8442."),
    ParamSpec::number("temperature", "temperature", "0.72", 0.3, 3.0)
        .help("Set while the lattice melts, then left free (NVE)."),
    ParamSpec::number("rc", "cutoff rc", "2.5", 2.0, 4.0)
        .help("Energy-shifted cut (at most half the box)."),
    ParamSpec::number("equilibrate", "melting time", "2", 0.0, 20.0)
        .unit("τ")
        .help("Velocity Verlet with velocities rescaled every 10 steps, before t = 0."),
    ParamSpec::integer("seed", "seed", "1", 0.0, 1e9)
        .help("Velocities (and vacancies when N is not a cube)."),
    ParamSpec::choice("window", "fit window", "auto", WINDOW)
        .live()
        .help("Auto: from t = 1 until D reaches N/1000 (a thirtieth of an atom each)."),
    ParamSpec::number("fit_from", "fit from", "1", 0.0, 200.0)
        .unit("τ")
        .live(),
    ParamSpec::number("fit_to", "fit to", "6", 0.0, 200.0)
        .unit("τ")
        .live(),
    ParamSpec::number("delta_max", "tolerated error δmax", "1", 1e-6, 10.0)
        .log()
        .live()
        .help("For the horizon t = ln(δmax/eps)/λ, with δ = sqrt(D)."),
    ParamSpec::number("t_max", "horizon wanted t_max", "10", 0.1, 100.0)
        .unit("τ")
        .live()
        .help("For the notes' rule eps ~ δmax e^(-λ t_max)."),
    ParamSpec::choice("reversal", "reversal experiment", "off", SWITCH)
        .help("Forward T, reverse velocities, back T; runs in the background."),
    ParamSpec::number("reversal_t", "reversal up to T", "4", 0.25, 16.0)
        .unit("τ")
        .help("T = 0.125, 0.18, 0.25, ... (ratios sqrt 2) up to this."),
    ParamSpec::number("yaw", "view yaw", "35", -180.0, 180.0)
        .unit("°")
        .live()
        .help("Or drag on the atoms."),
    ParamSpec::number("pitch", "view pitch", "20", -90.0, 90.0)
        .unit("°")
        .live(),
];

pub const SPEC: SceneSpec = SceneSpec {
    name: "lyapunov",
    title: "Lyapunov instability",
    lesson: "Two copies of a Lennard-Jones liquid, 1e-10 apart: the separation grows like e^(2λt), so every trajectory is predictable only up to a horizon.",
    try_this: "",
    units: "",
    notes: "ch.1 sec.7.3, Example 1.5",
    params: &PARAMS,
    thumbnail: (200, 1),
    speed: 8,
    settle: |p| {
        let g = simple_cubic_geometry(p.number("atoms") as usize, p.number("density"));
        super::lj::settle_cutoff(p, &g)
    },
    build: |p| Box::new(Lyapunov::new(p)),
};

type FitKeyed = ((usize, Option<(f64, f64)>), Option<Fit>);

/// Steps between two energy readings of each copy (a reading is an extra
/// force evaluation with the energy sum, so not every step).
const ENERGY_EVERY: u64 = 50;

pub struct Lyapunov {
    twins: Option<Twins>,
    /// Why the scene could not start, if it could not.
    failure: Option<String>,
    reversal: Option<Reversal>,
    /// (t, reference and twin total energy per atom, reference and twin T).
    energies: Vec<[f64; 5]>,
    eps: f64,
    window: Option<(f64, f64)>,
    /// The last fit and the (record length, window) it was made for.
    fit_cache: Cell<Option<FitKeyed>>,
    delta_max: f64,
    t_max: f64,
    pub(super) camera: view::Camera,
    edge: f64,
}

fn scheme(p: &Params) -> Scheme {
    match p.choice("scheme") {
        "position_verlet" => Scheme::PositionVerlet,
        "rk4" => Scheme::Rk4,
        _ => Scheme::VelocityVerlet,
    }
}

fn precision(p: &Params) -> Precision {
    match p.choice("precision") {
        "f32" => Precision::Single,
        "f32_twin" => Precision::SingleTwin,
        _ => Precision::Double,
    }
}

impl Lyapunov {
    pub fn new(p: &Params) -> Self {
        let atoms = p.number("atoms") as usize;
        let edge = libm::cbrt(atoms as f64 / p.number("density"));
        let rc = p.number("rc");
        let l = Liquid {
            atoms,
            density: p.number("density"),
            temperature: p.number("temperature"),
            lj: LennardJones::new(rc, Cutoff::Shifted),
            seed: p.number("seed") as u64,
            equilibrate: p.number("equilibrate"),
            dt: p.number("dt"),
        };
        let eps = if p.choice("twin") == "identical" {
            0.0
        } else {
            p.number("eps")
        };
        let started = liquid::prepare(&l)
            .and_then(|s| Twins::new(&s, l.lj, scheme(p), l.dt, precision(p), eps));
        let mut scene = Lyapunov {
            twins: None,
            failure: None,
            reversal: None,
            energies: Vec::new(),
            eps,
            window: None,
            fit_cache: Cell::new(None),
            delta_max: 1.0,
            t_max: 10.0,
            camera: view::Camera::default(),
            edge,
        };
        scene.retune(p);
        match started {
            Ok(twins) => {
                if p.choice("reversal") == "on" {
                    scene.reversal = Some(Reversal::new(
                        twins.reference.as_ref(),
                        twins.geometry,
                        l.dt,
                        p.number("reversal_t"),
                    ));
                }
                scene.twins = Some(twins);
                scene.read_energies();
            }
            Err(e) => scene.failure = Some(e),
        }
        scene
    }

    fn read_energies(&mut self) {
        let Some(tw) = &mut self.twins else { return };
        let n = tw.reference.atoms() as f64;
        let dof = 3.0 * n - 3.0;
        let t = tw.steps as f64 * tw.dt;
        let (ka, kb) = (tw.reference.kinetic_energy(), tw.twin.kinetic_energy());
        let ua = tw.reference.potential_energy().unwrap_or(f64::NAN);
        let ub = tw.twin.potential_energy().unwrap_or(f64::NAN);
        self.energies.push([
            t,
            (ua + ka) / n,
            (ub + kb) / n,
            2.0 * ka / dof,
            2.0 * kb / dof,
        ]);
    }

    /// The fit over the chosen (or automatic) window. A frame asks for it
    /// from the readouts and the figure: it is computed once per state
    /// (the record's length) and window.
    pub fn fit(&self) -> Option<Fit> {
        let tw = self.twins.as_ref()?;
        let key = (tw.history.len(), self.window);
        if let Some((k, fit)) = self.fit_cache.get() {
            if k == key {
                return fit;
            }
        }
        let window = self
            .window
            .or_else(|| exponent::auto_window(&tw.history, tw.reference.atoms()));
        let fit = window.and_then(|w| exponent::fit_exponent(&tw.history, w));
        self.fit_cache.set(Some((key, fit)));
        fit
    }

    pub fn twins(&self) -> Option<&Twins> {
        self.twins.as_ref()
    }

    pub fn reversal(&self) -> Option<&Reversal> {
        self.reversal.as_ref()
    }

    pub fn edge(&self) -> f64 {
        self.edge
    }

    pub fn delta_max(&self) -> f64 {
        self.delta_max
    }

    pub fn energies(&self) -> &[[f64; 5]] {
        &self.energies
    }
}

impl Scene for Lyapunov {
    fn step(&mut self) -> Result<(), String> {
        if let Some(why) = &self.failure {
            return Err(why.clone());
        }
        let tw = self.twins.as_mut().ok_or("no twins")?;
        tw.step()?;
        if tw.steps.is_multiple_of(ENERGY_EVERY) {
            self.read_energies();
        }
        Ok(())
    }

    fn retune(&mut self, p: &Params) -> bool {
        self.window =
            (p.choice("window") == "manual").then(|| (p.number("fit_from"), p.number("fit_to")));
        self.delta_max = p.number("delta_max");
        self.t_max = p.number("t_max");
        self.camera = view::Camera::new(p.number("yaw"), p.number("pitch"));
        true
    }

    fn work(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> Option<f64> {
        self.reversal.as_mut()?.work(clock, budget_ms)
    }

    fn work_label(&self) -> &'static str {
        "running the reversal experiment"
    }

    fn observables(&self) -> Vec<Observable> {
        let Some(tw) = &self.twins else {
            return Vec::new();
        };
        let fit = self.fit();
        let lambda = fit.map_or(f64::NAN, |f| f.lambda);
        let (from, to) = fit.map_or((f64::NAN, f64::NAN), |f| f.window);
        let e = self.energies.last().copied().unwrap_or([f64::NAN; 5]);
        let e0 = self.energies.first().copied().unwrap_or([f64::NAN; 5]);
        let reversal = self.reversal.as_ref();
        let mut out = vec![
            Observable::legacy("t", "time since the twins split", tw.steps as f64 * tw.dt),
            Observable::legacy(
                "separation",
                "separation D = Σ|r_i - r'_i|²",
                tw.separation(),
            ),
            Observable::legacy("lambda", "Lyapunov exponent λ (fit)", lambda),
            Observable::legacy("fit_from", "fit window from", from),
            Observable::legacy("fit_to", "fit window to", to),
            Observable::legacy(
                "horizon",
                "horizon ln(δmax/eps)/λ",
                exponent::horizon(lambda, self.delta_max, self.eps),
            ),
            Observable::legacy(
                "horizon_measured",
                "time √D reached δmax",
                exponent::measured_horizon(&tw.history, self.delta_max).unwrap_or(f64::NAN),
            ),
            Observable::legacy(
                "eps_for_t_max",
                "eps ~ δmax e^(-λ t_max)",
                exponent::tolerable_perturbation(lambda, self.delta_max, self.t_max),
            ),
            Observable::legacy(
                "identical",
                "twins equal bit for bit (1 = yes)",
                if tw.identical() { 1.0 } else { 0.0 },
            ),
            Observable::legacy("temperature", "temperature (reference)", e[3]),
            Observable::legacy("temperature_twin", "temperature (twin)", e[4]),
            Observable::legacy("energy", "energy per atom (reference)", e[1]),
            Observable::legacy("energy_twin", "energy per atom (twin)", e[2]),
            Observable::legacy("energy_drift", "energy per atom since t = 0", e[1] - e0[1]),
            Observable::legacy(
                "force_evaluations",
                "force evaluations (both copies)",
                (tw.reference.evaluations() + tw.twin.evaluations()) as f64,
            ),
        ];
        if let Some(r) = reversal {
            out.push(Observable::legacy(
                "reversal_done",
                "reversal runs finished",
                r.results.len() as f64,
            ));
            if let Some(&(t, d)) = r.results.last() {
                out.push(Observable::legacy("reversal_t", "longest reversal T", t));
                out.push(Observable::legacy("reversal_d", "D after T and back", d));
            }
        }
        out
    }

    fn series(&self) -> Vec<Series> {
        let Some(tw) = &self.twins else {
            return Vec::new();
        };
        let fit = self.fit();
        let mut out = vec![
            Series {
                name: "separation".into(),
                columns: ["t", "D", "fit"].map(String::from).to_vec(),
                rows: tw
                    .history
                    .iter()
                    .map(|&(t, d)| vec![t, d, fit.map_or(f64::NAN, |f| f.at(t))])
                    .collect(),
            },
            Series {
                name: "energy".into(),
                columns: ["t", "e_ref", "e_twin", "temp_ref", "temp_twin"]
                    .map(String::from)
                    .to_vec(),
                rows: self.energies.iter().map(|e| e.to_vec()).collect(),
            },
        ];
        if let Some(r) = &self.reversal {
            out.push(Series {
                name: "reversal".into(),
                columns: ["T", "D"].map(String::from).to_vec(),
                rows: r.results.iter().map(|&(t, d)| vec![t, d]).collect(),
            });
        }
        out
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }

    fn drag(&self, panel: &str, x: f64, y: f64) -> Vec<(&'static str, String)> {
        match panel {
            "atoms" => self.camera.dragged_to(x, y, self.edge),
            "separation" => {
                let (from, to) = self.fit().map_or((1.0, 6.0), |f| f.window);
                let (a, b) = if (x - from).abs() < (x - to).abs() {
                    (x.max(0.0), to)
                } else {
                    (from, x.max(0.0))
                };
                vec![
                    ("window", "manual".into()),
                    ("fit_from", format!("{:.3}", a.min(b))),
                    ("fit_to", format!("{:.3}", a.max(b))),
                ]
            }
            _ => Vec::new(),
        }
    }
}
