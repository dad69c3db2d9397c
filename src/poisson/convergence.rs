//! The iteration-matrix view measured (notes ch.2 sec.4.2): on Delta_h u =
//! 0 the iterate is the error, e^{k} = M^k e^0, so relaxing a random field
//! is the power method on M and -ln(||e^{k+1}|| / ||e^k||) tends to
//! -ln rho(M). The measured rate is set beside the exact radius and the
//! notes' estimate.

use super::iteration::measured_rate;
use super::mesh::{Field, Mesh};
use super::operator::Work;
use super::problems::random_field;
use super::relaxation::Relaxation;
use super::theory::{notes_rho_of, rate, rho_of};

/// One measured asymptotic rate.
#[derive(Clone, Debug, PartialEq)]
pub struct MeasuredRate {
    pub n: usize,
    pub h: f64,
    /// -ln rho measured: minus the fitted slope of ln ||e_k|| over the fit
    /// window.
    pub rate: f64,
    /// -ln rho(M) from the exact radius (None where no formula is known).
    pub theory: Option<f64>,
    /// -ln of the notes' 1 - pi^2/(2 n^2) or 1 - pi^2/n^2.
    pub notes: Option<f64>,
    /// ||e_k||, k = 0..=sweeps.
    pub norms: Vec<f64>,
}

impl MeasuredRate {
    /// The measured factor per sweep, exp(-rate).
    pub fn factor(&self) -> f64 {
        libm::exp(-self.rate)
    }
}

/// Relaxes a random error on the n x n Dirichlet square for `sweeps`
/// sweeps and fits the rate over the sweeps from `fit_from` on (the
/// faster modes have died there).
pub fn relaxation_rate(
    relaxation: Relaxation,
    n: usize,
    sweeps: usize,
    fit_from: usize,
    seed: u64,
) -> MeasuredRate {
    let mesh = Mesh::dirichlet_unit_square(n);
    let mut e = random_field(mesh, seed);
    let zero = Field::zeros(mesh);
    let mut scratch = Field::zeros(mesh);
    let mut work = Work::default();
    let mut norms = Vec::with_capacity(sweeps + 1);
    norms.push(e.l2());
    for _ in 0..sweeps {
        relaxation.sweep(&mut e, &zero, &mut scratch, &mut work);
        norms.push(e.l2());
    }
    MeasuredRate {
        n,
        h: mesh.h,
        rate: measured_rate(&norms, fit_from, norms.len()),
        theory: rho_of(&relaxation, mesh.h).map(rate),
        notes: notes_rho_of(&relaxation, n).map(rate),
        norms,
    }
}
