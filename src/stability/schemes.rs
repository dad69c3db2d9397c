//! The schemes of notes ch.1 sec.4-6 that act on dx/dt = f(x), each
//! reduced to its characteristic polynomial on the model problem (see
//! [`CharPoly`]) from the coefficients the catalogue declares.

use super::runge_kutta::{butcher_stability_polynomial, low_storage_stability_polynomial};
use super::CharPoly;
use crate::integrators::catalogue::WITH_MODEL;
use crate::integrators::{Model, Scheme};
use crate::numerics::poly::Poly;

/// The schemes the stability scene shows: every one with a model form.
pub const SCHEMES: [Scheme; WITH_MODEL.len()] = WITH_MODEL;

/// Pi(zeta, z) on dx/dt = alpha x, z = alpha dt; None for a scheme of the
/// second-order form x'' = a (its stability is the oscillator's G).
pub fn characteristic(s: Scheme) -> Option<CharPoly> {
    let one = Poly::constant(1.0);
    Some(match s.info().model? {
        // x^{n+1} = (1 + (1 - theta) z) / (1 - theta z) x^n: explicit Euler
        // (theta = 0, notes eq. 20), implicit Euler (1, sec.5.0.1), the
        // trapezoidal rule (1/2, Example 1.2).
        Model::Theta(theta) => CharPoly::one_step(linear(1.0 - theta), linear(-theta)),
        // sum alpha_i x^{n+i} = dt sum beta_i f^{n+i} with alpha = (0, .., -1, 1)
        // and beta the Adams weights oldest first (notes Example 1.2).
        Model::AdamsBashforth(beta) => {
            let k = beta.len();
            let mut alpha = vec![0.0; k + 1];
            (alpha[k - 1], alpha[k]) = (-1.0, 1.0);
            let mut b: Vec<f64> = beta.iter().rev().copied().collect();
            b.push(0.0);
            CharPoly::multistep(&alpha, &b)
        }
        Model::Multistep { alpha, beta } => CharPoly::multistep(alpha, beta),
        Model::Butcher(t) => CharPoly::one_step(butcher_stability_polynomial(t), one),
        Model::LowStorage(l) => CharPoly::one_step(low_storage_stability_polynomial(l), one),
    })
}

/// 1 + c z, without a zero coefficient (so 1 + 0 z is the constant 1).
fn linear(c: f64) -> Poly {
    if c == 0.0 {
        Poly::constant(1.0)
    } else {
        Poly(vec![1.0, c])
    }
}
