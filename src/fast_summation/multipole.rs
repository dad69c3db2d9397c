//! Complex multipole expansions of the 2-D logarithmic potential
//! (Greengard & Rokhlin, J. Comput. Phys. 73, 1987, Lemmas 2.1-2.3).
//! With z = x + i y, charges q_j at z_j near a centre z_c give
//!   sum_j q_j log(z - z_j) = a_0 log(z - z_c) + sum_{k>=1} a_k / (z - z_c)^k,
//!   a_0 = sum_j q_j,  a_k = -sum_j q_j (z_j - z_c)^k / k,
//! and the potential of `kernel` is -(1/2 pi) Re of it. Order p keeps
//! a_0..a_{p-1}: p = 1 is Barnes & Hut's monopole.

use crate::numerics::Complex;

/// Coefficients a_0..a_{p-1} about `centre` (a_0 real: the total charge).
#[derive(Clone, Debug, PartialEq)]
pub struct Multipole {
    pub centre: Complex,
    pub coefficients: Vec<Complex>,
}

impl Multipole {
    /// The expansion of charges (positions, strengths) about `centre`.
    pub fn from_charges(
        centre: Complex,
        points: &[[f64; 2]],
        charges: &[f64],
        p: usize,
    ) -> Multipole {
        let mut a = vec![Complex::ZERO; p];
        for (z, &q) in points.iter().zip(charges) {
            let d = Complex::new(z[0], z[1]) - centre;
            a[0].re += q;
            let mut dk = Complex::real(q);
            for (k, ak) in a.iter_mut().enumerate().skip(1) {
                dk = dk * d;
                *ak = *ak - dk.scale(1.0 / k as f64);
            }
        }
        Multipole {
            centre,
            coefficients: a,
        }
    }

    /// The child's expansion shifted to `centre` (Lemma 2.3) and added in:
    /// b_l = -a_0 d^l / l + sum_{k=1..l} a_k d^{l-k} C(l-1, k-1),
    /// d = child centre - centre.
    pub fn add_shifted(&mut self, child: &Multipole, binomial: &Binomials) {
        let p = self.coefficients.len();
        let d = child.centre - self.centre;
        let a = &child.coefficients;
        let mut powers = vec![Complex::ONE; p];
        for l in 1..p {
            powers[l] = powers[l - 1] * d;
        }
        self.coefficients[0] = self.coefficients[0] + a[0];
        for l in 1..p {
            let mut b = (a[0] * powers[l]).scale(-1.0 / l as f64);
            for k in 1..=l {
                b = b + (a[k] * powers[l - k]).scale(binomial.get(l - 1, k - 1));
            }
            self.coefficients[l] = self.coefficients[l] + b;
        }
    }

    /// See `evaluate`.
    #[inline]
    pub fn evaluate(&self, z: [f64; 2], potential: bool) -> (Complex, f64) {
        evaluate(self.centre, &self.coefficients, z, potential)
    }
}

/// The expansion (centre, a_0..a_{p-1})'s d/dz at z: a_0 / w - sum_k k a_k
/// / w^{k+1}, w = z - z_c, and (if asked) Re of the expansion itself; the
/// field of the point kernel is -(1/2 pi) (Re, -Im) of the derivative and
/// its potential -(1/2 pi) times the real part.
#[inline]
pub fn evaluate(centre: Complex, a: &[Complex], z: [f64; 2], potential: bool) -> (Complex, f64) {
    let w = Complex::new(z[0] - centre.re, z[1] - centre.im);
    let r2 = w.norm_sqr();
    let inv = Complex::new(w.re / r2, -w.im / r2);
    // Horner in inv: sum_{k>=1} a_k inv^k and sum k a_k inv^k.
    let mut s = Complex::ZERO;
    let mut ds = Complex::ZERO;
    for k in (1..a.len()).rev() {
        s = (s + a[k]) * inv;
        ds = (ds + a[k].scale(k as f64)) * inv;
    }
    let derivative = (a[0] - ds) * inv;
    let pot = if potential {
        a[0].re * 0.5 * libm::log(r2) + s.re
    } else {
        0.0
    };
    (derivative, pot)
}

/// Binomial coefficients C(n, k) for n < p.
pub struct Binomials {
    p: usize,
    table: Vec<f64>,
}

impl Binomials {
    pub fn new(p: usize) -> Binomials {
        let p = p.max(1);
        let mut table = vec![0.0; p * p];
        for n in 0..p {
            table[n * p] = 1.0;
            for k in 1..=n {
                table[n * p + k] =
                    table[(n - 1) * p + k - 1] + if k < n { table[(n - 1) * p + k] } else { 0.0 };
            }
        }
        Binomials { p, table }
    }

    pub fn get(&self, n: usize, k: usize) -> f64 {
        self.table[n * self.p + k]
    }
}
