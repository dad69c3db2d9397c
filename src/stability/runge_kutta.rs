//! Runge-Kutta schemes as stage coefficients, and the stability polynomial
//! R(z) each one induces, obtained by running the stages on x' = z x with
//! polynomials in z as the state. Nothing is typed in by hand: a wrong
//! coefficient gives a wrong polynomial, and the tests see it.

use crate::numerics::poly::Poly;

/// An explicit Runge-Kutta scheme in Butcher form (strictly lower `a`).
pub struct ButcherTableau {
    pub a: &'static [&'static [f64]],
    pub b: &'static [f64],
}

/// Heun's second-order scheme (the trapezoidal predictor-corrector).
pub const HEUN_RK2: ButcherTableau = ButcherTableau {
    a: &[&[], &[1.0]],
    b: &[0.5, 0.5],
};

/// Kutta's third-order scheme.
pub const KUTTA_RK3: ButcherTableau = ButcherTableau {
    a: &[&[], &[0.5], &[-1.0, 2.0]],
    b: &[1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0],
};

/// The classical fourth-order scheme (notes ch.1 sec.6.1).
pub const CLASSICAL_RK4: ButcherTableau = ButcherTableau {
    a: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]],
    b: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
};

/// A 2N-storage (Williamson) scheme: per stage q <- A_i q + dt f(x),
/// x <- x + B_i q.
pub struct LowStorage {
    pub a: &'static [f64],
    pub b: &'static [f64],
}

/// Williamson's third-order 2N-storage scheme (notes Example 1.4; Williamson,
/// J. Comput. Phys. 35:48, 1980). A_2 = -5/9: the sign slip +5/9 found in
/// copies of it breaks third order.
pub const WILLIAMSON_RK3: LowStorage = LowStorage {
    a: &[0.0, -5.0 / 9.0, -153.0 / 128.0],
    b: &[1.0 / 3.0, 15.0 / 16.0, 8.0 / 15.0],
};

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
