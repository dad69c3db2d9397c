//! Runge-Kutta schemes as data: Butcher tableaus (a, b, c and the order)
//! and Williamson's 2N-storage registers. The integrators run them; the
//! stability analysis (`crate::stability::runge_kutta`) turns the same
//! coefficients into R(z), so a wrong coefficient shows up in both.

/// An explicit Runge-Kutta scheme in Butcher form (strictly lower `a`;
/// `c` the stage times, each the sum of its row of `a`).
#[derive(Debug, PartialEq)]
pub struct ButcherTableau {
    pub a: &'static [&'static [f64]],
    pub b: &'static [f64],
    pub c: &'static [f64],
    pub order: u32,
}

/// Explicit Euler (notes eq. 20) as a one-stage tableau, for the
/// first-order systems (diffusion, vortex particles) that run tableaus.
pub const EXPLICIT_EULER: ButcherTableau = ButcherTableau {
    a: &[&[]],
    b: &[1.0],
    c: &[0.0],
    order: 1,
};

/// Heun's second-order scheme (the trapezoidal predictor-corrector).
pub const HEUN_RK2: ButcherTableau = ButcherTableau {
    a: &[&[], &[1.0]],
    b: &[0.5, 0.5],
    c: &[0.0, 1.0],
    order: 2,
};

/// Kutta's third-order scheme.
pub const KUTTA_RK3: ButcherTableau = ButcherTableau {
    a: &[&[], &[0.5], &[-1.0, 2.0]],
    b: &[1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0],
    c: &[0.0, 0.5, 1.0],
    order: 3,
};

/// The classical fourth-order scheme (notes ch.1 sec.6.1).
pub const CLASSICAL_RK4: ButcherTableau = ButcherTableau {
    a: &[&[], &[0.5], &[0.0, 0.5], &[0.0, 0.0, 1.0]],
    b: &[1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
    c: &[0.0, 0.5, 0.5, 1.0],
    order: 4,
};

/// A 2N-storage (Williamson) scheme: per stage q <- A_i q + dt f(x),
/// x <- x + B_i q, at stage time t + c_i dt.
#[derive(Debug, PartialEq)]
pub struct LowStorage {
    pub a: &'static [f64],
    pub b: &'static [f64],
    pub c: &'static [f64],
    pub order: u32,
}

/// Williamson's third-order 2N-storage scheme (notes Example 1.4;
/// Williamson, J. Comput. Phys. 35:48, 1980; docs/REFERENCE.md "Linear
/// stability"). A_2 = -5/9: the sign slip +5/9 found in copies of it
/// breaks third order.
pub const WILLIAMSON_RK3: LowStorage = LowStorage {
    a: &[0.0, -5.0 / 9.0, -153.0 / 128.0],
    b: &[1.0 / 3.0, 15.0 / 16.0, 8.0 / 15.0],
    c: &[0.0, 1.0 / 3.0, 0.75],
    order: 3,
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stage_times_are_the_row_sums_and_weights_sum_to_one() {
        for t in [&HEUN_RK2, &KUTTA_RK3, &CLASSICAL_RK4] {
            for (row, c) in t.a.iter().zip(t.c) {
                assert_eq!(row.iter().sum::<f64>(), *c);
            }
            assert!((t.b.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        }
    }
}
