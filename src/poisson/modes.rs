//! A mesh field in the 5-point Laplacian's eigenmodes, split into the part
//! a mesh of twice the spacing can represent (smooth) and the rest
//! (oscillatory). Relaxation damps the oscillatory part in a few sweeps and
//! leaves the smooth part (notes ch.2 sec.4.2: multigrid "works on a
//! coarser mesh to accelerate the decay of low order modes"); this is the
//! measurement that shows it.
//!
//! - Dirichlet square: e = sum_{j,k=1..n} c_jk sin(j pi x / L) sin(k pi y / L),
//!   L = (n + 1) h, by the sine transform; smooth means j, k < (n + 1)/2,
//!   the modes of the mesh with n' = (n - 1)/2 unknowns.
//! - Periodic box: e = sum a_k exp(2 pi i k.x / L) by the real FFT, with
//!   signed wavenumbers; smooth means |kx|, |ky| < n/4 (the mesh of n/2
//!   points resolves |k| < n/4).
//!
//! Both parts are grid L2 norms (Parseval), so smooth^2 + oscillatory^2 is
//! the field's norm squared. The transforms are rustfft's: the same to
//! round-off on every target, not bit for bit (see `spectral::fft2`).

use super::mesh::{Boundary, Field};
use super::spectral::fft2::{transpose_square, FftBackend, RealFft2, SineTransform};

/// The mode amplitudes of a field and its smooth and oscillatory norms.
#[derive(Clone, Debug, PartialEq)]
pub struct Modes {
    /// |coefficient| per mode, `rows` rows of `columns` (x-wavenumber
    /// fastest), row 0 the lowest y-wavenumber drawn.
    pub amplitudes: Vec<f64>,
    pub columns: usize,
    pub rows: usize,
    /// [kx0, ky0, kx1, ky1]: the wavenumbers the grid of amplitudes covers
    /// (cell edges, half a wavenumber beyond the first and last).
    pub extent: [f64; 4],
    /// A wavenumber (along either axis, in absolute value) below this is smooth.
    pub smooth_below: f64,
    /// Grid L2 norm of the smooth part.
    pub smooth: f64,
    /// Grid L2 norm of the rest.
    pub oscillatory: f64,
}

/// The modes of `field` (Dirichlet or periodic; None for a free-space
/// mesh, which has no eigenmodes of its own).
pub fn modes(field: &Field) -> Option<Modes> {
    match field.mesh.boundary {
        Boundary::Dirichlet => Some(sine_modes(field)),
        Boundary::Periodic => Some(fourier_modes(field)),
        Boundary::FreeSpace => None,
    }
}

fn sine_modes(field: &Field) -> Modes {
    let m = field.mesh;
    let n = m.n;
    let mut g = field.interior();
    let mut dst = SineTransform::new(n, FftBackend::Scalar);
    dst.apply(&mut g);
    transpose_square(&mut g, n);
    dst.apply(&mut g);
    transpose_square(&mut g, n);
    // The transform applied twice is (n + 1)/2 per axis: c = (2/(n+1))^2 S S e,
    // and h^2 sum e^2 = (h (n + 1) / 2)^2 sum c^2.
    let scale = (2.0 / (n + 1) as f64) * (2.0 / (n + 1) as f64);
    let norm = m.h * (n + 1) as f64 / 2.0;
    let smooth_below = (n + 1) as f64 / 2.0;
    let (mut s2, mut o2) = (0.0, 0.0);
    for ky in 0..n {
        for kx in 0..n {
            let c = g[ky * n + kx] * scale;
            g[ky * n + kx] = c.abs();
            if ((kx + 1) as f64) < smooth_below && ((ky + 1) as f64) < smooth_below {
                s2 += c * c;
            } else {
                o2 += c * c;
            }
        }
    }
    Modes {
        amplitudes: g,
        columns: n,
        rows: n,
        extent: [0.5, 0.5, n as f64 + 0.5, n as f64 + 0.5],
        smooth_below,
        smooth: norm * libm::sqrt(s2),
        oscillatory: norm * libm::sqrt(o2),
    }
}

