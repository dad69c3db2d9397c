//! The stability polynomial R(z) a Runge-Kutta scheme induces, obtained by
//! running its stages (the integrators' own tableaus,
//! `crate::integrators::tableau`) on x' = z x with polynomials in z as the
//! state. Nothing is typed in by hand: a wrong coefficient gives a wrong
//! polynomial, and the tests see it.

use crate::integrators::tableau::{ButcherTableau, LowStorage};
use crate::numerics::poly::Poly;

/// R(z) of a Butcher tableau: k_i = z (1 + sum_j a_ij k_j), R = 1 + sum b_i k_i.
pub fn butcher_stability_polynomial(t: &ButcherTableau) -> Poly {
    let z = Poly::monomial(1.0, 1);
    let mut k: Vec<Poly> = Vec::with_capacity(t.b.len());
    for row in t.a {
        let arg = row
            .iter()
            .zip(&k)
            .fold(Poly::constant(1.0), |acc, (&a, kj)| acc.add(&kj.scale(a)));
        k.push(z.mul(&arg));
    }
    t.b.iter()
        .zip(&k)
        .fold(Poly::constant(1.0), |acc, (&b, ki)| acc.add(&ki.scale(b)))
}

/// R(z) of a 2N-storage scheme, by running its two registers on x' = z x.
pub fn low_storage_stability_polynomial(s: &LowStorage) -> Poly {
    let z = Poly::monomial(1.0, 1);
    let mut x = Poly::constant(1.0);
    let mut q = Poly::constant(0.0);
    for (&a, &b) in s.a.iter().zip(s.b) {
        q = q.scale(a).add(&z.mul(&x));
        x = x.add(&q.scale(b));
    }
    x
}
