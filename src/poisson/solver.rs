//! Every mesh solver behind one trait, advanced one iteration at a time (a
//! sweep, a cycle, or for the rapid solvers the whole solve), and the one
//! list of them a scene or a benchmark derives its choices from.

use super::mesh::{Boundary, Field, Mesh};
use super::multigrid::{Config, Cycle, Multigrid};
use super::operator::Work;
use super::relaxation::{red_black_consistent, Relaxation};
use super::spectral::{DirichletDst, FftBackend, FreeSpace, PeriodicFft, Symbol};
use super::theory::{omega_optimal, omega_optimal_for, rho_jacobi_periodic};

/// A solver of Delta_h u = f on one mesh.
pub trait Solver {
    fn name(&self) -> &'static str;
    /// One iteration: u is the current iterate (its ghost ring holds the
    /// Dirichlet boundary values) and is updated in place.
    fn iterate(&mut self, u: &mut Field, f: &Field, work: &mut Work);
    /// Whether one iteration is the exact (to round-off) solution.
    fn is_direct(&self) -> bool {
        false
    }
}

crate::choice_enum! {
    /// The solvers, by name (the one list every scene and benchmark derives
    /// its choices from).
    pub enum SolverKind {
        Jacobi = ("jacobi", "Jacobi"),
        GaussSeidel = ("gauss_seidel", "Gauss-Seidel (lexicographic)"),
        RedBlack = ("red_black", "Gauss-Seidel (red-black)"),
        Sor = ("sor", "SOR"),
        VCycle = ("v_cycle", "multigrid V-cycle"),
        WCycle = ("w_cycle", "multigrid W-cycle"),
        FullMultigrid = ("fmg", "full multigrid"),
        /// The rapid solve of the mesh's boundary: FFT (periodic), sine
        /// transform (Dirichlet), domain doubling (free space).
        Fft = ("fft", "FFT / sine transform"),
    }
}

impl SolverKind {
    /// Jacobi, Gauss-Seidel (both orderings) and SOR: one sweep per iteration.
    pub fn is_relaxation(self) -> bool {
        matches!(
            self,
            SolverKind::Jacobi | SolverKind::GaussSeidel | SolverKind::RedBlack | SolverKind::Sor
        )
    }

    /// V, W and full multigrid: one cycle per iteration.
    pub fn is_multigrid(self) -> bool {
        matches!(
            self,
            SolverKind::VCycle | SolverKind::WCycle | SolverKind::FullMultigrid
        )
    }

    /// Whether this solver can run on a mesh with this boundary.
    pub fn supports(self, boundary: Boundary) -> bool {
        boundary != Boundary::FreeSpace || self == SolverKind::Fft
    }
}

/// The knobs shared by the solvers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// SOR's omega; None: the optimal one, 2 / (1 + sin(pi h)) on the
    /// Dirichlet square, Young's formula with cos^2(pi/n) on the box.
    pub omega: Option<f64>,
    /// Multigrid's cycle shape, sweeps and smoother (the cycle kind is set
    /// by the solver: V, W, or V after full multigrid).
    pub multigrid: Config,
    pub backend: FftBackend,
    /// The rapid solvers' inverse: five-point (the discrete problem) or
    /// exact (the continuous operator's).
    pub symbol: Symbol,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            omega: None,
            multigrid: Config::default(),
            backend: FftBackend::Scalar,
            symbol: Symbol::FivePoint,
        }
    }
}

