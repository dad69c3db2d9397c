//! The poisson scene's parameters, what settles them, and which of them
//! each view ignores.

use super::states::Setup;
use crate::choice::Switch;
use crate::choice_enum;
use crate::fast_summation::choices::{Distribution, SmoothingKind};
use crate::poisson::multigrid::Smoother;
use crate::poisson::{Boundary, SolverKind};
use crate::scenes::params::format_number;
use crate::scenes::{ParamSpec, Params};

choice_enum! {
    /// What the figure shows.
    pub enum View {
        Sweeps = ("sweeps", "error after k sweeps"),
        Cycle = ("cycle", "a V-cycle level by level"),
        Race = ("race", "every solver: residual against iterations and time"),
        Rates = ("rates", "factor per iteration as n grows"),
        Paths = ("paths", "discretise then invert, or invert then discretise"),
        Tree = ("tree", "treecode: one target's walk, error against θ and p"),
        Cost = ("cost", "fast summation: time against N"),
    }
}

choice_enum! {
    /// The mesh problems' domains (`poisson::Boundary` without free space,
    /// which only the paths view's second path solves).
    pub enum Domain {
        Dirichlet = ("dirichlet", "Dirichlet unit square"),
        Periodic = ("periodic", "periodic unit box"),
    }
}

impl Domain {
    pub fn boundary(self) -> Boundary {
        match self {
            Domain::Dirichlet => Boundary::Dirichlet,
            Domain::Periodic => Boundary::Periodic,
        }
    }
}

pub static PARAMS: [ParamSpec; 17] = [
    ParamSpec::choice("view", "view", "sweeps", &View::OPTIONS)
        .help("What the figure shows: a mesh solver at work, all of them compared, or the particle sums."),
    ParamSpec::choice("solver", "solver", "gauss_seidel", &SolverKind::OPTIONS)
        .help("The mesh solver stepped in the sweeps view (the race runs them all and draws this one bold)."),
    ParamSpec::choice("boundary", "domain", "dirichlet", &Domain::OPTIONS)
        .help("The Dirichlet square (u = 0 on the edges; the FFT solver is a sine transform there) or the periodic box."),
    ParamSpec::integer("n", "unknowns per side n", "63", 7.0, 512.0)
        .log()
        .help("Multigrid halves the mesh down to one unknown, so n is 2^k - 1 on the square and 2^k on the box (other values are moved to the nearest)."),
    ParamSpec::switch("optimal_omega", "SOR: optimal ω", Switch::On)
        .help("ω = 2 / (1 + sin πh) (Young); off: the ω slider."),
    ParamSpec::number("omega", "SOR: ω", "1.5", 0.1, 1.99)
        .help("Over-relaxation 0 < ω < 2; ω = 1 is Gauss-Seidel."),
    ParamSpec::integer("nu1", "multigrid: ν1 (pre-smoothing)", "2", 0.0, 4.0)
        .help("Smoothing sweeps on each level on the way down."),
    ParamSpec::integer("nu2", "multigrid: ν2 (post-smoothing)", "1", 0.0, 4.0)
        .help("Smoothing sweeps on each level on the way up (ν1 + ν2 at least 1)."),
    ParamSpec::choice("smoother", "multigrid: smoother", "red_black", &Smoother::OPTIONS)
        .help("The relaxation on each level; restriction is full weighting, prolongation bilinear."),
    ParamSpec::integer("seed", "seed", "1", 0.0, 1e9)
        .help("Seed of the random initial error and of the particles: the same seed, the same run."),
    ParamSpec::integer("particles", "particles N", "2000", 100.0, 20000.0)
        .log()
        .help("Sources of the tree view (each is also a target)."),
    ParamSpec::choice("distribution", "particle set", "uniform", &Distribution::OPTIONS)
        .help("Where the particles are; strengths are uniform in [-1, 1] (mixed sign)."),
    ParamSpec::number("theta", "opening angle θ", "0.5", 0.05, 0.95)
        .help("A cell is taken whole when max(side, radius) < θ × distance; smaller θ opens more cells."),
    ParamSpec::integer("order", "multipole order p", "4", 1.0, 16.0)
        .help("Terms a_0..a_{p-1} of each cell's expansion; p = 1 is Barnes-Hut's monopole."),
    ParamSpec::choice("kernel", "kernel", "point", &SmoothingKind::OPTIONS)
        .help("The Green's function, or a regularised one (the vortex blobs' kernels)."),
    ParamSpec::number("core", "core size ε", "0.01", 1e-3, 0.1)
        .log()
        .help("The regularised kernels' core; cells are only taken whole beyond where the kernel is the point kernel."),
    ParamSpec::integer("target", "target particle", "0", 0.0, 19999.0)
        .live()
        .help("The particle whose walk through the tree is drawn (click one)."),
];

