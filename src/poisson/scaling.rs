//! The factor per iteration as the mesh is refined (notes ch.2 sec.4.2:
//! "as n -> infinity, rho -> 1. Hence a slower and slower convergence.
//! Multigrid methods have been introduced [for] this reason"), measured on
//! the Dirichlet square from a random error with f = 0, so the iterate is
//! the error and the iteration is the power method on M:
//! - relaxation: the rate -ln rho fitted over the second half of 2 n^2
//!   sweeps (Jacobi), n^2 (Gauss-Seidel, both orderings) or 40 n (optimal
//!   SOR, whose M has Jordan blocks), as `tests/poisson.rs` checks them
//!   against cos(pi h), cos^2(pi h) and Young's omega - 1;
//! - multigrid: the error's factor per cycle over the last 30 of 80
//!   cycles. The power method settles slowly here (the cycle's largest
//!   eigenvalues lie close together): V(2,1) with red-black smoothing reads
//!   0.066 over cycles 8-14, 0.075 over 15-25 and 0.080-0.082 from 50 on,
//!   at every n; fewer cycles would report a factor a long solve never sees.
//!
//! Relaxation runs up to n = 127 (2 n^2 sweeps of n^2 points grow as n^4:
//! n = 255 would take 16 times as long as all smaller sizes together);
//! multigrid up to 511. Work done a piece at a time (`work::Sliced`).

use super::convergence::RateRun;
use super::iteration::{measured_factor, Iteration};
use super::mesh::Mesh;
use super::multigrid::Config;
use super::relaxation::Relaxation;
use super::solver::{build, Options, SolverKind};
use super::theory::{omega_optimal, rate};
use crate::work::Sliced;

/// The sizes relaxation is measured at.
pub const RELAXATION_SIZES: [usize; 5] = [7, 15, 31, 63, 127];
/// The sizes multigrid is measured at.
pub const MULTIGRID_SIZES: [usize; 7] = [7, 15, 31, 63, 127, 255, 511];
/// Cycles per multigrid measurement, and the last ones the factor is taken over.
pub const CYCLES: usize = 80;
pub const CYCLE_WINDOW: usize = 30;
/// Relaxation sweeps per piece of work: about this many point updates.
const CHUNK_POINTS: usize = 1 << 19;

/// The methods measured, in `SolverKind` order (full multigrid repeats
/// its V-cycles, so it has the V-cycle's factor; the FFT is direct).
pub const METHODS: [SolverKind; 6] = [
    SolverKind::Jacobi,
    SolverKind::GaussSeidel,
    SolverKind::RedBlack,
    SolverKind::Sor,
    SolverKind::VCycle,
    SolverKind::WCycle,
];

/// The sizes `kind` is measured at.
pub fn sizes(kind: SolverKind) -> &'static [usize] {
    if kind.is_relaxation() {
        &RELAXATION_SIZES
    } else {
        &MULTIGRID_SIZES
    }
}

/// The relaxation of `kind` on the n x n square (SOR at its optimal omega),
/// with the sweeps and the fit start of the measurement.
fn relaxation_plan(kind: SolverKind, n: usize) -> Option<(Relaxation, usize)> {
    let h = 1.0 / (n + 1) as f64;
    match kind {
        SolverKind::Jacobi => Some((Relaxation::jacobi(), 2 * n * n)),
        SolverKind::GaussSeidel => Some((Relaxation::gauss_seidel(), n * n)),
        SolverKind::RedBlack => Some((Relaxation::red_black(), n * n)),
        SolverKind::Sor => Some((Relaxation::sor(omega_optimal(h)), 40 * n)),
        _ => None,
    }
}

/// One measurement under way.
enum Current {
    Relax(RateRun),
    Cycles(Iteration),
}

/// The factors of every method at every size.
pub struct RateSweep {
    pub multigrid: Config,
    pub seed: u64,
    /// factors[m][s]: METHODS[m] at sizes(METHODS[m])[s]; None until measured.
    pub factors: Vec<Vec<Option<f64>>>,
    /// (method, size) pairs in the order they are measured.
    plan: Vec<(usize, usize)>,
    next: usize,
    current: Option<Current>,
}

