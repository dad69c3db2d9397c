//! The periodic box solved by the FFT: Delta u = f diagonalises in Fourier
//! modes, u_hat(k) = f_hat(k) / lambda(k), with the mean (k = 0) set to zero
//! (f must have zero mean: the compatibility condition of the periodic
//! problem; its mean is dropped and reported).

use super::fft2::{FftBackend, RealFft2};
use crate::poisson::mesh::{Boundary, Field, Mesh};
use crate::poisson::operator::Work;
use rustfft::num_complex::Complex;
use std::f64::consts::PI;

/// Which inverse is applied.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Symbol {
    /// The 5-point Laplacian's eigenvalues -(4/h^2)(sin^2(pi kx/n) +
    /// sin^2(pi ky/n)): discretise, then invert (the notes' first path).
    FivePoint,
    /// The continuous Laplacian's -(2 pi / L)^2 (kx^2 + ky^2) with signed
    /// wavenumbers: invert, then discretise (the second path, eq. 63 with
    /// the periodic Green's function).
    Exact,
}

/// A periodic FFT solver for one mesh.
pub struct PeriodicFft {
    pub mesh: Mesh,
    pub symbol: Symbol,
    fft: RealFft2,
    /// 1 / lambda per stored spectral entry (0 for the mean).
    inverse_symbol: Vec<f64>,
    spectrum: Vec<Complex<f64>>,
    values: Vec<f64>,
    /// The mean of the last right-hand side, which the solve dropped.
    pub dropped_mean: f64,
}

impl PeriodicFft {
    pub fn new(mesh: Mesh, symbol: Symbol, backend: FftBackend) -> Result<PeriodicFft, String> {
        if mesh.boundary != Boundary::Periodic {
            return Err("the FFT solve is for the periodic box".into());
        }
        let n = mesh.n;
        let fft = RealFft2::new(n, n, backend);
        let half = fft.half();
        let side = mesh.h * n as f64;
        let eig = |k: usize| -> f64 {
            match symbol {
                Symbol::FivePoint => {
                    let s = libm::sin(PI * k as f64 / n as f64);
                    -4.0 * s * s / (mesh.h * mesh.h)
                }
                Symbol::Exact => {
                    let signed = if 2 * k > n {
                        k as f64 - n as f64
                    } else {
                        k as f64
                    };
                    let w = 2.0 * PI * signed / side;
                    -w * w
                }
            }
        };
        let mut inverse_symbol = vec![0.0; half * n];
        for kx in 0..half {
            for ky in 0..n {
                let l = eig(kx) + eig(ky);
                inverse_symbol[kx * n + ky] = if kx == 0 && ky == 0 { 0.0 } else { 1.0 / l };
            }
        }
        Ok(PeriodicFft {
            mesh,
            symbol,
            fft,
            inverse_symbol,
            spectrum: Vec::new(),
            values: vec![0.0; n * n],
            dropped_mean: 0.0,
        })
    }

    /// u with Delta u = f - mean(f) and mean(u) = 0.
    pub fn solve(&mut self, u: &mut Field, f: &Field, work: &mut Work) {
        let n = self.mesh.n;
        let rhs = f.interior();
        self.fft.forward(&rhs, &mut self.spectrum);
        self.dropped_mean = self.spectrum[0].re / (n * n) as f64;
        for (s, g) in self.spectrum.iter_mut().zip(&self.inverse_symbol) {
            *s *= *g;
        }
        self.fft.inverse(&mut self.spectrum, &mut self.values);
        u.set_interior(&self.values);
        // Two real 2-D transforms: n/2 row FFTs and n/2 + 1 column FFTs each.
        work.add_fft(n, 2 * (n / 2 + n / 2 + 1));
        work.add(1, n * n);
    }
}
