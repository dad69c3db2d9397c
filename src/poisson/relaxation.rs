//! Mesh relaxation (notes ch.2 sec.4.2): split A = B + R with B easy to
//! invert and iterate B Phi^{n+1} = -(A - B) Phi^n + q, so the error obeys
//! e^{n+1} = M e^n with the iteration matrix M = I - B^{-1} A.
//!
//! - Jacobi: B = diag(A) / omega (omega = 1 the notes' Jacobi; omega = 4/5
//!   damps the highest 2-D modes best, the multigrid smoother).
//! - SOR: B = (diag(A) + omega L(A)) / omega, the lower triangle in the
//!   chosen ordering; omega = 1 is Gauss-Seidel (B = L(A) in the notes).
//!   Orderings: lexicographic (x fastest) and red-black (all (i + j) even
//!   points, then all odd ones).
//!
//! On the periodic box with n even, Jacobi's M has the eigenvalue -1 (the
//! checkerboard mode, which undamped Jacobi flips sign each sweep), so the
//! undamped method does not converge there; damped Jacobi and SOR do.

use super::mesh::{Boundary, Field, Mesh};
use super::operator::{Work, FLOPS_RELAX};

/// The order in which SOR visits the unknowns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ordering {
    Lexicographic,
    RedBlack,
}

/// A relaxation scheme: the splitting B of sec.4.2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Relaxation {
    Jacobi { omega: f64 },
    Sor { omega: f64, ordering: Ordering },
}

impl Relaxation {
    pub fn jacobi() -> Relaxation {
        Relaxation::Jacobi { omega: 1.0 }
    }

    /// Jacobi with omega = 4/5, which minimises the 5-point Laplacian's
    /// amplification of the modes a coarser mesh cannot see.
    pub fn damped_jacobi() -> Relaxation {
        Relaxation::Jacobi { omega: 0.8 }
    }

    pub fn gauss_seidel() -> Relaxation {
        Relaxation::Sor {
            omega: 1.0,
            ordering: Ordering::Lexicographic,
        }
    }

    pub fn red_black() -> Relaxation {
        Relaxation::Sor {
            omega: 1.0,
            ordering: Ordering::RedBlack,
        }
    }

    pub fn sor(omega: f64) -> Relaxation {
        Relaxation::Sor {
            omega,
            ordering: Ordering::Lexicographic,
        }
    }

    /// A name after the notes: "jacobi", "gauss_seidel", "red_black", "sor".
    pub fn name(&self) -> &'static str {
        match *self {
            Relaxation::Jacobi { omega: 1.0 } => "jacobi",
            Relaxation::Jacobi { .. } => "damped_jacobi",
            Relaxation::Sor {
                omega: 1.0,
                ordering: Ordering::Lexicographic,
            } => "gauss_seidel",
            Relaxation::Sor {
                omega: 1.0,
                ordering: Ordering::RedBlack,
            } => "red_black",
            Relaxation::Sor {
                ordering: Ordering::RedBlack,
                ..
            } => "red_black_sor",
            Relaxation::Sor { .. } => "sor",
        }
    }

    /// One sweep over every unknown. `scratch` is Jacobi's copy of the old
    /// iterate (any field on the same mesh; unused by SOR).
    pub fn sweep(&self, u: &mut Field, f: &Field, scratch: &mut Field, work: &mut Work) {
        match *self {
            Relaxation::Jacobi { omega } => jacobi(u, f, omega, scratch),
            Relaxation::Sor {
                omega,
                ordering: Ordering::Lexicographic,
            } => lexicographic(u, f, omega),
            Relaxation::Sor {
                omega,
                ordering: Ordering::RedBlack,
            } => {
                red_black_colour(u, f, omega, 0);
                red_black_colour(u, f, omega, 1);
            }
        }
        work.add(FLOPS_RELAX, u.mesh.unknowns());
    }
}

/// Whether red-black ordering is consistent on this mesh: a periodic box
/// needs n even, or the wrap joins two points of one colour.
pub fn red_black_consistent(mesh: &Mesh) -> bool {
    mesh.boundary != Boundary::Periodic || mesh.n.is_multiple_of(2)
}

fn jacobi(u: &mut Field, f: &Field, omega: f64, old: &mut Field) {
    let m = u.mesh;
    let (n, s, h2) = (m.n, m.stride(), m.h * m.h);
    old.data.copy_from_slice(&u.data);
    for j in 1..=n {
        for i in j * s + 1..=j * s + n {
            let o = &old.data;
            let gs = 0.25 * (o[i - 1] + o[i + 1] + o[i - s] + o[i + s] - h2 * f.data[i]);
            u.data[i] = o[i] + omega * (gs - o[i]);
        }
    }
    u.wrap();
}

/// Lexicographic SOR. On a periodic box the ghosts that stand for points
/// already visited in this sweep are refreshed as the sweep passes them,
/// so the wrap-around neighbours are the new values, as in the matrix
/// splitting.
fn lexicographic(u: &mut Field, f: &Field, omega: f64) {
    let m = u.mesh;
    let (n, s, h2) = (m.n, m.stride(), m.h * m.h);
    let periodic = m.boundary == Boundary::Periodic;
    let d = &mut u.data;
    for j in 1..=n {
        for i in j * s + 1..=j * s + n {
            let gs = 0.25 * (d[i - 1] + d[i + 1] + d[i - s] + d[i + s] - h2 * f.data[i]);
            d[i] += omega * (gs - d[i]);
            if periodic && i == j * s + 1 {
                d[i + n] = d[i];
            }
        }
        if periodic && j == 1 {
            d.copy_within(s..2 * s, (n + 1) * s);
        }
    }
    u.wrap();
}

/// One colour of red-black SOR: the points with (i + j) % 2 == colour.
fn red_black_colour(u: &mut Field, f: &Field, omega: f64, colour: usize) {
    let m = u.mesh;
    let (n, s, h2) = (m.n, m.stride(), m.h * m.h);
    let d = &mut u.data;
    for j in 1..=n {
        let first = 1 + (j + 1 + colour) % 2;
        let mut i = j * s + first;
        while i <= j * s + n {
            let gs = 0.25 * (d[i - 1] + d[i + 1] + d[i - s] + d[i + s] - h2 * f.data[i]);
            d[i] += omega * (gs - d[i]);
            i += 2;
        }
    }
    u.wrap();
}
