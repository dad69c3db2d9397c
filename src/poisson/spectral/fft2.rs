//! 2-D transforms of real data on rustfft's complex FFTs: two real rows go
//! through one complex FFT (x + i y) and are separated by Hermitian
//! symmetry, so a real nx x ny transform costs ny/2 row FFTs and nx/2 + 1
//! column FFTs. The discrete sine transform (DST-I) is one complex FFT of
//! length 2(n + 1) per two lines, of their odd extensions.
//!
//! Bits across targets: rustfft computes its twiddle factors with std's
//! `cos`/`sin` (glibc natively, the `libm` port on wasm32), which differ in
//! the last bit for some angles from length 32 up (glibc 2.36 against libm
//! 0.2.16, x86_64: 0 of 16, 1 of 32, 25 of 512, 141 of 2048 twiddles), so FFT
//! solves agree between native and wasm to round-off, not bit for bit (the
//! size of such a difference: `simd_and_scalar_ffts_agree_to_round_off` in
//! `tests/poisson.rs`, 6e-16 relative). Parity digests of runs that use an
//! FFT must round before hashing or be computed per target. The scalar
//! planner is the default because it runs the same algorithm on every
//! target (the SIMD planners pick AVX/SSE butterflies natively, with fused
//! multiply-adds, and rustfft's `wasm_simd` feature is off).

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner, FftPlannerScalar};
use std::sync::Arc;

/// Which of rustfft's planners builds the transforms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FftBackend {
    /// `FftPlannerScalar`: the same algorithm natively and in wasm.
    #[default]
    Scalar,
    /// `FftPlanner::new()`: AVX or SSE natively when the CPU has them
    /// (faster, other bits); scalar in wasm (no `wasm_simd` feature).
    Simd,
}

/// A forward and an inverse complex FFT of one length.
pub struct FftPair {
    pub len: usize,
    pub forward: Arc<dyn Fft<f64>>,
    pub inverse: Arc<dyn Fft<f64>>,
}

impl FftPair {
    pub fn new(len: usize, backend: FftBackend) -> FftPair {
        let (forward, inverse) = match backend {
            FftBackend::Scalar => {
                let mut p = FftPlannerScalar::new();
                (p.plan_fft_forward(len), p.plan_fft_inverse(len))
            }
            FftBackend::Simd => {
                let mut p = FftPlanner::new();
                (p.plan_fft_forward(len), p.plan_fft_inverse(len))
            }
        };
        FftPair {
            len,
            forward,
            inverse,
        }
    }
}

/// The real 2-D FFT of an nx x ny array (row-major, x fastest). The
/// spectrum is stored transposed: column kx = 0..=nx/2 is the contiguous
/// run spectrum[kx * ny .. (kx + 1) * ny] over ky = 0..ny.
pub struct RealFft2 {
    pub nx: usize,
    pub ny: usize,
    rows: FftPair,
    cols: FftPair,
    line: Vec<Complex<f64>>,
}

impl RealFft2 {
    pub fn new(nx: usize, ny: usize, backend: FftBackend) -> RealFft2 {
        RealFft2 {
            nx,
            ny,
            rows: FftPair::new(nx, backend),
            cols: FftPair::new(ny, backend),
            line: vec![Complex::default(); nx],
        }
    }

    /// The number of stored spectral columns, nx/2 + 1.
    pub fn half(&self) -> usize {
        self.nx / 2 + 1
    }

    /// Unnormalised forward transform of `data` (nx * ny values).
    pub fn forward(&mut self, data: &[f64], spectrum: &mut Vec<Complex<f64>>) {
        self.forward_rows(data, spectrum, self.ny);
    }

    /// `forward` for data whose rows from `rows` on are zero: their row
    /// transforms are zero and are skipped (the same bits, fewer FFTs; the
    /// free-space solve's padded half).
    pub fn forward_rows(&mut self, data: &[f64], spectrum: &mut Vec<Complex<f64>>, rows: usize) {
        let (nx, ny, half) = (self.nx, self.ny, self.half());
        spectrum.clear();
        spectrum.resize(half * ny, Complex::default());
        for y in (0..ny.min(rows)).step_by(2) {
            let second = y + 1 < ny;
            for x in 0..nx {
                let b = if second { data[(y + 1) * nx + x] } else { 0.0 };
                self.line[x] = Complex::new(data[y * nx + x], b);
            }
            self.rows.forward.process(&mut self.line);
            for k in 0..half {
                let z = self.line[k];
                let zc = self.line[(nx - k) % nx].conj();
                spectrum[k * ny + y] = (z + zc) * 0.5;
                if second {
                    // (z - conj(z_{-k})) / 2i
                    let d = (z - zc) * 0.5;
                    spectrum[k * ny + y + 1] = Complex::new(d.im, -d.re);
                }
            }
        }
        self.cols.forward.process(spectrum);
    }