/// The nearest size multigrid can halve down to one unknown: 2^k - 1 on
/// the square, 2^k on the box (k = 3..9).
pub fn multigrid_size(n: usize, domain: Domain) -> usize {
    let offset = match domain {
        Domain::Dirichlet => 1.0,
        Domain::Periodic => 0.0,
    };
    let k = libm::round(libm::log2(n as f64 + offset)).clamp(3.0, 9.0);
    (libm::exp2(k) - offset) as usize
}

pub fn settle(p: &mut Params) -> Vec<String> {
    let mut notes = Vec::new();
    let domain = p.pick::<Domain>("boundary");
    let n = p.number("n") as usize;
    let snapped = multigrid_size(n, domain);
    if snapped != n {
        let rule = match domain {
            Domain::Dirichlet => "2^k - 1 on the square",
            Domain::Periodic => "2^k on the periodic box",
        };
        p.correct("n", snapped as f64);
        notes.push(format!(
            "n = {n}: multigrid halves the mesh down to one unknown, so n must be {rule}; set to {snapped}"
        ));
    }
    if p.number("nu1") + p.number("nu2") < 1.0 {
        p.correct("nu2", 1.0);
        notes.push(
            "nu1 = nu2 = 0: a cycle without smoothing does not converge; nu2 set to 1".into(),
        );
    }
    let count = p.number("particles");
    if p.number("target") > count - 1.0 {
        p.correct("target", count - 1.0);
        notes.push(format!(
            "target is beyond the {} particles; set to {}",
            format_number(count),
            format_number(count - 1.0)
        ));
    }
    notes
}

const MESH: [&str; 9] = [
    "solver",
    "boundary",
    "n",
    "optimal_omega",
    "omega",
    "nu1",
    "nu2",
    "smoother",
    "seed",
];
const PARTICLES: [&str; 7] = [
    "particles",
    "distribution",
    "theta",
    "order",
    "kernel",
    "core",
    "target",
];

/// The parameters view `view` ignores with the current choices, with why.
pub fn inactive(view: View, s: &Setup) -> Vec<(&'static str, &'static str)> {
    let mut out: Vec<(&'static str, &'static str)> = Vec::new();
    let mesh_view = !matches!(view, View::Tree | View::Cost);
    if mesh_view {
        out.extend(PARTICLES.map(|p| (p, "the particle sums are the tree and cost views")));
    } else {
        out.extend(
            MESH.iter()
                .filter(|&&p| p != "seed")
                .map(|&p| (p, "the mesh solvers are the other views")),
        );
    }
    let sor = "only SOR takes ω";
    let multigrid = "only multigrid smooths (the V-cycle, W-cycle and full multigrid solvers)";
    match view {
        View::Sweeps => {
            if s.solver != SolverKind::Sor {
                out.extend([("optimal_omega", sor), ("omega", sor)]);
            } else if s.optimal_omega {
                out.push((
                    "omega",
                    "SOR runs at the optimal ω (switch it off to choose)",
                ));
            }
            if !s.solver.is_multigrid() {
                out.extend([
                    ("nu1", multigrid),
                    ("nu2", multigrid),
                    ("smoother", multigrid),
                ]);
            }
        }
        View::Cycle => {
            out.push(("solver", "the cycle view always draws a V(ν1, ν2) cycle"));
            out.extend([("optimal_omega", sor), ("omega", sor)]);
        }
        View::Race => {
            out.push((
                "seed",
                "the race solves a problem with a known solution, not a random error",
            ));
            if s.optimal_omega {
                out.push((
                    "omega",
                    "SOR runs at the optimal ω (switch it off to choose)",
                ));
            }
        }
        View::Rates => {
            out.push(("solver", "the rates view measures every iterative solver"));
            out.push((
                "boundary",
                "the factors are measured on the Dirichlet square, where the notes' formulas hold",
            ));
            out.extend([
                (
                    "optimal_omega",
                    "the rates view measures SOR at its optimal ω",
                ),
                ("omega", "the rates view measures SOR at its optimal ω"),
            ]);
        }
        View::Paths => {
            let why = "the paths view solves both paths directly (sine transform, and the Green's function by FFT)";
            out.extend(
                [
                    "solver",
                    "optimal_omega",
                    "omega",
                    "nu1",
                    "nu2",
                    "smoother",
                    "seed",
                ]
                .map(|p| (p, why)),
            );
            out.push((
                "boundary",
                "the known solution is a bump in the whole (free-space) plane, seen on [-1, 1]²",
            ));
        }
        View::Tree => {
            if s.kernel_kind == SmoothingKind::Point {
                out.push(("core", "the point kernel has no core"));
            }
        }
        View::Cost => {
            out.push(("particles", "the cost view sweeps N from 100 to 20,000"));
            out.push(("target", "the cost view times every target"));
            if s.kernel_kind == SmoothingKind::Point {
                out.push(("core", "the point kernel has no core"));
            }
        }
    }
    out
}
