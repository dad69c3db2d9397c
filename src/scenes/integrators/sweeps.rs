//! The background sweeps of the integrators scene, run as small jobs in
//! slices (a page stays responsive): reversibility against N (overview),
//! global and local error against dt (convergence), and error against force
//! evaluations and wall time (work-precision).

use crate::integrators::experiments::*;
use crate::integrators::{build, Counted, Integrator, SchemeInfo};
use crate::numerics::fit::log_log_slope;
use crate::problems::TestProblem;
use crate::scenes::{Params, Series};
use std::collections::VecDeque;

/// Step counts of the reversibility experiment.
pub const REVERSAL_STEPS: [u64; 7] = [10, 30, 100, 300, 1000, 3000, 10000];
/// Points of the dt sweeps (each halves dt).
pub const DT_POINTS: u32 = 10;
/// A sweep run longer than this many steps is skipped (left empty).
const MAX_STEPS: u64 = 2_000_000;
/// Errors inside this band are fitted for the order: below it round-off
/// takes over, above it the asymptotic regime has not begun.
pub const FIT_BAND: (f64, f64) = (1e-11, 1e-2);

/// Steps a long run takes between looks at the clock.
const CHUNK: u64 = 4096;

/// A convergence or work run under way: resumable across slices.
struct Active {
    job: Job,
    integrator: Box<dyn Integrator>,
    done: u64,
    total: u64,
    forces: u64,
    /// Milliseconds spent stepping (not waiting between frames).
    millis: f64,
}

#[derive(Clone, Copy)]
enum Job {
    Reference,
    Reversal { track: usize, k: usize },
    Convergence { track: usize, k: usize },
    Work { track: usize, k: usize },
}

pub struct Sweeps {
    infos: Vec<&'static SchemeInfo>,
    substeps: u32,
    dt: f64,
    t_final: f64,
    /// Steps of each dt point: t_final / steps is the dt.
    pub steps: Vec<u64>,
    jobs: VecDeque<Job>,
    active: Option<Active>,
    total: usize,
    reference: Option<(Vec<f64>, Vec<f64>)>,
    pub reversal: Vec<Vec<f64>>,
    pub global: Vec<Vec<f64>>,
    pub local: Vec<Vec<f64>>,
    pub work: Vec<Vec<Option<Work>>>,
}

