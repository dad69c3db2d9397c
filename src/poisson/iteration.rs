//! A solve advanced one iteration at a time, with its residual (and error)
//! history: what a scene steps, and what the convergence factors are
//! measured from.

use super::mesh::{Field, Mesh};
use super::operator::{residual_norm, Work};
use super::problems::{error_norm, random_field};
use super::solver::Solver;

/// One iteration's measurements.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    pub iteration: usize,
    /// Grid L2 norm of f - Delta_h u.
    pub residual: f64,
    /// Grid L2 norm of u - exact, when the exact solution is known.
    pub error: Option<f64>,
    /// The solver's estimated flops so far.
    pub flops: u64,
}

/// A solver, its iterate and the history.
pub struct Iteration {
    pub solver: Box<dyn Solver>,
    pub u: Field,
    pub f: Field,
    pub exact: Option<Field>,
    /// The solver's operation counters (measurements not included).
    pub work: Work,
    pub history: Vec<Record>,
}

impl Iteration {
    /// Starts from `u0` (whose ring holds any Dirichlet values) and records
    /// iteration 0.
    pub fn new(solver: Box<dyn Solver>, u0: Field, f: Field, exact: Option<Field>) -> Iteration {
        let mut it = Iteration {
            solver,
            u: u0,
            f,
            exact,
            work: Work::default(),
            history: Vec::new(),
        };
        let r = it.measure(0);
        it.history.push(r);
        it
    }

    /// The sweep view: Delta_h u = 0 from a random initial error, so the
    /// iterate is the error field e^k = M^k e^0 (exact solution zero).
    pub fn error_experiment(solver: Box<dyn Solver>, mesh: Mesh, seed: u64) -> Iteration {
        let zero = Field::zeros(mesh);
        Iteration::new(solver, random_field(mesh, seed), zero.clone(), Some(zero))
    }

    fn measure(&self, iteration: usize) -> Record {
        let mut scratch = Work::default();
        Record {
            iteration,
            residual: residual_norm(&self.u, &self.f, &mut scratch),
            error: self.exact.as_ref().map(|e| error_norm(&self.u, e)),
            flops: self.work.flops,
        }
    }

    /// One iteration of the solver; Err if the iterate stopped being finite.
    pub fn step(&mut self) -> Result<Record, String> {
        self.solver.iterate(&mut self.u, &self.f, &mut self.work);
        let k = self.history.len();
        if !self.u.is_finite() {
            return Err(format!(
                "{}: the iterate is not finite after iteration {k}",
                self.solver.name()
            ));
        }
        let r = self.measure(k);
        self.history.push(r);
        Ok(r)
    }

    /// The error field u - exact (the picture of what the sweeps left).
    pub fn error_field(&self) -> Option<Field> {
        self.exact.as_ref().map(|e| self.u.minus(e))
    }

    /// The measured convergence factor per iteration: the geometric mean
    /// of residual ratios over the last `window` iterations (None until
    /// there are that many, or when the residual reached zero).
    pub fn factor(&self, window: usize) -> Option<f64> {
        let res: Vec<f64> = self.history.iter().map(|r| r.residual).collect();
        measured_factor(&res, window)
    }
}

/// The geometric-mean reduction per step over the last `window` steps of
/// a sequence of norms.
pub fn measured_factor(norms: &[f64], window: usize) -> Option<f64> {
    if window == 0 || norms.len() <= window {
        return None;
    }
    let last = norms[norms.len() - 1];
    let first = norms[norms.len() - 1 - window];
    (first > 0.0 && last > 0.0).then(|| libm::pow(last / first, 1.0 / window as f64))
}

/// The asymptotic rate -ln rho from norms e_k: minus the least-squares
/// slope of ln e_k against k over k in [from, to).
pub fn measured_rate(norms: &[f64], from: usize, to: usize) -> f64 {
    let pts: Vec<(f64, f64)> = (from..to.min(norms.len()))
        .filter(|&k| norms[k] > 0.0)
        .map(|k| (k as f64, libm::log(norms[k])))
        .collect();
    -crate::numerics::fit::line(&pts).0
}

/// The factor per iteration once a solve has settled, from its norms
/// (n_0, n_1, ...): the geometric mean over the last `window` steps that
/// all stay above `floor` times n_0 (below it the norms are round-off),
/// leaving out the first `skip` steps (a transient, or full multigrid's
/// first pass, which is not one of its cycles). None with fewer than two
/// such steps.
pub fn settled_factor(norms: &[f64], floor: f64, window: usize, skip: usize) -> Option<f64> {
    let first = *norms.first()?;
    if first <= 0.0 {
        return None;
    }
    let above = norms.iter().take_while(|&&v| v > floor * first).count();
    let end = above.checked_sub(1)?;
    let start = end.saturating_sub(window).max(skip);
    (end >= start + 2).then(|| libm::pow(norms[end] / norms[start], 1.0 / (end - start) as f64))
}

#[cfg(test)]
mod tests {
    use super::settled_factor;

    #[test]
    fn the_settled_factor_skips_the_transient_and_stops_at_the_floor() {
        // 1, then 0.1 per step down to 1e-14, then stuck at round-off.
        let mut norms = vec![1.0, 0.5];
        for k in 1..14 {
            norms.push(0.5 * libm::pow(0.1, k as f64));
        }
        norms.extend([3e-15, 2e-15, 3e-15]);
        let f = settled_factor(&norms, 1e-11, 5, 1).expect("enough steps");
        assert!((f - 0.1).abs() < 1e-12, "{f}");
        assert_eq!(settled_factor(&norms[..3], 1e-11, 5, 1), None);
        assert_eq!(settled_factor(&[0.0, 0.0, 0.0], 1e-11, 5, 0), None);
    }
}
