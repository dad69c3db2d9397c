//! Experiments with the integrators on the test problems: single runs
//! measured (errors, energy, reversibility, work), the phase-space loop,
//! and the sweeps the integrators scene shows (convergence, work against
//! precision, reversibility against N). It sits above both
//! `crate::integrators` and `crate::problems`; neither imports it.

pub mod fit;
pub mod limits;
pub mod measures;
pub mod phase_loop;
pub mod sweep;

pub use measures::*;
pub use phase_loop::PhaseLoop;
