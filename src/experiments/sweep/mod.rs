//! The integrators scene's sweeps as resumable work (`crate::work`):
//! reversibility against the number of steps N, global and local error
//! against dt (convergence), and error against force evaluations and wall
//! time (work-precision). Long runs step in chunks and look at the clock in
//! between, so a page stays responsive.
//!
//! The dt grid halves dt from t_final / n0 (n0 = 16 steps per period).
//! A convergence sweep takes at least [`DT_POINTS`] points and goes on,
//! halving dt, until a scheme's errors fall at one slope over a few points
//! (see [`fit_order`]): a first-order scheme on Kepler needs a far smaller
//! dt than RK4 before its error is asymptotic.

mod convergence;

use super::measures::{distance, reference, reversibility, run, State, Work};
use crate::integrators::{Counted, Integrator, Scheme};
use crate::problems::TestProblem;
use crate::work::{Sliced, Timing};
use std::collections::VecDeque;

/// Step counts of the reversibility experiment.
pub const REVERSAL_STEPS: [u64; 7] = [10, 30, 100, 300, 1000, 3000, 10000];
/// Points of a dt sweep at least (each halves dt).
pub const DT_POINTS: usize = 10;
/// And at most, for a scheme whose errors stay above the fit band.
pub const MAX_POINTS: usize = 16;
/// A sweep run longer than this many steps is not made.
pub const MAX_STEPS: u64 = 2_000_000;
/// Steps a long run takes between looks at the clock.
const CHUNK: u64 = 4096;
/// Work-precision timing: a run shorter than this is timed again in
/// batches of this length (the fastest of TIMING_BATCHES), so the wall
/// time is the method's, not the clock's resolution.
pub const TIMING_MS: f64 = 3.0;
const TIMING_BATCHES: u32 = 3;

/// What a sweep measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Reversibility,
    Convergence,
    WorkPrecision,
}

#[derive(Clone, Copy, Debug)]
enum Job {
    Reference,
    Reversal { track: usize, k: usize },
    Convergence { track: usize, k: usize },
    Work { track: usize, k: usize },
}

/// A work run too short for the clock, timed again a batch per piece.
struct Retiming {
    track: usize,
    k: usize,
    run: Work,
    timing: Timing,
}

/// A convergence or work run under way.
struct Active {
    job: Job,
    integrator: Box<dyn Integrator>,
    done: u64,
    total: u64,
    forces: u64,
    /// Milliseconds spent stepping (not waiting between frames).
    millis: f64,
}

pub struct Sweep {
    pub kind: Kind,
    schemes: Vec<Scheme>,
    substeps: u32,
    dt: f64,
    pub t_final: f64,
    /// Steps of each dt point: t_final / steps is the dt.
    pub steps: Vec<u64>,
    problem: Box<dyn TestProblem>,
    jobs: VecDeque<Job>,
    active: Option<Active>,
    retiming: Option<Retiming>,
    total: usize,
    reference: Option<Result<State, String>>,
    /// Distance from the start after N forward, N back, per track and N.
    pub reversal: Vec<Vec<f64>>,
    /// Global and local errors per track and dt point (NaN: not run).
    pub global: Vec<Vec<f64>>,
    pub local: Vec<Vec<f64>>,
    pub work: Vec<Vec<Option<Work>>>,
    /// Convergence: tracks whose dt points are all taken.
    finished: usize,
}

impl Sweep {
    /// A sweep of `kind` for each scheme on `problem`; `dt` is the
    /// reversibility experiment's step, `t_final` the dt sweeps' time.
    pub fn new(
        kind: Kind,
        problem: Box<dyn TestProblem>,
        schemes: &[Scheme],
        (dt, t_final, substeps): (f64, f64, u32),
    ) -> Self {
        let n0 = ((16.0 * t_final / problem.period()).ceil() as u64).max(8);
        let points = if kind == Kind::Convergence {
            MAX_POINTS
        } else {
            DT_POINTS
        };
        let steps: Vec<u64> = (0..points).map(|k| n0 << k).collect();
        let tracks = schemes.len();
        let mut jobs = VecDeque::new();
        match kind {
            Kind::Reversibility => {
                for track in 0..tracks {
                    jobs.extend((0..REVERSAL_STEPS.len()).map(|k| Job::Reversal { track, k }));
                }
            }
            Kind::Convergence => {
                jobs.push_back(Job::Reference);
                if tracks > 0 {
                    jobs.push_back(Job::Convergence { track: 0, k: 0 });
                }
            }
            Kind::WorkPrecision => {
                jobs.push_back(Job::Reference);
                for track in 0..tracks {
                    jobs.extend((0..DT_POINTS).map(|k| Job::Work { track, k }));
                }
            }
        }
        Sweep {
            kind,
            schemes: schemes.to_vec(),
            substeps,
            dt,
            t_final,
            problem,
            total: jobs.len(),
            jobs,
            active: None,
            retiming: None,
            reference: None,
            reversal: vec![vec![f64::NAN; REVERSAL_STEPS.len()]; tracks],
            global: vec![vec![f64::NAN; points]; tracks],
            local: vec![vec![f64::NAN; points]; tracks],
            work: vec![vec![None; points]; tracks],
            finished: 0,
            steps,
        }
    }

    pub fn problem(&self) -> &dyn TestProblem {
        self.problem.as_ref()
    }

    pub fn done(&self) -> bool {
        self.jobs.is_empty() && self.active.is_none() && self.retiming.is_none()
    }

    /// The dt of each point of the grid.
    pub fn dts(&self) -> Vec<f64> {
        self.steps
            .iter()
            .map(|&n| self.t_final / n as f64)
            .collect()
    }

