//! The characteristic polynomial of a scheme on the model problem.
//!
//! Applied to dx/dt = alpha x (eq. 18), a k-step scheme becomes the linear
//! recurrence sum_i c_i(z) x^{n+i} = 0, z = alpha dt. Its characteristic
//! polynomial Pi(zeta, z) = sum_i c_i(z) zeta^i is polynomial in both
//! variables:
//! - a linear multistep scheme (eq. 9): c_i(z) = alpha_i - z beta_i;
//! - a one-step scheme with amplification factor R(z) = P(z)/Q(z):
//!   Pi = Q(z) zeta - P(z).

use crate::numerics::poly::Poly;
use crate::numerics::Complex;

/// Pi(zeta, z) = sum_i zeta^i c_i(z), each c_i a polynomial in z.
#[derive(Clone, Debug, PartialEq)]
pub struct CharPoly {
    pub coeffs: Vec<Poly>,
}

impl CharPoly {
    /// A linear multistep scheme sum alpha_i x^{n+i} = dt sum beta_i f^{n+i} (eq. 9).
    pub fn multistep(alpha: &[f64], beta: &[f64]) -> Self {
        assert_eq!(
            alpha.len(),
            beta.len(),
            "alpha and beta need one entry per step"
        );
        let coeffs = alpha
            .iter()
            .zip(beta)
            .map(|(&a, &b)| Poly(vec![a, -b]))
            .collect();
        CharPoly { coeffs }
    }

    /// A one-step scheme with x^{n+1} = P(z)/Q(z) x^n.
    pub fn one_step(p: Poly, q: Poly) -> Self {
        CharPoly {
            coeffs: vec![p.scale(-1.0), q],
        }
    }

    /// Number of steps k (the degree in zeta).
    pub fn steps(&self) -> usize {
        self.coeffs.len() - 1
    }

    /// The recurrence coefficients c_i(z), lowest power of zeta first.
    pub fn in_zeta(&self, z: Complex) -> Vec<Complex> {
        self.coeffs.iter().map(|p| p.eval(z)).collect()
    }

    /// Pi(zeta, .) as a polynomial in z with complex coefficients.
    pub fn in_z(&self, zeta: Complex) -> Vec<Complex> {
        let degree = self.coeffs.iter().map(|p| p.0.len()).max().unwrap_or(1);
        (0..degree)
            .map(|j| {
                self.coeffs
                    .iter()
                    .enumerate()
                    .fold(Complex::ZERO, |acc, (i, p)| {
                        let c = p.0.get(j).copied().unwrap_or(0.0);
                        acc + zeta.powi(i as u32).scale(c)
                    })
            })
            .collect()
    }
}