/// The solver `kind` for `mesh`, or why it cannot run there.
pub fn build(kind: SolverKind, mesh: Mesh, options: &Options) -> Result<Box<dyn Solver>, String> {
    if !kind.supports(mesh.boundary) {
        return Err(format!(
            "{} does not solve the {} problem",
            kind.name(),
            mesh.boundary.name()
        ));
    }
    let relax = |r: Relaxation| -> Result<Box<dyn Solver>, String> {
        if matches!(kind, SolverKind::RedBlack) && !red_black_consistent(&mesh) {
            return Err("red_black needs n even on the periodic box".into());
        }
        Ok(Box::new(Relax {
            relaxation: r,
            scratch: Field::zeros(mesh),
        }))
    };
    let mg = |cycle: Cycle, full: bool| -> Result<Box<dyn Solver>, String> {
        let config = Config {
            cycle,
            ..options.multigrid
        };
        Ok(Box::new(MultigridSolver {
            mg: Multigrid::new(mesh, config)?,
            full,
            started: false,
        }))
    };
    match kind {
        SolverKind::Jacobi => relax(Relaxation::jacobi()),
        SolverKind::GaussSeidel => relax(Relaxation::gauss_seidel()),
        SolverKind::RedBlack => relax(Relaxation::red_black()),
        SolverKind::Sor => {
            let optimal = match mesh.boundary {
                Boundary::Periodic => omega_optimal_for(rho_jacobi_periodic(mesh.n)),
                _ => omega_optimal(mesh.h),
            };
            let omega = options.omega.unwrap_or(optimal);
            if !(omega > 0.0 && omega < 2.0) {
                return Err(format!("sor needs 0 < omega < 2 (got {omega})"));
            }
            relax(Relaxation::sor(omega))
        }
        SolverKind::VCycle => mg(Cycle::V, false),
        SolverKind::WCycle => mg(Cycle::W, false),
        SolverKind::FullMultigrid => mg(options.multigrid.cycle, true),
        SolverKind::Fft => Ok(match mesh.boundary {
            Boundary::Periodic => {
                Box::new(PeriodicFft::new(mesh, options.symbol, options.backend)?)
            }
            Boundary::Dirichlet => {
                Box::new(DirichletDst::new(mesh, options.symbol, options.backend)?)
            }
            Boundary::FreeSpace => Box::new(FreeSpace::new(mesh, options.backend)?),
        }),
    }
}

/// A relaxation method as a solver: one iteration is one sweep.
pub struct Relax {
    pub relaxation: Relaxation,
    scratch: Field,
}

impl Relax {
    /// Any relaxation (for example red-black SOR) as a solver on `mesh`.
    pub fn new(relaxation: Relaxation, mesh: Mesh) -> Relax {
        Relax {
            relaxation,
            scratch: Field::zeros(mesh),
        }
    }
}

impl Solver for Relax {
    fn name(&self) -> &'static str {
        self.relaxation.name()
    }
    fn iterate(&mut self, u: &mut Field, f: &Field, work: &mut Work) {
        self.relaxation.sweep(u, f, &mut self.scratch, work);
    }
}

/// Multigrid as a solver: one iteration is one cycle; with `full`, the
/// first iteration is full multigrid and the later ones its cycles.
pub struct MultigridSolver {
    pub mg: Multigrid,
    full: bool,
    started: bool,
}

impl Solver for MultigridSolver {
    fn name(&self) -> &'static str {
        match (self.full, self.mg.config.cycle) {
            (true, _) => "fmg",
            (false, Cycle::V) => "v_cycle",
            (false, Cycle::W) => "w_cycle",
        }
    }
    fn iterate(&mut self, u: &mut Field, f: &Field, work: &mut Work) {
        if self.full && !self.started {
            self.mg.full_multigrid(u, f, work);
        } else {
            self.mg.cycle(u, f, work);
        }
        self.started = true;
    }
}

macro_rules! direct_solver {
    ($t:ty, $name:expr) => {
        impl Solver for $t {
            fn name(&self) -> &'static str {
                $name
            }
            fn iterate(&mut self, u: &mut Field, f: &Field, work: &mut Work) {
                self.solve(u, f, work);
            }
            fn is_direct(&self) -> bool {
                true
            }
        }
    };
}

direct_solver!(PeriodicFft, "fft");
direct_solver!(DirichletDst, "fft");
direct_solver!(FreeSpace, "fft");
