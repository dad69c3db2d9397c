//! The 5-point Laplacian (notes ch.2 sec.4.2, the 2-D form of
//! (Phi_{i-1} - 2 Phi_i + Phi_{i+1}) / dx^2 = q), its residual and the
//! operation counts every solver reports.
//!
//! Convention throughout `poisson`: the solvers solve Delta_h u = f, the
//! notes' Delta psi = f, and the residual is r = f - Delta_h u.

use super::mesh::{Boundary, Field};

/// Operation counters: an estimate of floating-point operations and the
/// mesh-point updates they were spent on, so work can be compared across
/// relaxation, multigrid and FFT solves without a clock.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Work {
    /// Estimated flops (the per-point counts are the `FLOPS_*` constants).
    pub flops: u64,
    /// Mesh points visited by a relaxation, residual or transfer.
    pub points: u64,
}

/// Flops of one 5-point stencil application (4 adds, 1 mul, 1 sub).
pub const FLOPS_STENCIL: u64 = 6;
/// Flops of one relaxation update of a point (stencil, scale, blend).
pub const FLOPS_RELAX: u64 = 8;
/// Flops of one full-weighting restriction per coarse point.
pub const FLOPS_RESTRICT: u64 = 12;
/// Flops of the bilinear prolongation and correction per fine point.
pub const FLOPS_PROLONG: u64 = 3;

impl Work {
    pub fn add(&mut self, flops_per_point: u64, points: usize) {
        self.flops += flops_per_point * points as u64;
        self.points += points as u64;
    }

    /// The flops of a complex FFT of length m (5 m log2 m, the usual
    /// radix-2 count), `count` times.
    pub fn add_fft(&mut self, m: usize, count: usize) {
        let log2 = (usize::BITS - m.max(1).leading_zeros()) as u64;
        self.flops += 5 * m as u64 * log2 * count as u64;
        self.points += (m * count) as u64;
    }
}

/// Delta_h u at stored index i (row stride s).
#[inline]
fn stencil(d: &[f64], i: usize, s: usize, inv_h2: f64) -> f64 {
    (d[i - 1] + d[i + 1] + d[i - s] + d[i + s] - 4.0 * d[i]) * inv_h2
}

/// Delta_h u at every unknown, into `out` (same mesh). A periodic `u`
/// must be wrapped (every solver keeps its fields wrapped).
pub fn apply_laplacian(u: &Field, out: &mut Field, work: &mut Work) {
    let m = u.mesh;
    let (n, s) = (m.n, m.stride());
    let inv_h2 = 1.0 / (m.h * m.h);
    for j in 1..=n {
        let row = j * s;
        for i in row + 1..=row + n {
            out.data[i] = stencil(&u.data, i, s, inv_h2);
        }
    }
    out.wrap();
    work.add(FLOPS_STENCIL, n * n);
}

/// The residual r = f - Delta_h u into `r`.
pub fn residual(u: &Field, f: &Field, r: &mut Field, work: &mut Work) {
    let m = u.mesh;
    let (n, s) = (m.n, m.stride());
    let inv_h2 = 1.0 / (m.h * m.h);
    for j in 1..=n {
        let row = j * s;
        for i in row + 1..=row + n {
            r.data[i] = f.data[i] - stencil(&u.data, i, s, inv_h2);
        }
    }
    if m.boundary == Boundary::Periodic {
        r.wrap();
    } else {
        zero_ring(r);
    }
    work.add(FLOPS_STENCIL + 1, n * n);
}

/// The grid L2 norm of the residual f - Delta_h u.
pub fn residual_norm(u: &Field, f: &Field, work: &mut Work) -> f64 {
    let mut r = Field::zeros(u.mesh);
    residual(u, f, &mut r, work);
    r.l2()
}

/// Zeroes the ghost ring (homogeneous Dirichlet data for a correction).
pub fn zero_ring(f: &mut Field) {
    let s = f.mesh.stride();
    let d = &mut f.data;
    d[..s].fill(0.0);
    d[(s - 1) * s..].fill(0.0);
    for j in 1..s - 1 {
        d[j * s] = 0.0;
        d[j * s + s - 1] = 0.0;
    }
}
