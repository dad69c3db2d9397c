//! M4' particle-to-mesh and mesh-to-particle transfers for VIC: the
//! kernel's four weights per axis (`kernels::interpolation::
//! m4_prime_stencil`, eq. 49 with W = M4'), computed once per particle and
//! axis rather than by the general `remeshing::Grid::weights` iterator,
//! because VIC does it for every particle at every velocity evaluation.
//! M4' keeps the moments 0-2 (m = 3), so P2M errs by O(h^3) per particle
//! on smooth fields.

use crate::kernels::interpolation::m4_prime_stencil;

/// The first node and the four weights of a point at mesh coordinate s
/// ((x - origin) / h): nodes base..base + 3.
#[inline]
pub fn weights(s: f64) -> (i64, [f64; 4]) {
    // floor without a libm call (x86_64's baseline has no rounding
    // instruction): truncate, then step down for negatives.
    let t = s as i64;
    let b = if (t as f64) > s { t - 1 } else { t };
    (b - 1, m4_prime_stencil(s - b as f64))
}

/// Four consecutive node indices from `base` on an axis of n nodes,
/// wrapped when periodic; None if an open axis does not hold them all.
#[inline]
pub fn nodes(base: i64, n: usize, periodic: bool) -> Option<[usize; 4]> {
    let m = n as i64;
    if base >= 0 && base + 3 < m {
        let b = base as usize;
        return Some([b, b + 1, b + 2, b + 3]);
    }
    if !periodic || m == 0 {
        return None;
    }
    Some([0, 1, 2, 3].map(|k| (base + k).rem_euclid(m) as usize))
}

/// The four nodes and weights along x, then along y.
type Stencil = ([usize; 4], [f64; 4], [usize; 4], [f64; 4]);

/// A square mesh of n x n nodes origin + (i h, j h), stored with row
/// stride `stride` and first node at `offset` (so a `poisson::Field` with
/// its ghost ring can be written in place).
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    pub n: usize,
    pub h: f64,
    pub origin: [f64; 2],
    pub periodic: bool,
    pub stride: usize,
    pub offset: usize,
}

impl Layout {
    /// The nodes and weights of point p along both axes.
    /// (Inlined into the particle loops: as a call it returns 80 bytes
    /// through memory.)
    #[inline(always)]
    fn stencil(&self, p: [f64; 2]) -> Option<Stencil> {
        let inv = 1.0 / self.h;
        let (bx, wx) = weights((p[0] - self.origin[0]) * inv);
        let (by, wy) = weights((p[1] - self.origin[1]) * inv);
        Some((
            nodes(bx, self.n, self.periodic)?,
            wx,
            nodes(by, self.n, self.periodic)?,
            wy,
        ))
    }

    /// mesh[node] += scale * Gamma_p W for every particle (P2M). Returns
    /// the index of a particle whose stencil leaves an open mesh, if any.
    pub fn spread(
        &self,
        x: &[[f64; 2]],
        gamma: &[f64],
        scale: f64,
        mesh: &mut [f64],
    ) -> Result<(), usize> {
        for (k, (p, g)) in x.iter().zip(gamma).enumerate() {
            let (ix, wx, iy, wy) = self.stencil(*p).ok_or(k)?;
            for (&j, &b) in iy.iter().zip(&wy) {
                let row = self.offset + j * self.stride;
                let gb = scale * g * b;
                for (&i, &a) in ix.iter().zip(&wx) {
                    mesh[row + i] += a * gb;
                }
            }
        }
        Ok(())
    }

    /// out_p = sum W u(node) for a node field of vectors (M2P). Returns
    /// the index of a point whose stencil leaves an open mesh, if any.
    pub fn gather(
        &self,
        x: &[[f64; 2]],
        u: &[[f64; 2]],
        out: &mut [[f64; 2]],
    ) -> Result<(), usize> {
        for (k, (p, o)) in x.iter().zip(out.iter_mut()).enumerate() {
            let (ix, wx, iy, wy) = self.stencil(*p).ok_or(k)?;
            let (mut su, mut sv) = (0.0, 0.0);
            for (&j, &b) in iy.iter().zip(&wy) {
                let row = self.offset + j * self.stride;
                let (mut ru, mut rv) = (0.0, 0.0);
                for (&i, &a) in ix.iter().zip(&wx) {
                    let v = u[row + i];
                    ru += a * v[0];
                    rv += a * v[1];
                }
                su += b * ru;
                sv += b * rv;
            }
            *o = [su, sv];
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernels::interpolation::moment_sum;

    #[test]
    fn weights_keep_the_moments_and_match_the_kernel() {
        for s in [0.0, 0.25, 0.5, 0.999, 3.7, -1.2] {
            let (b, w) = weights(s);
            let m0: f64 = w.iter().sum();
            let m1: f64 = (0..4).map(|k| w[k] * (s - (b + k as i64) as f64)).sum();
            let m2: f64 = (0..4)
                .map(|k| w[k] * (s - (b + k as i64) as f64).powi(2))
                .sum();
            assert!((m0 - 1.0).abs() < 1e-15 && m1.abs() < 1e-15, "s {s}");
            assert!((m2 - moment_sum(crate::kernels::Kernel::M4Prime, s, 2)).abs() < 1e-14);
        }
        assert_eq!(nodes(-1, 8, true), Some([7, 0, 1, 2]));
        assert_eq!(nodes(-1, 8, false), None);
        assert_eq!(nodes(5, 8, false), None);
        assert_eq!(nodes(4, 8, false), Some([4, 5, 6, 7]));
    }
}
