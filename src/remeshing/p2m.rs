//! Particle-to-mesh interpolation, eq. 49: Gamma_p = sum_q Gamma~_q
//! W((x_p - x~_q) / h), in 1-D and, by tensor products W(u_x) W(u_y), in
//! 2-D. On a periodic grid every weight lands somewhere, so mass is kept
//! exactly (eq. 51); on a bounded grid weights falling outside are lost.

use crate::kernels::Kernel;

/// A uniform mesh of n nodes x_i = origin + i h.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    pub n: usize,
    pub h: f64,
    pub origin: f64,
    pub periodic: bool,
}

impl Grid {
    pub fn node(&self, i: usize) -> f64 {
        self.origin + i as f64 * self.h
    }

    /// The node index of integer offset j, if it is on the mesh.
    fn index(&self, j: i64) -> Option<usize> {
        let n = self.n as i64;
        if self.periodic {
            Some(j.rem_euclid(n) as usize)
        } else {
            (0..n).contains(&j).then_some(j as usize)
        }
    }

    /// The mesh nodes within the kernel's support of x, with their weights.
    pub fn weights(&self, kernel: Kernel, x: f64) -> impl Iterator<Item = (usize, f64)> + '_ {
        let s = (x - self.origin) / self.h;
        let reach = kernel.support().ceil() as i64;
        let base = s.floor() as i64;
        (base - reach..=base + reach + 1).filter_map(move |j| {
            let w = kernel.weight(s - j as f64);
            (w != 0.0).then_some(())?;
            self.index(j).map(|i| (i, w))
        })
    }
}

/// Eq. 49 in 1-D: strengths on the mesh from particles (x, Gamma).
pub fn remesh_1d(kernel: Kernel, grid: Grid, particles: &[(f64, f64)]) -> Vec<f64> {
    let mut out = vec![0.0; grid.n];
    for &(x, g) in particles {
        for (i, w) in grid.weights(kernel, x) {
            out[i] += g * w;
        }
    }
    out
}

/// Eq. 49 in 2-D on gx by gy nodes (row-major, y outer): particles (x, y, Gamma).
pub fn remesh_2d(kernel: Kernel, gx: Grid, gy: Grid, particles: &[(f64, f64, f64)]) -> Vec<f64> {
    let mut out = vec![0.0; gx.n * gy.n];
    let mut wx: Vec<(usize, f64)> = Vec::with_capacity(8);
    for &(x, y, g) in particles {
        wx.clear();
        wx.extend(gx.weights(kernel, x));
        for (j, wy) in gy.weights(kernel, y) {
            for &(i, w) in &wx {
                out[j * gx.n + i] += g * w * wy;
            }
        }
    }
    out
}
