//! The convergence sweep's choice of points: when a track has enough
//! (a settled fit, round-off, or the step budget), its local error, and
//! the order fitted to its errors (see [`fit_order`]).

use super::super::fit::{fit_order, settled_at_the_finest, FIT_BAND};
use super::super::measures::{local_error, stormer_position_local_error};
use super::{Job, Sweep, DT_POINTS, MAX_STEPS};
use crate::integrators::Scheme;

impl Sweep {
    /// After convergence point k of a track: its next point, or the next
    /// track's first.
    pub(super) fn next_convergence(&mut self, job: Job) {
        let Job::Convergence { track, k } = job else {
            return;
        };
        if self.wants_more(track, k) {
            self.jobs.push_front(Job::Convergence { track, k: k + 1 });
        } else {
            self.finished += 1;
            if track + 1 < self.schemes.len() {
                self.jobs.push_front(Job::Convergence {
                    track: track + 1,
                    k: 0,
                });
            }
        }
    }

    /// A track takes DT_POINTS points, and more while its errors give no
    /// fit and are still above round-off.
    fn wants_more(&self, track: usize, k: usize) -> bool {
        if k + 1 >= self.steps.len() || self.steps[k + 1] > MAX_STEPS {
            return false;
        }
        if k + 1 < DT_POINTS {
            return true;
        }
        let points: Vec<(f64, f64)> = self
            .dts()
            .into_iter()
            .zip(self.global[track][..=k].iter().copied())
            .collect();
        let settled = settled_at_the_finest(&points);
        let e = &self.global[track];
        // Past round-off, or errors that grow as dt shrinks: no finer point helps.
        let floor = e[k] <= FIT_BAND.0 || (e[k] > e[k - 1] && e[k - 1].is_finite());
        !settled && !floor
    }

    /// One step from exact data; the position form for the Stormer family;
    /// nothing for multistep schemes (their first step is the starter's).
    pub(super) fn local_error(&self, track: usize, dt: f64) -> f64 {
        let p = self.problem.as_ref();
        let e = match self.schemes[track] {
            Scheme::StormerVerlet | Scheme::VelocityCorrectedVerlet => {
                stormer_position_local_error(p, dt)
            }
            Scheme::Ab2 | Scheme::Ab3 | Scheme::TwoStepLeapfrog => return f64::NAN,
            _ => local_error(p, self.fresh(track).as_mut(), dt),
        };
        e.unwrap_or(f64::INFINITY)
    }

    /// The order fitted to a track's errors on the grid, or why not
    /// (see [`fit_order`]).
    pub fn fitted(&self, errors: &[f64]) -> Result<f64, String> {
        let points: Vec<(f64, f64)> = self.dts().into_iter().zip(errors.iter().copied()).collect();
        fit_order(&points).map(|f| f.0)
    }
}
