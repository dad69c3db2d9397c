//! One scheme running on the scene's problem: its integrator, the loop of
//! initial conditions whose area it carries, and the force evaluations it
//! has made.

use crate::experiments::limits::explain_instability;
use crate::experiments::PhaseLoop;
use crate::integrators::{Counted, Integrator, Scheme, StepError};
use crate::problems::linearise::Watch;
use crate::problems::TestProblem;
use crate::stability::overlay::Overlay;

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
pub const BLOW_UP: f64 = 1e100;

pub struct Track {
    pub scheme: Scheme,
    pub integrator: Box<dyn Integrator>,
    pub area: Option<PhaseLoop>,
    pub forces: u64,
    /// The running system's z = lambda dt on this scheme's region.
    pub watch: Watch,
}

impl Track {
    /// A fresh run of `scheme` from the problem's start (and its loop of
    /// initial conditions if `with_area`).
    pub fn new(
        scheme: Scheme,
        p: &dyn TestProblem,
        dt: f64,
        substeps: u32,
        with_area: bool,
    ) -> Self {
        let (x0, v0) = p.initial();
        let size = x0
            .iter()
            .chain(&v0)
            .fold(0.0_f64, |m, y| m.max(y.abs()))
            .max(1.0);
        let mut integrator = scheme.build(substeps);
        // A start that fails (Newton at t = 0) shows up at the first step.
        let _ = integrator.start(p, &x0, &v0, dt);
        let make = || scheme.build(substeps);
        let area = with_area
            .then(|| PhaseLoop::new(p, &make, dt, LOOP_POINTS, LOOP_RADIUS * size).ok())
            .flatten();
        let mut watch = Watch::new(scheme, substeps);
        watch.at(p, (&x0, &v0, 0.0), dt);
        Track {
            scheme,
            integrator,
            area,
            forces: 0,
            watch,
        }
    }

    /// The overlay at the current state, or why there is none.
    pub fn overlay(&self) -> Result<&Overlay, &str> {
        self.watch.now.as_ref().map_err(String::as_str)
    }

    /// The margin now: the stiffest z's signed distance to the boundary
    /// along its ray (NaN where it has none).
    pub fn margin(&self) -> f64 {
        self.overlay()
            .ok()
            .and_then(|o| o.margin().ok())
            .unwrap_or(f64::NAN)
    }

    /// The area of the loop now over at the start; NaN without a loop.
    pub fn area_ratio(&self) -> f64 {
        self.area.as_ref().map_or(f64::NAN, PhaseLoop::ratio)
    }

    /// One step to time t; Err says why the run cannot go on, and where
    /// the linear stability analysis knows it, the step limit.
    pub fn step(&mut self, p: &dyn TestProblem, dt: f64, t: f64) -> Result<(), String> {
        let counted = Counted::new(p);
        let result = self.integrator.step(&counted);
        self.forces += counted.forces();
        if let Some(l) = self.area.as_mut() {
            if l.step(p).is_err() {
                self.area = None;
            }
        }
        let (t_now, x, v) = self.integrator.state();
        self.watch.at(p, (x, v, t_now), dt);
        let size = x.iter().chain(v).fold(0.0_f64, |m, y| m.max(y.abs()));
        let label = self.scheme.label();
        let why = match result {
            Err(StepError::NewtonDidNotConverge { .. }) => {
                return Err(format!("{label}: {}", result.unwrap_err()));
            }
            Err(StepError::NonFinite) => format!("the state is no longer finite at t = {t:.4}"),
            Ok(()) if !size.is_finite() || size >= BLOW_UP => {
                format!("the state grew past {BLOW_UP:e} by t = {t:.4}")
            }
            Ok(()) => return Ok(()),
        };
        let limit = explain_instability(self.scheme, p, dt)
            .unwrap_or_else(|| "no linear stability limit is known for this problem".into());
        Err(format!("{label}: {why}; {limit}"))
    }
}