fn fourier_modes(field: &Field) -> Modes {
    let m = field.mesh;
    let n = m.n;
    let mut fft = RealFft2::new(n, n, FftBackend::Scalar);
    let half = fft.half();
    let mut spectrum = Vec::new();
    fft.forward(&field.interior(), &mut spectrum);
    // e = sum a_k e^{i k x}, a_k = e_hat / n^2; h^2 sum e^2 = h^2 n^2 sum |a_k|^2
    // over all k, where the stored half counts its inner columns twice.
    let inv = 1.0 / (n * n) as f64;
    let norm = m.h * n as f64;
    let smooth_below = n as f64 / 4.0;
    let low = n / 2;
    let mut amplitudes = vec![0.0; half * n];
    let (mut s2, mut o2) = (0.0, 0.0);
    for kx in 0..half {
        let weight = if kx == 0 || 2 * kx == n { 1.0 } else { 2.0 };
        for ky in 0..n {
            let a = spectrum[kx * n + ky].norm() * inv;
            let signed = if ky >= n - low {
                ky as f64 - n as f64
            } else {
                ky as f64
            };
            // Rows from ky = -n/2 (row 0) to n/2 - 1 (or (n-1)/2 for odd n).
            let row = (signed + low as f64) as usize;
            amplitudes[row * half + kx] = a;
            if (kx as f64) < smooth_below && signed.abs() < smooth_below {
                s2 += weight * a * a;
            } else {
                o2 += weight * a * a;
            }
        }
    }
    let k0 = -(low as f64) - 0.5;
    Modes {
        amplitudes,
        columns: half,
        rows: n,
        extent: [-0.5, k0, half as f64 - 0.5, k0 + n as f64],
        smooth_below,
        smooth: norm * libm::sqrt(s2),
        oscillatory: norm * libm::sqrt(o2),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poisson::mesh::Mesh;
    use std::f64::consts::PI;

    #[test]
    fn one_mode_lands_on_its_wavenumber_and_the_parts_add_up_to_the_norm() {
        let mesh = Mesh::dirichlet_unit_square(15);
        // sin(2 pi x) sin(3 pi y) is smooth; sin(12 pi x) sin(pi y) is not.
        let f = Field::from_fn(mesh, |x, y| {
            libm::sin(2.0 * PI * x) * libm::sin(3.0 * PI * y)
                + 0.5 * libm::sin(12.0 * PI * x) * libm::sin(PI * y)
        });
        let m = modes(&f).expect("dirichlet");
        assert!((m.amplitudes[2 * 15 + 1] - 1.0).abs() < 1e-12);
        assert!((m.amplitudes[11] - 0.5).abs() < 1e-12);
        assert!((m.smooth - 0.5).abs() < 1e-12, "{}", m.smooth);
        assert!((m.oscillatory - 0.25).abs() < 1e-12, "{}", m.oscillatory);
        let total = libm::hypot(m.smooth, m.oscillatory);
        assert!((total - f.l2()).abs() < 1e-12 * f.l2());

        let mesh = Mesh::periodic_box(16, 1.0);
        let f = Field::from_fn(mesh, |x, y| {
            libm::cos(2.0 * PI * x) + 0.5 * libm::sin(2.0 * PI * (5.0 * x - 6.0 * y))
        });
        let m = modes(&f).expect("periodic");
        let at = |kx: usize, ky: i32| m.amplitudes[(ky + 8) as usize * m.columns + kx];
        assert!((at(1, 0) - 0.5).abs() < 1e-12);
        assert!((at(5, -6) - 0.25).abs() < 1e-12);
        assert!((m.smooth - libm::sqrt(0.5)).abs() < 1e-12, "{}", m.smooth);
        let total = libm::hypot(m.smooth, m.oscillatory);
        assert!((total - f.l2()).abs() < 1e-12 * f.l2());
    }
}