    /// Points of the grid any scheme has run (the convergence series' rows).
    pub fn points_taken(&self) -> usize {
        let taken = |row: &Vec<f64>| row.iter().rposition(|e| !e.is_nan()).map_or(0, |k| k + 1);
        match self.kind {
            Kind::Convergence => self
                .global
                .iter()
                .map(taken)
                .max()
                .unwrap_or(0)
                .max(DT_POINTS),
            _ => DT_POINTS,
        }
    }

    /// Why the reference run failed, if it did.
    pub fn reference_failure(&self) -> Option<&str> {
        match &self.reference {
            Some(Err(why)) => Some(why),
            _ => None,
        }
    }

    fn fresh(&self, track: usize) -> Box<dyn Integrator> {
        self.schemes[track].build(self.substeps)
    }

    /// Short jobs run whole; long runs become `Active` and step in chunks.
    fn run(&mut self, job: Job) {
        let p = self.problem.as_ref();
        match job {
            Job::Reference => {
                let r = reference(p, self.t_final, super::REFERENCE_STEPS);
                self.reference = Some(r.map_err(|e| format!("the RK4 reference run failed: {e}")));
            }
            Job::Reversal { track, k } => {
                let d = reversibility(p, self.fresh(track).as_mut(), self.dt, REVERSAL_STEPS[k]);
                self.reversal[track][k] = d.unwrap_or(f64::NAN);
            }
            Job::Convergence { track, k } | Job::Work { track, k } => {
                if let Job::Convergence { .. } = job {
                    self.local[track][k] =
                        self.local_error(track, self.t_final / self.steps[k] as f64);
                }
                let total = self.steps[k];
                if total > MAX_STEPS || self.reference_failure().is_some() {
                    return self.next_convergence(job);
                }
                let mut integrator = self.fresh(track);
                let (x0, v0) = p.initial();
                let counted = Counted::new(p);
                match integrator.start(&counted, &x0, &v0, self.t_final / total as f64) {
                    Ok(()) => {
                        let forces = counted.forces();
                        self.active = Some(Active {
                            job,
                            integrator,
                            done: 0,
                            total,
                            forces,
                            millis: 0.0,
                        });
                    }
                    Err(_) => {
                        if let Job::Convergence { .. } = job {
                            self.global[track][k] = f64::INFINITY;
                        }
                        self.next_convergence(job)
                    }
                }
            }
        }
    }

    /// One chunk of the active run; records its result when it ends.
    fn advance(&mut self, clock: &dyn Fn() -> f64) {
        let Some(a) = self.active.as_mut() else {
            return;
        };
        let counted = Counted::new(self.problem.as_ref());
        let begin = clock();
        let chunk = CHUNK.min(a.total - a.done);
        let mut failed = false;
        for _ in 0..chunk {
            if a.integrator.step(&counted).is_err() {
                failed = true;
                break;
            }
        }
        a.millis += clock() - begin;
        a.forces += counted.forces();
        a.done += chunk;
        if !failed && a.done < a.total {
            return;
        }
        let Some(a) = self.active.take() else {
            return;
        };
        let Some(Ok(r)) = &self.reference else {
            return;
        };
        let (_, x, v) = a.integrator.state();
        // A failed run is an infinite error (NaN: a point not run).
        let error = if failed {
            f64::INFINITY
        } else {
            distance(x, v, &r.0, &r.1)
        };
        match a.job {
            Job::Convergence { track, k } => {
                self.global[track][k] = error;
                self.next_convergence(a.job);
            }
            Job::Work { track, k } if !failed => {
                let run = Work {
                    steps: a.total,
                    error,
                    forces: a.forces,
                    millis: a.millis,
                };
                if a.millis >= TIMING_MS {
                    self.work[track][k] = Some(run);
                } else {
                    // Too short for the clock: timed again, a batch per piece.
                    self.retiming = Some(Retiming {
                        track,
                        k,
                        run,
                        timing: Timing::new(TIMING_MS, TIMING_BATCHES),
                    });
                }
            }
            _ => {}
        }
    }

    /// One batch of a short work run timed again; its point is set when
    /// the last batch is taken.
    fn retime(&mut self, clock: &dyn Fn() -> f64) {
        let Some(r) = self.retiming.as_mut() else {
            return;
        };
        let (p, scheme) = (self.problem.as_ref(), self.schemes[r.track]);
        let (steps, substeps) = (r.run.steps, self.substeps);
        let dt = self.t_final / steps as f64;
        let Some(millis) = r.timing.batch(clock, || {
            let _ = run(p, scheme.build(substeps).as_mut(), dt, steps);
        }) else {
            return;
        };
        let (track, k, work) = (r.track, r.k, r.run);
        self.work[track][k] = Some(Work { millis, ..work });
        self.retiming = None;
    }
}

impl Sliced for Sweep {
    fn piece(&mut self, clock: &dyn Fn() -> f64) -> bool {
        if self.retiming.is_some() {
            self.retime(clock);
        } else if self.active.is_some() {
            self.advance(clock);
        } else if let Some(job) = self.jobs.pop_front() {
            self.run(job);
        } else {
            return false;
        }
        true
    }

    fn progress(&self) -> f64 {
        if self.done() {
            return 1.0;
        }
        match self.kind {
            Kind::Convergence => {
                let tracks = self.schemes.len().max(1) as f64;
                let current = self.global.get(self.finished).map_or(0.0, |row| {
                    let taken = row.iter().filter(|e| !e.is_nan()).count();
                    (taken as f64 / DT_POINTS as f64).min(0.99)
                });
                (self.finished as f64 + current) / tracks
            }
            _ => 1.0 - self.jobs.len() as f64 / self.total.max(1) as f64,
        }
    }
}
