//! The unbounded (free-space) 2-D solve by domain doubling (Hockney &
//! Eastwood, "Computer Simulation Using Particles", 1981, sec. 6-5): the
//! notes' second path, u = G * f (eq. 63), as a quadrature over the mesh,
//! u_i = h^2 sum_j G_Delta(x_i - x_j) f_j, with G_Delta = ln r / (2 pi) the
//! Green's function of Delta (that is, minus G = -ln r / (2 pi), the
//! Green's function of -Delta). The sum is a linear convolution; on a mesh
//! of twice the size, zero-padded, it equals the circular one the FFT
//! computes, so nothing wraps around.
//!
//! The kernel at r = 0 is the cell average of G_Delta over the mesh cell
//! [-h/2, h/2]^2 (the singularity is integrable), (1/2 pi)(ln(h/2) + pi/4 +
//! ln(2)/2 - 3/2); at every other offset it is the point value.

use super::fft2::{FftBackend, RealFft2};
use crate::poisson::mesh::{Boundary, Field, Mesh};
use crate::poisson::operator::Work;
use rustfft::num_complex::Complex;
use std::f64::consts::PI;

/// The free-space Green's function of Delta at distance r > 0.
pub fn green_laplacian(r: f64) -> f64 {
    libm::log(r) / (2.0 * PI)
}

/// The cell average of `green_laplacian` over a square cell of side h
/// centred on the singularity.
pub fn green_laplacian_cell(h: f64) -> f64 {
    (libm::log(0.5 * h) + 0.25 * PI + 0.5 * core::f64::consts::LN_2 - 1.5) / (2.0 * PI)
}

/// A free-space solver for one mesh: the kernel's spectrum is computed once.
pub struct FreeSpace {
    pub mesh: Mesh,
    fft: RealFft2,
    kernel: Vec<Complex<f64>>,
    spectrum: Vec<Complex<f64>>,
    padded: Vec<f64>,
}

impl FreeSpace {
    pub fn new(mesh: Mesh, backend: FftBackend) -> Result<FreeSpace, String> {
        if mesh.boundary != Boundary::FreeSpace {
            return Err("the domain-doubling solve is for a free-space mesh".into());
        }
        let (n, h) = (mesh.n, mesh.h);
        let big = 2 * n;
        let mut g = vec![0.0; big * big];
        for q in 0..big {
            for p in 0..big {
                // offsets -(n-1)..(n-1), wrapped; offset n is never read
                let dx = if p <= n { p } else { big - p } as f64 * h;
                let dy = if q <= n { q } else { big - q } as f64 * h;
                let r = libm::hypot(dx, dy);
                g[q * big + p] = if p == 0 && q == 0 {
                    green_laplacian_cell(h)
                } else {
                    green_laplacian(r)
                };
            }
        }
        let mut fft = RealFft2::new(big, big, backend);
        let mut kernel = Vec::new();
        fft.forward(&g, &mut kernel);
        let h2 = h * h;
        kernel.iter_mut().for_each(|k| *k *= h2);
        Ok(FreeSpace {
            mesh,
            fft,
            kernel,
            spectrum: Vec::new(),
            padded: g,
        })
    }

    /// u = G_Delta * f on the mesh's nodes (Delta u = f, u ~ (Q/2 pi) ln r
    /// far away, Q = the integral of f).
    pub fn solve(&mut self, u: &mut Field, f: &Field, work: &mut Work) {
        let n = self.mesh.n;
        let big = 2 * n;
        self.padded.fill(0.0);
        for j in 0..n {
            self.padded[j * big..j * big + n].copy_from_slice(f.row(j));
        }
        // Rows n..2n of the padded data are zero, and only rows 0..n of the
        // result are read: those row transforms are skipped.
        self.fft.forward_rows(&self.padded, &mut self.spectrum, n);
        for (s, k) in self.spectrum.iter_mut().zip(&self.kernel) {
            *s *= *k;
        }
        self.fft
            .inverse_rows(&mut self.spectrum, &mut self.padded, n);
        for j in 0..n {
            let start = u.mesh.idx(0, j);
            u.data[start..start + n].copy_from_slice(&self.padded[j * big..j * big + n]);
        }
        work.add_fft(big, 2 * (n.div_ceil(2) + big / 2 + 1));
        work.add(6, big * big);
    }
}
