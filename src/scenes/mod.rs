//! The Scene contract: what the browser, the CLI and the tests all drive.
//!
//! A scene is data plus a step. It declares its parameters ([`ParamSpec`]),
//! is built from a full set of values, advances by whole steps, and exposes
//! observables (named numbers), series (named tables) and a figure (a
//! backend-free description that [`crate::render`] draws). Nobody outside a
//! scene's module re-implements any of it.

pub mod integrators;
mod lj;
pub mod lyapunov;
pub mod md;
pub mod mollifiers;
pub mod neighbours;
pub mod params;
pub mod query;
pub mod remeshing;
pub mod roundoff;
pub mod run;
pub mod stability;

pub use params::{Kind, ParamSpec, Params, Scale, Value};
pub use run::{Report, Run, Status};

use crate::render::Figure;

/// A named number a scene reports (a readout in the browser, a JSON field).
#[derive(Clone, Debug, PartialEq)]
pub struct Observable {
    pub name: String,
    pub label: String,
    pub value: f64,
    pub unit: &'static str,
}

impl Observable {
    pub fn new(name: impl Into<String>, label: impl Into<String>, value: f64) -> Self {
        Observable {
            name: name.into(),
            label: label.into(),
            value,
            unit: "",
        }
    }
}

/// A named table a scene exports (CSV in the browser, JSON from the CLI).
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub name: String,
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

/// One running scene.
pub trait Scene {
    /// Advances one step. `Err(reason)` means the state blew up or turned
    /// non-finite; the caller stops and reports "diverged at step k: reason".
    fn step(&mut self) -> Result<(), String>;
    fn observables(&self) -> Vec<Observable>;
    fn series(&self) -> Vec<Series>;
    fn figure(&self) -> Figure;
    /// Background work (sweeps over dt or N), done in slices of about
    /// `budget_ms` so a page stays responsive; `clock` gives milliseconds.
    /// Returns the fraction done while work remains, None when there is none.
    fn work(&mut self, _clock: &dyn Fn() -> f64, _budget_ms: f64) -> Option<f64> {
        None
    }

    /// What the background work is, for the progress bar.
    fn work_label(&self) -> &'static str {
        "computing the sweep"
    }

    /// Takes new values of its live parameters (see [`ParamSpec::live`])
    /// without starting over; false if it cannot (then it is rebuilt).
    fn retune(&mut self, _params: &Params) -> bool {
        false
    }

    /// A drag at data point (x, y) of panel `panel`: the parameter changes it
    /// asks for, as raw values (none by default).
    fn drag(&self, _panel: &str, _x: f64, _y: f64) -> Vec<(&'static str, String)> {
        Vec::new()
    }
}

/// A scene's declaration: its name, what it teaches, its parameters and how
/// to build it.
pub struct SceneSpec {
    pub name: &'static str,
    pub title: &'static str,
    pub lesson: &'static str,
    /// Where it is in the lecture notes.
    pub notes: &'static str,
    pub params: &'static [ParamSpec],
    pub build: fn(&Params) -> Box<dyn Scene>,
    /// The gallery thumbnail: steps to advance from the defaults, and the
    /// panel to show (one that needs no background sweep).
    pub thumbnail: (u64, usize),
    /// Steps per animation frame unless the URL says otherwise.
    pub speed: u64,
    /// Corrections one parameter needs because of others (a cutoff longer
    /// than the box allows): applied before the scene is built, each said
    /// in a note; the values shown are then the values used.
    pub settle: fn(&mut Params) -> Vec<String>,
}

/// The `settle` of a scene whose parameters never need each other.
pub fn nothing_to_settle(_: &mut Params) -> Vec<String> {
    Vec::new()
}

/// Every scene, in gallery order.
pub fn registry() -> &'static [SceneSpec] {
    static SCENES: [SceneSpec; 8] = [
        stability::SPEC,
        integrators::SPEC,
        roundoff::SPEC,
        neighbours::SPEC,
        md::SPEC,
        lyapunov::SPEC,
        mollifiers::SPEC,
        remeshing::SPEC,
    ];
    &SCENES
}

pub fn find(name: &str) -> Option<&'static SceneSpec> {
    registry().iter().find(|s| s.name == name)
}

/// The names of all scenes, for messages.
pub fn names() -> String {
    registry()
        .iter()
        .map(|s| s.name)
        .collect::<Vec<_>>()
        .join(", ")
}
