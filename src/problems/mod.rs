//! Test problems for the integrators, each chosen for what makes schemes
//! break: the oscillator (exact), the pendulum near its separatrix, Kepler
//! orbits with close perihelion passes (exact by Kepler's equation), a
//! Lennard-Jones dimer at high energy (steep repulsion), a damped
//! oscillator (velocity-dependent force), and a stiff damped two-mass system
//! (exact by its normal modes). [`linearise`] takes any of them apart at a
//! state: the Jacobian whose eigenvalues times dt each scheme's region must hold.

mod damped;
mod kepler;
pub mod linearise;
mod lj_dimer;
mod oscillator;
mod pendulum;
mod stiff;

pub use damped::{damped_mode, damped_rates, DampedOscillator};
pub use kepler::Kepler;
pub use linearise::{linearise, Linearisation};
pub use lj_dimer::LjDimer;
pub use oscillator::Oscillator;
pub use pendulum::Pendulum;
pub use stiff::StiffPair;

use crate::integrators::Problem;
use crate::numerics::Complex;

/// A problem with a starting point, a time scale, and (where it exists) an
/// exact solution.
pub trait TestProblem: Problem {
    fn initial(&self) -> (Vec<f64>, Vec<f64>);
    /// The exact (x, v) at time t, if known in closed form.
    fn exact(&self, _t: f64) -> Option<(Vec<f64>, Vec<f64>)> {
        None
    }
    /// A natural time unit (the period, where there is one).
    fn period(&self) -> f64;
    /// The two coordinates the phase portrait shows, and their names.
    fn portrait(&self, x: &[f64], v: &[f64]) -> (f64, f64) {
        (x[0], v[0])
    }
    fn portrait_axes(&self) -> (&'static str, &'static str) {
        ("x", "v")
    }
    /// For a linear problem, the eigenvalues lambda of its first-order
    /// system y' = A y: each scheme is stable where every lambda dt lies in
    /// its region (notes sec.5). None for a nonlinear problem.
    fn rates(&self) -> Option<Vec<Complex>> {
        None
    }
}