impl RateSweep {
    /// Multigrid with `multigrid`'s sweeps and smoother; random errors from `seed`.
    pub fn new(multigrid: Config, seed: u64) -> RateSweep {
        let mut plan = Vec::new();
        // Cheap measurements first: every method at the small sizes.
        for s in 0..MULTIGRID_SIZES.len() {
            for (m, kind) in METHODS.iter().enumerate() {
                if s < sizes(*kind).len() {
                    plan.push((m, s));
                }
            }
        }
        RateSweep {
            multigrid,
            seed,
            factors: METHODS
                .iter()
                .map(|k| vec![None; sizes(*k).len()])
                .collect(),
            plan,
            next: 0,
            current: None,
        }
    }

    pub fn done(&self) -> bool {
        self.next >= self.plan.len()
    }

    /// The measured factor of `kind` at n, if measured.
    pub fn factor(&self, kind: SolverKind, n: usize) -> Option<f64> {
        let m = METHODS.iter().position(|k| *k == kind)?;
        let s = sizes(kind).iter().position(|&v| v == n)?;
        self.factors[m][s]
    }

    /// The measured rates -ln rho of METHODS[m] as (n, rate) points.
    pub fn rates(&self, m: usize) -> Vec<(f64, f64)> {
        sizes(METHODS[m])
            .iter()
            .zip(&self.factors[m])
            .filter_map(|(&n, f)| f.map(|f| (n as f64, rate(f))))
            .collect()
    }

    /// The measurement of METHODS[m] at its size s (None if the method
    /// cannot be built there).
    fn start(&self, m: usize, s: usize) -> Option<Current> {
        let (kind, n) = (METHODS[m], sizes(METHODS[m])[s]);
        if let Some((relaxation, sweeps)) = relaxation_plan(kind, n) {
            let run = RateRun::new(relaxation, n, sweeps, sweeps / 2, self.seed);
            return Some(Current::Relax(run));
        }
        let mesh = Mesh::dirichlet_unit_square(n);
        let options = Options {
            multigrid: self.multigrid,
            ..Options::default()
        };
        let solver = build(kind, mesh, &options).ok()?;
        Some(Current::Cycles(Iteration::error_experiment(
            solver, mesh, self.seed,
        )))
    }
}

impl Sliced for RateSweep {
    fn piece(&mut self, _clock: &dyn Fn() -> f64) -> bool {
        let Some(&(m, s)) = self.plan.get(self.next) else {
            return false;
        };
        let Some(mut current) = self.current.take().or_else(|| self.start(m, s)) else {
            self.next += 1;
            return true;
        };
        let finished = match &mut current {
            Current::Relax(run) => {
                let chunk = (CHUNK_POINTS / run.mesh.unknowns()).max(1);
                (!run.advance(chunk)).then(|| libm::exp(-run.result().rate))
            }
            Current::Cycles(it) => {
                // The iteration only fails on a non-finite iterate, which
                // a contraction from a finite start never gives.
                let failed = it.step().is_err();
                let errors: Vec<f64> = it.history.iter().filter_map(|r| r.error).collect();
                (failed || it.history.len() > CYCLES)
                    .then(|| measured_factor(&errors, CYCLE_WINDOW).unwrap_or(f64::NAN))
            }
        };
        match finished {
            Some(f) => {
                self.factors[m][s] = f.is_finite().then_some(f);
                self.next += 1;
            }
            None => self.current = Some(current),
        }
        true
    }

    fn progress(&self) -> f64 {
        // Weighted by the work: relaxation at n costs about n^4.
        let weight = |&(m, s): &(usize, usize)| {
            let n = sizes(METHODS[m])[s] as f64;
            if METHODS[m].is_relaxation() {
                n * n * n * n
            } else {
                15.0 * CYCLES as f64 * n * n
            }
        };
        let total: f64 = self.plan.iter().map(weight).sum();
        let done: f64 = self.plan[..self.next.min(self.plan.len())]
            .iter()
            .map(weight)
            .sum();
        let within = match (&self.current, self.plan.get(self.next)) {
            (Some(Current::Relax(run)), Some(p)) => run.progress() * weight(p),
            _ => 0.0,
        };
        ((done + within) / total).min(1.0)
    }
}
