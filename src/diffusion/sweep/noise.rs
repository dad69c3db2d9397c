//! The random walk's noise against the number of walkers N (notes
//! sec.3.2: "its slow convergence: O(N^-1/2)"): for each N, SEEDS walks
//! from t = 0 to t_end; the RMS over the seeds of the effective viscosity's
//! relative error nu_eff / nu - 1 (nu_eff from <|x|^2> = 2 d nu t) and of
//! the field's relative L2 error (walkers binned on the lattice with M4').
//! Seeds are seed, seed + 1, ...: the same seed gives the same sweep.

use super::steps_to;
use crate::diffusion::exact::Problem;
use crate::diffusion::random_walk::RandomWalk;
use crate::diffusion::state::DiffusionMethod;
use crate::numerics::fit::log_log_slope;
use crate::remeshing::Grid;
use crate::work::Sliced;

/// Walkers of the sweep: 10^2 to 10^5 in half decades.
pub const WALKERS: [usize; 7] = [100, 316, 1_000, 3_162, 10_000, 31_623, 100_000];
/// Walks per N.
pub const SEEDS: u64 = 8;
/// Steps of each walk (its Gaussian steps are exact in distribution for
/// any dt, so the count only sets the cost).
pub const WALK_STEPS: u64 = 10;

pub struct NoiseSweep {
    problem: Problem,
    nu: f64,
    t_end: f64,
    mesh: [Grid; 2],
    seed: u64,
    /// RMS over the seeds, per N (NaN until measured).
    pub viscosity: Vec<f64>,
    pub field: Vec<f64>,
    /// Sums of squares of the point under way, and the walk under way.
    sums: (f64, f64),
    next: (usize, u64),
    active: Option<RandomWalk>,
    pub failures: Vec<String>,
}

impl NoiseSweep {
    pub fn new(problem: Problem, nu: f64, t_end: f64, mesh: [Grid; 2], seed: u64) -> Self {
        NoiseSweep {
            problem,
            nu,
            t_end,
            mesh,
            seed,
            viscosity: vec![f64::NAN; WALKERS.len()],
            field: vec![f64::NAN; WALKERS.len()],
            sums: (0.0, 0.0),
            next: (0, 0),
            active: None,
            failures: Vec::new(),
        }
    }

    pub fn t_end(&self) -> f64 {
        self.t_end
    }

    pub fn done(&self) -> bool {
        self.next.0 >= WALKERS.len()
    }

    /// The fitted slope of the viscosity's RMS error against N, once done.
    pub fn viscosity_slope(&self) -> Option<f64> {
        self.slope(&self.viscosity)
    }

    /// The fitted slope of the field's RMS error against N, once done.
    pub fn field_slope(&self) -> Option<f64> {
        self.slope(&self.field)
    }

    fn slope(&self, errors: &[f64]) -> Option<f64> {
        let points: Vec<(f64, f64)> = WALKERS
            .iter()
            .zip(errors)
            .map(|(&n, &e)| (n as f64, e))
            .collect();
        let s = log_log_slope(&points);
        (self.done() && s.is_finite()).then_some(s)
    }

    /// Records one finished walk; moves to the next seed or N.
    fn finish(&mut self, walk: &RandomWalk) {
        let nu_eff = walk.effective_viscosity().unwrap_or(f64::NAN);
        let field = walk.error(&self.problem).unwrap_or(f64::NAN);
        let e = nu_eff / self.nu - 1.0;
        self.sums.0 += e * e;
        self.sums.1 += field * field;
        let (k, s) = self.next;
        if s + 1 < SEEDS {
            self.next = (k, s + 1);
            return;
        }
        let n = SEEDS as f64;
        self.viscosity[k] = libm::sqrt(self.sums.0 / n);
        self.field[k] = libm::sqrt(self.sums.1 / n);
        self.sums = (0.0, 0.0);
        self.next = (k + 1, 0);
    }
}

impl Sliced for NoiseSweep {
    /// One step of a walk (or starting one).
    fn piece(&mut self, _clock: &dyn Fn() -> f64) -> bool {
        if self.done() {
            return false;
        }
        let Some(walk) = self.active.as_mut() else {
            let (k, s) = self.next;
            let (_, dt) = steps_to(self.t_end, self.t_end / WALK_STEPS as f64);
            let seed = self.seed.wrapping_add(s);
            match RandomWalk::from_problem(
                &self.problem,
                WALKERS[k],
                (self.nu, dt),
                seed,
                self.mesh,
            ) {
                Ok(w) => self.active = Some(w),
                Err(e) => {
                    self.failures.push(e);
                    self.next = (WALKERS.len(), 0);
                }
            }
            return true;
        };
        // A walk cannot blow up: its step has no failure.
        let _ = walk.step();
        if walk.steps() >= WALK_STEPS {
            if let Some(w) = self.active.take() {
                self.finish(&w);
            }
        }
        true
    }

    fn progress(&self) -> f64 {
        let (k, s) = self.next;
        let within = self
            .active
            .as_ref()
            .map_or(0.0, |w| w.steps() as f64 / WALK_STEPS as f64);
        let done = (k as f64 + (s as f64 + within) / SEEDS as f64) / WALKERS.len() as f64;
        done.min(1.0)
    }
}
