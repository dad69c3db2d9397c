//! The treecode's error against the opening angle theta and the multipole
//! order p on one particle set: the relative L2 error of the field
//! against the direct sum, over the first `TARGETS` particles (they are in
//! random order, so they sample the set), one (theta, p) per piece of work
//! (`work::Sliced`). The truncation error of order p falls as theta^p
//! (Greengard & Rokhlin 1987: (R/d)^p with R/d < theta), so the curves
//! fan out by p and fall with theta.

use super::direct::{direct_sum, Evaluation};
use super::kernel::Smoothing;
use super::treecode::{Params, Treecode};
use crate::work::Sliced;

/// The opening angles of the study.
pub const THETAS: [f64; 9] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9];
/// The multipole orders of the study.
pub const ORDERS: [usize; 5] = [1, 2, 4, 8, 16];
/// Targets the errors are measured on, at most.
pub const TARGETS: usize = 1000;

/// One treecode's error and cost on the study's targets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub error: f64,
    /// Interactions per target (particle-particle plus particle-cell).
    pub interactions: f64,
}

/// The study, and the chosen (theta, p) first.
pub struct AccuracySweep {
    points: Vec<[f64; 2]>,
    charges: Vec<f64>,
    pub kernel: Smoothing,
    /// The chosen parameters (their point is measured first).
    pub chosen: Params,
    reference: Option<Evaluation>,
    pub chosen_point: Option<Point>,
    /// grid[p][t]: ORDERS[p] at THETAS[t].
    pub grid: Vec<Vec<Option<Point>>>,
    /// Why a treecode could not be built, if one could not.
    pub failure: Option<String>,
    next: usize,
}

impl AccuracySweep {
    pub fn new(
        points: Vec<[f64; 2]>,
        charges: Vec<f64>,
        kernel: Smoothing,
        chosen: Params,
    ) -> Self {
        AccuracySweep {
            points,
            charges,
            kernel,
            chosen,
            reference: None,
            chosen_point: None,
            grid: vec![vec![None; THETAS.len()]; ORDERS.len()],
            failure: None,
            next: 0,
        }
    }

    /// The targets: the first TARGETS particles.
    pub fn targets(&self) -> &[[f64; 2]] {
        &self.points[..self.points.len().min(TARGETS)]
    }

    fn total() -> usize {
        2 + ORDERS.len() * THETAS.len()
    }

    pub fn done(&self) -> bool {
        self.next >= Self::total()
    }

    fn measure(&self, params: Params) -> Result<Point, String> {
        let reference = self.reference.as_ref().ok_or("no reference yet")?;
        let tree = Treecode::new(&self.points, &self.charges, params)?;
        let e = tree.evaluate(self.targets(), &self.kernel, false);
        Ok(Point {
            error: e.relative_error(reference),
            interactions: e.counters.interactions() as f64 / self.targets().len().max(1) as f64,
        })
    }
}

impl Sliced for AccuracySweep {
    fn piece(&mut self, _clock: &dyn Fn() -> f64) -> bool {
        if self.done() {
            return false;
        }
        let k = self.next;
        self.next += 1;
        if k == 0 {
            let t = self.targets().to_vec();
            self.reference = Some(direct_sum(
                &self.points,
                &self.charges,
                &t,
                &self.kernel,
                false,
            ));
            return true;
        }
        let params = match k {
            1 => self.chosen,
            _ => Params {
                theta: THETAS[(k - 2) % THETAS.len()],
                order: ORDERS[(k - 2) / THETAS.len()],
                ..self.chosen
            },
        };
        match (self.measure(params), k) {
            (Ok(p), 1) => self.chosen_point = Some(p),
            (Ok(p), _) => self.grid[(k - 2) / THETAS.len()][(k - 2) % THETAS.len()] = Some(p),
            (Err(e), _) => self.failure = Some(e),
        }
        true
    }

    fn progress(&self) -> f64 {
        self.next as f64 / Self::total() as f64
    }
}
