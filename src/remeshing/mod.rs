//! Regularising a distorted particle set (notes ch.2 sec.2.3): remeshing by
//! interpolation onto a mesh (eq. 49), and Beale's method, which keeps the
//! particles and solves for new strengths (sec.2.3.1).

pub mod beale;
pub mod comparison;
pub mod experiment;
pub mod flows;
pub mod p2m;

pub use p2m::{remesh_1d, remesh_2d, Grid};
