//! Every mesh solver on one problem with a known solution, side by side:
//! the residual against iterations and against time, the factor per
//! iteration once each has settled, and the error it ends at (the
//! discretisation error, the same for every solver that converged). Work
//! done a piece at a time (`work::Sliced`), so a page stays responsive.
//!
//! Each solver iterates from u = 0 until its residual has fallen by
//! `TOLERANCE` or it has spent its budget (relaxation: `POINT_BUDGET` point
//! updates; multigrid: `CYCLE_CAP` cycles; the FFT solve is one iteration).
//! Then it is timed in batches long enough for the clock
//! (`work::time_per_run`, the fastest of `BATCHES` batch means of at least
//! `BATCH_MS`; five, because the machine may be shared), the residual checks left out: its setup (building the
//! solver: the multigrid hierarchy, the FFT plans), its first iteration
//! (full multigrid's first pass is not one of its cycles) and one more
//! iteration; iteration k then ends at setup + first + (k - 1) x
//! iteration. An iteration's cost does not depend on the values it works
//! on, which is what makes the one measurement stand for all of them.

use super::iteration::{settled_factor, Iteration};
use super::mesh::{Boundary, Field, Mesh};
use super::multigrid::Multigrid;
use super::operator::Work;
use super::problems::{dirichlet_manufactured, periodic_manufactured, Manufactured};
use super::solver::{build, Options, SolverKind};
use crate::work::{time_per_run, Sliced};

/// A solve stops once its residual has fallen by this factor.
pub const TOLERANCE: f64 = 1e-10;
/// Point updates a relaxation method may spend (at least 100 and at most
/// 20,000 sweeps).
pub const POINT_BUDGET: usize = 100_000_000;
/// Cycles a multigrid method may spend.
pub const CYCLE_CAP: usize = 40;
/// The factor per iteration is measured where the residual is still above
/// this fraction of its start (below, round-off sets it) ...
pub const FACTOR_FLOOR: f64 = 1e-9;
/// ... over at most this many iterations.
pub const FACTOR_WINDOW: usize = 10;
/// A timing batch lasts at least this long; the fastest of BATCHES counts.
pub const BATCH_MS: f64 = 3.0;
const BATCHES: u32 = 5;
/// Relaxation sweeps per piece of work: about this many point updates.
const CHUNK_POINTS: usize = 1 << 18;

/// Why a solver stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum Stop {
    /// The residual fell by TOLERANCE.
    Converged,
    /// The budget ran out first.
    Capped,
    /// It could not run, or its iterate stopped being finite.
    Failed(String),
}

/// One solver's measured cost, in milliseconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timing {
    pub setup_ms: f64,
    pub first_ms: f64,
    pub iteration_ms: f64,
}

impl Timing {
    /// When iteration k ends (k = 0: when the solver is ready).
    pub fn at(&self, k: usize) -> f64 {
        match k {
            0 => self.setup_ms,
            _ => self.setup_ms + self.first_ms + (k - 1) as f64 * self.iteration_ms,
        }
    }
}

/// One solver in the race.
pub struct Runner {
    pub kind: SolverKind,
    /// The solve, or why the solver cannot run on this mesh.
    pub run: Result<Iteration, String>,
    /// Iterations it may take.
    pub cap: usize,
    pub stop: Option<Stop>,
    pub timing: Option<Timing>,
}

impl Runner {
    /// Residual norms divided by the first one, iteration 0 on.
    pub fn residuals(&self) -> Vec<f64> {
        match &self.run {
            Ok(it) => {
                let r0 = it.history[0].residual;
                it.history.iter().map(|r| r.residual / r0).collect()
            }
            Err(_) => Vec::new(),
        }
    }

    /// Iterations done.
    pub fn iterations(&self) -> usize {
        self.run.as_ref().map_or(0, |it| it.history.len() - 1)
    }

    /// The residual's factor per iteration once settled (first iteration
    /// left out); None for the direct FFT solve and before two iterations.
    pub fn factor(&self) -> Option<f64> {
        if self.kind == SolverKind::Fft {
            return None;
        }
        settled_factor(&self.residuals(), FACTOR_FLOOR, FACTOR_WINDOW, 1)
    }

    /// ||u - exact|| after the last iteration.
    pub fn error(&self) -> Option<f64> {
        self.run.as_ref().ok()?.history.last()?.error
    }
}

/// The race's stages for one solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Stage {
    Iterate,
    Time,
}

/// Every solver of `SolverKind::ALL` on one manufactured problem.
pub struct Race {
    pub problem: Manufactured,
    pub options: Options,
    pub runners: Vec<Runner>,
    /// The order the runners are worked on (fast ones first).
    order: Vec<usize>,
    next: usize,
    stage: Stage,
}

