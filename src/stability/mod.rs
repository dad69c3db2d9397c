//! Linear stability of time integrators (notes ch.1 sec.5).
//!
//! Every scheme is reduced to its characteristic polynomial on the model
//! problem dx/dt = alpha x (eq. 18) with z = alpha dt. From that one object
//! come the stability region (root condition), its boundary (boundary locus),
//! the axis intercepts and the discrete trajectory. The oscillator's
//! amplification matrix (sec.5.1-5.2) lives in [`oscillator`], the Verlet
//! family's step matrices on any linearised system in [`verlet`], and a
//! running system's z = lambda dt on a region, with its margin, in
//! [`overlay`]. [`geometry`] keeps what depends on the scheme alone (the
//! locus, the shaded region, the edge along a ray) once computed.

pub mod axes;
pub mod characteristic;
pub mod geometry;
pub mod locus;
pub mod model_problem;
pub mod oscillator;
pub mod overlay;
pub mod region;
pub mod runge_kutta;
pub mod schemes;
pub mod verlet;

pub use crate::integrators::Scheme;
pub use characteristic::CharPoly;
pub use schemes::{characteristic, SCHEMES};
