//! Multigrid (notes ch.2 sec.4.2: "they work on a coarser mesh to
//! accelerate the decay of low order modes"): relaxation removes the
//! oscillatory part of the error, and the smooth remainder is solved for on
//! a mesh with twice the spacing, recursively (Brandt, Math. Comp. 1977;
//! Briggs, Henson & McCormick, "A Multigrid Tutorial", 2000).
//!
//! Named parts: the smoother (any `Relaxation`; red-black Gauss-Seidel by
//! default), restriction by full weighting, prolongation by bilinear
//! interpolation, the coarse operator by rediscretisation (the 5-point
//! Laplacian with the coarse h), and the coarsest mesh solved by sweeps to
//! round-off. V(nu1, nu2) visits each coarse level once per cycle, W twice;
//! full multigrid starts on the coarsest mesh and interpolates each level's
//! solution up as the next level's first guess.

pub mod transfer;

use super::mesh::{Boundary, Field, Mesh};
use super::operator::{residual, residual_norm, Work};
use super::relaxation::{red_black_consistent, Relaxation};
use transfer::{bilinear, full_weighting, inject_ring};

/// How often a cycle visits the next coarser level: 1 for V, 2 for W.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cycle {
    V,
    W,
}

impl Cycle {
    fn gamma(self) -> usize {
        match self {
            Cycle::V => 1,
            Cycle::W => 2,
        }
    }
}

crate::choice_enum! {
    /// Multigrid's smoother, by name (the relaxation of the same name).
    pub enum Smoother {
        RedBlack = ("red_black", "red-black Gauss-Seidel"),
        GaussSeidel = ("gauss_seidel", "lexicographic Gauss-Seidel"),
        DampedJacobi = ("damped_jacobi", "damped Jacobi (ω = 4/5)"),
    }
}

impl Smoother {
    pub fn relaxation(self) -> Relaxation {
        match self {
            Smoother::RedBlack => Relaxation::red_black(),
            Smoother::GaussSeidel => Relaxation::gauss_seidel(),
            Smoother::DampedJacobi => Relaxation::damped_jacobi(),
        }
    }
}

/// A multigrid method's parts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    pub cycle: Cycle,
    /// Pre-smoothing sweeps nu1.
    pub pre: usize,
    /// Post-smoothing sweeps nu2.
    pub post: usize,
    pub smoother: Relaxation,
    /// Cycles per level in full multigrid (after the interpolation).
    pub fmg_cycles: usize,
}

impl Default for Config {
    /// V(2,1) with red-black Gauss-Seidel, one cycle per FMG level.
    fn default() -> Self {
        Config {
            cycle: Cycle::V,
            pre: 2,
            post: 1,
            smoother: Relaxation::red_black(),
            fmg_cycles: 1,
        }
    }
}

/// One level's work fields: its own unknowns and right-hand side (unused
/// on the finest level, where the caller's are used), residual and scratch.
struct Level {
    u: Field,
    f: Field,
    r: Field,
    scratch: Field,
}

impl Level {
    fn new(mesh: Mesh) -> Level {
        let z = Field::zeros(mesh);
        Level {
            u: z.clone(),
            f: z.clone(),
            r: z.clone(),
            scratch: z,
        }
    }
}

/// The mesh hierarchy and the method.
pub struct Multigrid {
    levels: Vec<Level>,
    pub config: Config,
}

/// Sweeps allowed on the coarsest mesh, per unknown there.
const COARSEST_SWEEPS_PER_UNKNOWN: usize = 50;

impl Multigrid {
    /// The hierarchy from `mesh` down to the coarsest mesh `Mesh::coarser`
    /// allows. Fails for a free-space mesh, a periodic box with odd n under
    /// a red-black smoother, or a mesh with no coarser level (use a
    /// relaxation method there).
    pub fn new(mesh: Mesh, config: Config) -> Result<Multigrid, String> {
        if mesh.boundary == Boundary::FreeSpace {
            return Err("multigrid solves the Dirichlet square or the periodic box".into());
        }
        let mut levels = vec![Level::new(mesh)];
        let mut m = mesh;
        while let Some(c) = m.coarser() {
            levels.push(Level::new(c));
            m = c;
        }
        if levels.len() < 2 {
            return Err(format!(
                "n = {} has no coarser mesh: multigrid needs n + 1 even (Dirichlet) or n even (periodic)",
                mesh.n
            ));
        }
        if levels.iter().any(|l| !red_black_consistent(&l.u.mesh))
            && matches!(
                config.smoother,
                Relaxation::Sor {
                    ordering: super::relaxation::Ordering::RedBlack,
                    ..
                }
            )
        {
            return Err("red-black ordering needs n even on every periodic level".into());
        }
        Ok(Multigrid { levels, config })
    }

    /// The meshes from finest to coarsest (for drawing a cycle level by level).
    pub fn meshes(&self) -> Vec<Mesh> {
        self.levels.iter().map(|l| l.u.mesh).collect()
    }

    /// One V or W cycle on Delta_h u = f.
    pub fn cycle(&mut self, u: &mut Field, f: &Field, work: &mut Work) {
        cycle(
            &mut self.levels,
            0,
            u,
            f,
            &self.config,
            work,
            &mut |_, _| {},
        );
        mean_free(u);
    }

