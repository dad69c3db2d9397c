//! Rapid elliptic solvers (notes ch.2 sec.4.2's third family): the FFT on
//! the periodic box, the discrete sine transform on the Dirichlet square,
//! and the free-space solve by domain doubling, all on rustfft.

pub mod dirichlet;
pub mod fft2;
pub mod free_space;
pub mod periodic;

pub use dirichlet::DirichletDst;
pub use fft2::FftBackend;
pub use free_space::FreeSpace;
pub use periodic::{PeriodicFft, Symbol};
