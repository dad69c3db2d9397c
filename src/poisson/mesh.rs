//! The one mesh of the Poisson solvers: n x n unknowns on a square with
//! spacing h, and what lies around them (notes ch.2 sec.4.2: the mesh
//! values Phi_i of the relaxation methods).
//!
//! A field is stored with one ring of ghost nodes, (n + 2)^2 values, so every
//! 5-point stencil reads its four neighbours without a branch:
//! - Dirichlet unit square: unknowns at (i h, j h), i, j = 1..n, h = 1/(n+1);
//!   the ring holds the boundary values (zero unless set).
//! - Periodic box [0, L)^2: unknowns at (i h, j h), i, j = 0..n-1, h = L/n;
//!   the ring is a copy of the opposite side (`Field::wrap`).
//! - Free space: n x n nodes at origin + (i h, j h), i, j = 0..n-1, with
//!   the field unbounded outside (solved by domain doubling, `free_space`);
//!   the ring is unused.

/// What surrounds the unknowns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Boundary {
    Dirichlet,
    Periodic,
    FreeSpace,
}

impl Boundary {
    pub const ALL: [Boundary; 3] = [Boundary::Dirichlet, Boundary::Periodic, Boundary::FreeSpace];

    pub fn name(self) -> &'static str {
        match self {
            Boundary::Dirichlet => "dirichlet",
            Boundary::Periodic => "periodic",
            Boundary::FreeSpace => "free_space",
        }
    }
}

/// n x n unknowns with spacing h; `origin` is the physical position of
/// unknown (0, 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mesh {
    pub n: usize,
    pub h: f64,
    pub origin: [f64; 2],
    pub boundary: Boundary,
}

impl Mesh {
    /// The unit square with n interior unknowns per axis, h = 1/(n+1).
    /// (Any square: set `origin` and `h`; the edges are at origin - h and
    /// origin + n h.)
    pub fn dirichlet_unit_square(n: usize) -> Mesh {
        let h = 1.0 / (n + 1) as f64;
        Mesh {
            n,
            h,
            origin: [h, h],
            boundary: Boundary::Dirichlet,
        }
    }

    /// The periodic box [0, side)^2 with n unknowns per axis, h = side/n.
    pub fn periodic_box(n: usize, side: f64) -> Mesh {
        Mesh {
            n,
            h: side / n as f64,
            origin: [0.0, 0.0],
            boundary: Boundary::Periodic,
        }
    }

    /// n x n nodes of spacing h starting at `origin`, unbounded outside.
    pub fn free_space(n: usize, h: f64, origin: [f64; 2]) -> Mesh {
        Mesh {
            n,
            h,
            origin,
            boundary: Boundary::FreeSpace,
        }
    }

    /// Row length of the stored (ghost-padded) array.
    #[inline]
    pub fn stride(&self) -> usize {
        self.n + 2
    }

    /// Stored index of unknown (i, j), i along x, both 0-based.
    #[inline]
    pub fn idx(&self, i: usize, j: usize) -> usize {
        (j + 1) * (self.n + 2) + i + 1
    }

    /// Physical coordinates of unknown (i, j).
    pub fn point(&self, i: usize, j: usize) -> [f64; 2] {
        [
            self.origin[0] + i as f64 * self.h,
            self.origin[1] + j as f64 * self.h,
        ]
    }

    /// The number of unknowns, n^2.
    pub fn unknowns(&self) -> usize {
        self.n * self.n
    }

    /// The mesh with half as many intervals (multigrid's next level), if
    /// this one can be halved: Dirichlet needs n + 1 even and n >= 3,
    /// periodic needs n even and n >= 4.
    pub fn coarser(&self) -> Option<Mesh> {
        match self.boundary {
            Boundary::Dirichlet if (self.n + 1).is_multiple_of(2) && self.n >= 3 => Some(Mesh {
                n: self.n.div_ceil(2) - 1,
                h: 2.0 * self.h,
                origin: [self.origin[0] + self.h, self.origin[1] + self.h],
                ..*self
            }),
            Boundary::Periodic if self.n.is_multiple_of(2) && self.n >= 4 => Some(Mesh {
                n: self.n / 2,
                h: 2.0 * self.h,
                ..*self
            }),
            _ => None,
        }
    }
}

/// Values on a mesh, ghost ring included (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Field {
    pub mesh: Mesh,
    pub data: Vec<f64>,
}

impl Field {
    pub fn zeros(mesh: Mesh) -> Field {
        Field {
            mesh,
            data: vec![0.0; (mesh.n + 2) * (mesh.n + 2)],
        }
    }