    /// Inverse of `forward`, normalised (so inverse(forward(a)) = a);
    /// consumes the spectrum.
    pub fn inverse(&mut self, spectrum: &mut [Complex<f64>], data: &mut [f64]) {
        self.inverse_rows(spectrum, data, self.ny);
    }

    /// `inverse` for the first `rows` rows only (the others of `data` are
    /// left as they were; the free-space solve reads only its own quarter).
    pub fn inverse_rows(&mut self, spectrum: &mut [Complex<f64>], data: &mut [f64], rows: usize) {
        let (nx, ny, half) = (self.nx, self.ny, self.half());
        self.cols.inverse.process(spectrum);
        let scale = 1.0 / (nx * ny) as f64;
        for y in (0..ny.min(rows)).step_by(2) {
            let second = y + 1 < ny;
            for k in 0..nx {
                let (kk, flip) = if k < half { (k, false) } else { (nx - k, true) };
                let mut a = spectrum[kk * ny + y];
                let mut b = if second {
                    spectrum[kk * ny + y + 1]
                } else {
                    Complex::default()
                };
                if flip {
                    a = a.conj();
                    b = b.conj();
                }
                // a + i b
                self.line[k] = Complex::new(a.re - b.im, a.im + b.re);
            }
            self.rows.inverse.process(&mut self.line);
            for x in 0..nx {
                data[y * nx + x] = self.line[x].re * scale;
                if second {
                    data[(y + 1) * nx + x] = self.line[x].im * scale;
                }
            }
        }
    }
}

/// DST-I of length n, S_k = sum_{j=1..n} x_j sin(pi j k / (n + 1)), applied
/// to many lines at once, two per complex FFT of the odd extension.
pub struct SineTransform {
    pub n: usize,
    fft: FftPair,
    buf: Vec<Complex<f64>>,
}

impl SineTransform {
    pub fn new(n: usize, backend: FftBackend) -> SineTransform {
        let len = 2 * (n + 1);
        SineTransform {
            n,
            fft: FftPair::new(len, backend),
            buf: vec![Complex::default(); len],
        }
    }

    /// Transforms each of the `lines` consecutive runs of n values in
    /// place (unnormalised: applying it twice multiplies by (n + 1) / 2).
    pub fn apply(&mut self, data: &mut [f64]) {
        let n = self.n;
        let lines = data.len() / n;
        for l in (0..lines).step_by(2) {
            let second = l + 1 < lines;
            self.buf.fill(Complex::default());
            for j in 0..n {
                let a = data[l * n + j];
                let b = if second { data[(l + 1) * n + j] } else { 0.0 };
                self.buf[j + 1] = Complex::new(a, b);
                self.buf[2 * n + 1 - j] = Complex::new(-a, -b);
            }
            self.fft.forward.process(&mut self.buf);
            // FFT(a + i b) = -2i S_a + 2 S_b
            for k in 0..n {
                let z = self.buf[k + 1];
                data[l * n + k] = -0.5 * z.im;
                if second {
                    data[(l + 1) * n + k] = 0.5 * z.re;
                }
            }
        }
    }
}

/// The transpose of an n x n row-major array, in place.
pub fn transpose_square(data: &mut [f64], n: usize) {
    for j in 0..n {
        for i in j + 1..n {
            data.swap(j * n + i, i * n + j);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pruned_row_transforms_give_the_same_bits() {
        for (n, rows) in [(540usize, 270usize), (66, 33)] {
            let mut fft = RealFft2::new(n, n, FftBackend::Scalar);
            let data: Vec<f64> = (0..n * n)
                .map(|k| {
                    if k / n < rows {
                        ((k * 7919) % 1000) as f64 / 999.0 - 0.5
                    } else {
                        0.0
                    }
                })
                .collect();
            let (mut full, mut pruned) = (Vec::new(), Vec::new());
            fft.forward(&data, &mut full);
            fft.forward_rows(&data, &mut pruned, rows);
            assert!(
                full.iter()
                    .zip(&pruned)
                    .all(|(a, b)| a.re.to_bits() == b.re.to_bits()
                        && a.im.to_bits() == b.im.to_bits())
            );
            let (mut a, mut b) = (vec![0.0; n * n], vec![0.0; n * n]);
            fft.inverse(&mut full, &mut a);
            fft.inverse_rows(&mut pruned, &mut b, rows);
            assert!(a[..rows * n]
                .iter()
                .zip(&b[..rows * n])
                .all(|(x, y)| x.to_bits() == y.to_bits()));
        }
    }
}