impl Sweeps {
    pub fn plan(
        view: &str,
        infos: &[&'static SchemeInfo],
        p: &Params,
        period: f64,
        dt: f64,
        substeps: u32,
    ) -> Self {
        let t_final = p.number("t_final");
        let n0 = ((16.0 * t_final / period).ceil() as u64).max(8);
        let steps: Vec<u64> = (0..DT_POINTS).map(|k| n0 << k).collect();
        let tracks = infos.len();
        let mut jobs = VecDeque::new();
        let each = |make: fn(usize, usize) -> Job, count: usize, jobs: &mut VecDeque<Job>| {
            for track in 0..tracks {
                for k in 0..count {
                    jobs.push_back(make(track, k));
                }
            }
        };
        match view {
            "convergence" => {
                jobs.push_back(Job::Reference);
                each(
                    |track, k| Job::Convergence { track, k },
                    steps.len(),
                    &mut jobs,
                );
            }
            "work-precision" => {
                jobs.push_back(Job::Reference);
                each(|track, k| Job::Work { track, k }, steps.len(), &mut jobs);
            }
            _ => each(
                |track, k| Job::Reversal { track, k },
                REVERSAL_STEPS.len(),
                &mut jobs,
            ),
        }
        Sweeps {
            infos: infos.to_vec(),
            substeps,
            dt,
            t_final,
            total: jobs.len(),
            jobs,
            active: None,
            reference: None,
            reversal: vec![vec![f64::NAN; REVERSAL_STEPS.len()]; tracks],
            global: vec![vec![f64::NAN; steps.len()]; tracks],
            local: vec![vec![f64::NAN; steps.len()]; tracks],
            work: vec![vec![None; steps.len()]; tracks],
            steps,
        }
    }

    pub fn progress(&self) -> f64 {
        if self.total == 0 {
            1.0
        } else {
            1.0 - self.jobs.len() as f64 / self.total as f64
        }
    }

    pub fn t_final(&self) -> f64 {
        self.t_final
    }

    pub fn dts(&self) -> Vec<f64> {
        self.steps
            .iter()
            .map(|&n| self.t_final / n as f64)
            .collect()
    }

    pub fn done(&self) -> bool {
        self.jobs.is_empty() && self.active.is_none()
    }

    /// Runs jobs until `budget_ms` has passed; Some(progress) while any remain.
    pub fn work(
        &mut self,
        p: &dyn TestProblem,
        clock: &dyn Fn() -> f64,
        budget_ms: f64,
    ) -> Option<f64> {
        if self.done() {
            return None;
        }
        let begin = clock();
        while !self.done() && clock() - begin < budget_ms {
            if self.active.is_some() {
                self.advance(p, clock);
            } else if let Some(job) = self.jobs.pop_front() {
                self.run(p, job);
            }
        }
        (!self.done()).then(|| self.progress())
    }

    /// Short jobs run whole; long runs become `Active` and step in chunks.
    fn run(&mut self, p: &dyn TestProblem, job: Job) {
        let fresh = |t: usize| build(self.infos[t].name, self.substeps).expect("a known scheme");
        match job {
            Job::Reference => self.reference = Some(reference(p, self.t_final, REFERENCE_STEPS)),
            Job::Reversal { track, k } => {
                let d = reversibility(p, fresh(track).as_mut(), self.dt, REVERSAL_STEPS[k]);
                self.reversal[track][k] = d.unwrap_or(f64::NAN);
            }
            Job::Convergence { track, k } | Job::Work { track, k } => {
                if let Job::Convergence { .. } = job {
                    self.local[track][k] =
                        self.local_error(p, track, self.t_final / self.steps[k] as f64);
                }
                let total = self.steps[k];
                if total > MAX_STEPS {
                    return;
                }
                let mut integrator = fresh(track);
                let (x0, v0) = p.initial();
                let counted = Counted::new(p);
                if integrator
                    .start(&counted, &x0, &v0, self.t_final / total as f64)
                    .is_ok()
                {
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
            }
        }
    }

    /// One chunk of the active run; records its result when it ends.
    fn advance(&mut self, p: &dyn TestProblem, clock: &dyn Fn() -> f64) {
        let Some(a) = self.active.as_mut() else {
            return;
        };
        let counted = Counted::new(p);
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
        let a = self.active.take().expect("an active run");
        let r = self.reference.as_ref().expect("the reference runs first");
        let (_, x, v) = a.integrator.state();
        let error = if failed {
            f64::NAN
        } else {
            distance(x, v, &r.0, &r.1)
        };
        match a.job {
            Job::Convergence { track, k } => self.global[track][k] = error,
            Job::Work { track, k } if !failed => {
                self.work[track][k] = Some(Work {
                    steps: a.total,
                    error,
                    forces: a.forces,
                    millis: a.millis,
                });
            }
            _ => {}
        }
    }

    /// One step from exact data; the position form for the Stormer family;
    /// nothing for multistep schemes (their first step is the starter's).
    fn local_error(&self, p: &dyn TestProblem, track: usize, dt: f64) -> f64 {
        match self.infos[track].name {
            "stormer_verlet" | "velocity_corrected_verlet" => stormer_position_local_error(p, dt),
            "ab2" | "ab3" | "two_step_leapfrog" => f64::NAN,
            name => {
                let mut s = build(name, self.substeps).expect("a known scheme");
                local_error(p, s.as_mut(), dt).unwrap_or(f64::NAN)
            }
        }
    }

    /// The order fitted to (dt, error) points inside FIT_BAND.
    pub fn fitted(&self, errors: &[f64]) -> f64 {
        let pts: Vec<(f64, f64)> = self
            .dts()
            .into_iter()
            .zip(errors.iter().copied())
            .filter(|(_, e)| *e > FIT_BAND.0 && *e < FIT_BAND.1)
            .collect();
        if pts.len() < 3 {
            f64::NAN
        } else {
            log_log_slope(&pts)
        }
    }

    /// Per-track observables from finished sweeps.
    pub fn observables(&self, track: usize) -> Vec<(&'static str, &'static str, f64)> {
        let mut out = Vec::new();
        if self.done() && self.global[track].iter().any(|e| e.is_finite()) {
            out.push((
                "fitted_order",
                "fitted global order",
                self.fitted(&self.global[track]),
            ));
            out.push((
                "fitted_local_order",
                "fitted local order",
                self.fitted(&self.local[track]),
            ));
        }
        out
    }

    pub fn series(&self, names: &[&str]) -> Vec<Series> {
        let wide = |name: &str,
                    first: &str,
                    xs: &[f64],
                    cols: &[&str],
                    cell: &dyn Fn(usize, usize, usize) -> f64| {
            let mut columns = vec![first.to_string()];
            for n in names {
                columns.extend(cols.iter().map(|c| format!("{n}_{c}")));
            }
            let rows = xs
                .iter()
                .enumerate()
                .map(|(k, x)| {
                    let mut row = vec![*x];
                    for t in 0..names.len() {
                        row.extend((0..cols.len()).map(|c| cell(t, k, c)));
                    }
                    row
                })
                .collect();
            Series {
                name: name.into(),
                columns,
                rows,
            }
        };
        let ns: Vec<f64> = REVERSAL_STEPS.iter().map(|&n| n as f64).collect();
        let dts = self.dts();
        let work_cell = |t: usize, k: usize, c: usize| {
            self.work[t][k].map_or(f64::NAN, |w| [w.error, w.forces as f64, w.millis][c])
        };
        vec![
            wide("reversibility", "n", &ns, &["distance"], &|t, k, _| {
                self.reversal[t][k]
            }),
            wide(
                "convergence",
                "dt",
                &dts,
                &["global", "local"],
                &|t, k, c| [self.global[t][k], self.local[t][k]][c],
            ),
            wide(
                "work_precision",
                "dt",
                &dts,
                &["error", "forces", "ms"],
                &work_cell,
            ),
        ]
    }
}