    /// The field g(x, y) sampled at the unknowns (ghosts zero, or wrapped
    /// for a periodic mesh).
    pub fn from_fn(mesh: Mesh, g: impl Fn(f64, f64) -> f64) -> Field {
        let mut f = Field::zeros(mesh);
        for j in 0..mesh.n {
            for i in 0..mesh.n {
                let [x, y] = mesh.point(i, j);
                f.data[mesh.idx(i, j)] = g(x, y);
            }
        }
        f.wrap();
        f
    }

    /// Dirichlet boundary values g on the ghost ring (the square's edges).
    pub fn set_boundary(&mut self, g: impl Fn(f64, f64) -> f64) {
        let m = self.mesh;
        let s = m.stride();
        let at = |k: usize| m.origin[0] + (k as f64 - 1.0) * m.h;
        for k in 0..s {
            let t = at(k);
            self.data[k] = g(t, at(0));
            self.data[(s - 1) * s + k] = g(t, at(s - 1));
            self.data[k * s] = g(at(0), t);
            self.data[k * s + s - 1] = g(at(s - 1), t);
        }
    }

    /// Value of unknown (i, j).
    #[inline]
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.data[self.mesh.idx(i, j)]
    }

    /// Copies the opposite edges into the ghost ring of a periodic field
    /// (no-op otherwise), so stencils see the wrapped neighbours.
    pub fn wrap(&mut self) {
        if self.mesh.boundary != Boundary::Periodic {
            return;
        }
        let n = self.mesh.n;
        let s = n + 2;
        let d = &mut self.data;
        for j in 1..=n {
            d[j * s] = d[j * s + n];
            d[j * s + n + 1] = d[j * s + 1];
        }
        d.copy_within(n * s..(n + 1) * s, 0);
        d.copy_within(s..2 * s, (n + 1) * s);
    }

    /// The unknowns in row-major order (x fastest), without the ghosts.
    pub fn interior(&self) -> Vec<f64> {
        let n = self.mesh.n;
        let mut out = Vec::with_capacity(n * n);
        for j in 0..n {
            let start = self.mesh.idx(0, j);
            out.extend_from_slice(&self.data[start..start + n]);
        }
        out
    }

    /// Writes row-major unknowns (x fastest) into the field.
    pub fn set_interior(&mut self, values: &[f64]) {
        let n = self.mesh.n;
        for (j, row) in values.chunks_exact(n).enumerate().take(n) {
            let start = self.mesh.idx(0, j);
            self.data[start..start + n].copy_from_slice(row);
        }
        self.wrap();
    }

    /// The mean over the unknowns.
    pub fn mean(&self) -> f64 {
        let n = self.mesh.n;
        (0..n).map(|j| self.row(j).iter().sum::<f64>()).sum::<f64>() / (n * n) as f64
    }

    /// Subtracts a constant from every unknown (the periodic problem's
    /// solution is defined up to one).
    pub fn shift(&mut self, c: f64) {
        let n = self.mesh.n;
        for j in 0..n {
            let start = self.mesh.idx(0, j);
            self.data[start..start + n].iter_mut().for_each(|v| *v -= c);
        }
        self.wrap();
    }

    /// Row j of the unknowns.
    #[inline]
    pub fn row(&self, j: usize) -> &[f64] {
        let start = self.mesh.idx(0, j);
        &self.data[start..start + self.mesh.n]
    }

    /// The grid norm sqrt(h^2 sum v^2), the discrete L2 norm over the domain.
    pub fn l2(&self) -> f64 {
        let h = self.mesh.h;
        let s: f64 = (0..self.mesh.n)
            .map(|j| self.row(j).iter().map(|v| v * v).sum::<f64>())
            .sum();
        libm::sqrt(s) * h
    }

    /// The largest |value| over the unknowns.
    pub fn max_abs(&self) -> f64 {
        (0..self.mesh.n)
            .flat_map(|j| self.row(j).iter())
            .fold(0.0_f64, |m, v| m.max(v.abs()))
    }

    /// self - other over the unknowns (same mesh).
    pub fn minus(&self, other: &Field) -> Field {
        let mut d = Field::zeros(self.mesh);
        for (o, (a, b)) in d.data.iter_mut().zip(self.data.iter().zip(&other.data)) {
            *o = a - b;
        }
        d
    }

    /// Whether every unknown is finite.
    pub fn is_finite(&self) -> bool {
        (0..self.mesh.n).all(|j| self.row(j).iter().all(|v| v.is_finite()))
    }
}