impl Race {
    /// The race on the Dirichlet square or the periodic box with n
    /// unknowns per axis.
    pub fn new(boundary: Boundary, n: usize, options: Options) -> Result<Race, String> {
        let problem = match boundary {
            Boundary::Dirichlet => dirichlet_manufactured(n),
            Boundary::Periodic => periodic_manufactured(n),
            Boundary::FreeSpace => return Err("the race runs on the square or the box".into()),
        };
        let mesh = problem.mesh;
        let runners: Vec<Runner> = SolverKind::ALL
            .iter()
            .map(|&kind| {
                let run = build(kind, mesh, &options).map(|s| {
                    Iteration::new(
                        s,
                        Field::zeros(mesh),
                        problem.f.clone(),
                        Some(problem.exact.clone()),
                    )
                });
                let stop = run.as_ref().err().map(|e| Stop::Failed(e.clone()));
                Runner {
                    kind,
                    run,
                    cap: cap(kind, mesh),
                    stop,
                    timing: None,
                }
            })
            .collect();
        let order = (0..runners.len()).rev().collect();
        Ok(Race {
            problem,
            options,
            runners,
            order,
            next: 0,
            stage: Stage::Iterate,
        })
    }

    pub fn mesh(&self) -> Mesh {
        self.problem.mesh
    }

    pub fn done(&self) -> bool {
        self.next >= self.order.len()
    }

    /// Iterations of runner r, up to a chunk; records why it stopped.
    fn iterate(&mut self, r: usize) {
        let n2 = self.mesh().unknowns();
        let runner = &mut self.runners[r];
        let chunk = if runner.kind.is_relaxation() {
            (CHUNK_POINTS / n2).max(1)
        } else {
            1
        };
        let Ok(it) = &mut runner.run else {
            return;
        };
        let r0 = it.history[0].residual;
        for _ in 0..chunk {
            let k = it.history.len() - 1;
            let last = it.history[k].residual;
            if last <= TOLERANCE * r0 || (it.solver.is_direct() && k >= 1) {
                runner.stop = Some(Stop::Converged);
                return;
            }
            if k >= runner.cap {
                runner.stop = Some(Stop::Capped);
                return;
            }
            if let Err(e) = it.step() {
                runner.stop = Some(Stop::Failed(e));
                return;
            }
        }
    }

    /// Times runner r (see the module docs).
    fn time(&mut self, r: usize, clock: &dyn Fn() -> f64) {
        let (kind, mesh, options) = (self.runners[r].kind, self.mesh(), self.options);
        let f = &self.problem.f;
        let make = || build(kind, mesh, &options);
        let Ok(mut solver) = make() else {
            return;
        };
        let setup_ms = time_per_run(clock, BATCH_MS, BATCHES, || {
            std::hint::black_box(make().is_ok());
        });
        let mut u = Field::zeros(mesh);
        let mut work = Work::default();
        // The first iteration (full multigrid's pass) once, then one more.
        solver.iterate(&mut u, f, &mut work);
        let iteration_ms = time_per_run(clock, BATCH_MS, BATCHES, || {
            solver.iterate(&mut u, f, &mut work)
        });
        let first_ms = match kind {
            SolverKind::FullMultigrid => first_pass_ms(mesh, &options, f, clock),
            _ => None,
        }
        .unwrap_or(iteration_ms);
        self.runners[r].timing = Some(Timing {
            setup_ms,
            first_ms,
            iteration_ms,
        });
    }
}

/// The time of full multigrid's first pass (it overwrites u, so it can be
/// repeated on one hierarchy).
fn first_pass_ms(mesh: Mesh, options: &Options, f: &Field, clock: &dyn Fn() -> f64) -> Option<f64> {
    let mut mg = Multigrid::new(mesh, options.multigrid).ok()?;
    let mut u = Field::zeros(mesh);
    let mut work = Work::default();
    Some(time_per_run(clock, BATCH_MS, BATCHES, || {
        mg.full_multigrid(&mut u, f, &mut work)
    }))
}

/// The iterations solver `kind` may take on `mesh`.
fn cap(kind: SolverKind, mesh: Mesh) -> usize {
    if kind.is_relaxation() {
        (POINT_BUDGET / mesh.unknowns().max(1)).clamp(100, 20_000)
    } else if kind == SolverKind::Fft {
        1
    } else {
        CYCLE_CAP
    }
}

impl Sliced for Race {
    fn piece(&mut self, clock: &dyn Fn() -> f64) -> bool {
        let Some(&r) = self.order.get(self.next) else {
            return false;
        };
        match self.stage {
            Stage::Iterate if self.runners[r].stop.is_none() => self.iterate(r),
            Stage::Iterate => self.stage = Stage::Time,
            Stage::Time => {
                if self.runners[r].run.is_ok() {
                    self.time(r, clock);
                }
                self.stage = Stage::Iterate;
                self.next += 1;
            }
        }
        true
    }

    fn progress(&self) -> f64 {
        let count = self.order.len().max(1) as f64;
        let current = self.order.get(self.next).map_or(0.0, |&r| {
            let runner = &self.runners[r];
            let within = runner.iterations() as f64 / runner.cap.max(1) as f64;
            0.9 * within.min(1.0)
        });
        ((self.next as f64 + current) / count).min(1.0)
    }
}