    /// One cycle, reporting each level's unknowns as the cycle leaves it
    /// on the way down (after pre-smoothing) and up (after post-smoothing):
    /// `visit(level, field)`, level 0 the finest. For "a V-cycle drawn level
    /// by level".
    pub fn cycle_traced(
        &mut self,
        u: &mut Field,
        f: &Field,
        work: &mut Work,
        visit: &mut dyn FnMut(usize, &Field),
    ) {
        cycle(&mut self.levels, 0, u, f, &self.config, work, visit);
        mean_free(u);
    }

    /// Full multigrid: f restricted to every level, the coarsest solved,
    /// then on each finer level the coarser solution interpolated
    /// (bilinear) and improved by `fmg_cycles` cycles. Overwrites u's
    /// unknowns (its ghost ring keeps the boundary values).
    pub fn full_multigrid(&mut self, u: &mut Field, f: &Field, work: &mut Work) {
        let last = self.levels.len() - 1;
        let cfg = self.config;
        // Right-hand sides and boundary rings down the hierarchy.
        full_weighting(f, &mut self.levels[1].f, work);
        inject_ring(u, &mut self.levels[1].u);
        for l in 1..last {
            let (a, b) = self.levels.split_at_mut(l + 1);
            full_weighting(&a[l].f, &mut b[0].f, work);
            inject_ring(&a[l].u, &mut b[0].u);
        }
        {
            let c = &mut self.levels[last];
            solve_coarsest(&mut c.u, &c.f, &mut c.scratch, &cfg, work);
        }
        for l in (0..last).rev() {
            if l == 0 {
                bilinear(&self.levels[1].u, u, false, work);
                for _ in 0..cfg.fmg_cycles {
                    cycle(&mut self.levels, 0, u, f, &cfg, work, &mut |_, _| {});
                }
            } else {
                let mut ul = lend(&mut self.levels[l].u);
                let fl = lend(&mut self.levels[l].f);
                bilinear(&self.levels[l + 1].u, &mut ul, false, work);
                for _ in 0..cfg.fmg_cycles {
                    cycle(
                        &mut self.levels[l..],
                        l,
                        &mut ul,
                        &fl,
                        &cfg,
                        work,
                        &mut |_, _| {},
                    );
                }
                self.levels[l].u = ul;
                self.levels[l].f = fl;
            }
        }
        mean_free(u);
    }
}

/// The periodic problem's solution is fixed up to a constant: keep its
/// mean zero, as the FFT solve does.
fn mean_free(u: &mut Field) {
    if u.mesh.boundary == Boundary::Periodic {
        let m = u.mean();
        u.shift(m);
    }
}

/// A placeholder while a level's field is lent to the recursion.
fn lend(f: &mut Field) -> Field {
    let mesh = f.mesh;
    std::mem::replace(
        f,
        Field {
            mesh,
            data: Vec::new(),
        },
    )
}

/// The cycle on `levels` (levels[0] is the mesh of u and f, hierarchy
/// level `level`).
fn cycle(
    levels: &mut [Level],
    level: usize,
    u: &mut Field,
    f: &Field,
    cfg: &Config,
    work: &mut Work,
    visit: &mut dyn FnMut(usize, &Field),
) {
    let (here, rest) = levels.split_first_mut().expect("a level");
    if rest.is_empty() {
        solve_coarsest(u, f, &mut here.scratch, cfg, work);
        visit(level, u);
        return;
    }
    for _ in 0..cfg.pre {
        cfg.smoother.sweep(u, f, &mut here.scratch, work);
    }
    visit(level, u);
    residual(u, f, &mut here.r, work);
    let mut uc = lend(&mut rest[0].u);
    let mut fc = lend(&mut rest[0].f);
    full_weighting(&here.r, &mut fc, work);
    uc.data.iter_mut().for_each(|v| *v = 0.0);
    for _ in 0..cfg.cycle.gamma() {
        cycle(rest, level + 1, &mut uc, &fc, cfg, work, visit);
    }
    bilinear(&uc, u, true, work);
    rest[0].u = uc;
    rest[0].f = fc;
    for _ in 0..cfg.post {
        cfg.smoother.sweep(u, f, &mut here.scratch, work);
    }
    visit(level, u);
}

/// The coarsest mesh: sweeps of the smoother until the residual falls
/// 1e-12 below the right-hand side's size or the sweep budget is spent (a
/// periodic right-hand side is first made mean-free, its compatibility
/// condition, which round-off in the restriction may have broken).
fn solve_coarsest(u: &mut Field, f: &Field, scratch: &mut Field, cfg: &Config, work: &mut Work) {
    let mut g = f.clone();
    if f.mesh.boundary == Boundary::Periodic {
        let m = g.mean();
        g.shift(m);
    }
    let target = 1e-12 * (g.l2() + residual_norm(u, &g, work)).max(f64::MIN_POSITIVE);
    let budget = COARSEST_SWEEPS_PER_UNKNOWN * u.mesh.unknowns().max(1);
    let smoother = match cfg.smoother {
        Relaxation::Jacobi { .. } => Relaxation::gauss_seidel(),
        s => s,
    };
    for k in 0..budget {
        smoother.sweep(u, &g, scratch, work);
        if k % 4 == 3 && residual_norm(u, &g, work) <= target {
            break;
        }
    }
    mean_free(u);
}
