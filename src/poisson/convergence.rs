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
    let mut run = RateRun::new(relaxation, n, sweeps, fit_from, seed);
    while run.advance(usize::MAX) {}
    run.result()
}

/// `relaxation_rate` a few sweeps at a time, for work done in slices.
pub struct RateRun {
    pub relaxation: Relaxation,
    pub mesh: Mesh,
    pub sweeps: usize,
    pub fit_from: usize,
    e: Field,
    zero: Field,
    scratch: Field,
    work: Work,
    /// ||e_k|| so far.
    pub norms: Vec<f64>,
}

impl RateRun {
    pub fn new(
        relaxation: Relaxation,
        n: usize,
        sweeps: usize,
        fit_from: usize,
        seed: u64,
    ) -> Self {
        let mesh = Mesh::dirichlet_unit_square(n);
        let e = random_field(mesh, seed);
        let mut norms = Vec::with_capacity(sweeps + 1);
        norms.push(e.l2());
        RateRun {
            relaxation,
            mesh,
            sweeps,
            fit_from,
            e,
            zero: Field::zeros(mesh),
            scratch: Field::zeros(mesh),
            work: Work::default(),
            norms,
        }
    }

    /// Up to `max` more sweeps; false once all `sweeps` are done.
    pub fn advance(&mut self, max: usize) -> bool {
        let left = self.sweeps + 1 - self.norms.len();
        for _ in 0..left.min(max) {
            self.relaxation
                .sweep(&mut self.e, &self.zero, &mut self.scratch, &mut self.work);
            self.norms.push(self.e.l2());
        }
        self.norms.len() <= self.sweeps
    }

    /// The fraction of the sweeps done.
    pub fn progress(&self) -> f64 {
        (self.norms.len() - 1) as f64 / self.sweeps.max(1) as f64
    }

    /// The rate fitted over the sweeps done from `fit_from` on.
    pub fn result(&self) -> MeasuredRate {
        MeasuredRate {
            n: self.mesh.n,
            h: self.mesh.h,
            rate: measured_rate(&self.norms, self.fit_from, self.norms.len()),
            theory: rho_of(&self.relaxation, self.mesh.h).map(rate),
            notes: notes_rho_of(&self.relaxation, self.mesh.n).map(rate),
            norms: self.norms.clone(),
        }
    }
}
