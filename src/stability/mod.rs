//! Linear stability of time integrators (notes ch.1 sec.5).
//!
//! Every scheme is reduced to its characteristic polynomial on the model
//! problem dx/dt = alpha x (eq. 18) with z = alpha dt. From that one object
//! come the stability region (root condition), its boundary (boundary locus),
//! the axis intercepts and the discrete trajectory. The oscillator's
//! amplification matrix (sec.5.1-5.2) lives in [`oscillator`].

pub mod axes;
pub mod characteristic;
pub mod locus;
pub mod model_problem;
pub mod oscillator;
pub mod region;
pub mod runge_kutta;
pub mod schemes;

pub use crate::integrators::Scheme;
pub use characteristic::CharPoly;
pub use schemes::{characteristic, SCHEMES};
