//! Interpolation kernels W(u), u = (x - x_j) / h, zero outside the support.
//! Piecewise kernels use the notes' half-open intervals (eq. 54: -3/2 <= u
//! < -1/2, -1/2 <= u < 1/2, 1/2 <= u < 3/2), which makes the weights of a
//! point sum to one even where it sits exactly at a discontinuity.

crate::choice_enum! {
    /// The interpolation kernels of notes sec.2.3.
    pub enum Kernel {
        /// Nearest grid point, m = 1 (eq. 52).
        Ngp = ("ngp", "NGP (m = 1)"),
        /// The witch hat, m = 2 (eq. 53).
        Linear = ("linear", "linear (m = 2)"),
        /// The three-point quadratic of eq. 54, m = 3 (Lambda2).
        Lambda2 = ("lambda2", "Λ2 quadratic (m = 3)"),
        /// Monaghan's M4' (1985), m = 3, C1.
        M4Prime = ("m4_prime", "M4' (m = 3)"),
        /// M6', m = 5.
        M6Prime = ("m6_prime", "M6' (m = 5)"),
    }
}

impl Kernel {
    /// Moments conserved: sum_j (x - j)^k W(x - j) = delta_k0 for k < m.
    pub fn moments(self) -> u32 {
        match self {
            Kernel::Ngp => 1,
            Kernel::Linear => 2,
            Kernel::Lambda2 | Kernel::M4Prime => 3,
            Kernel::M6Prime => 5,
        }
    }

    /// Half-width of the support in mesh spacings.
    pub fn support(self) -> f64 {
        match self {
            Kernel::Ngp => 0.5,
            Kernel::Linear => 1.0,
            Kernel::Lambda2 => 1.5,
            Kernel::M4Prime => 2.0,
            Kernel::M6Prime => 3.0,
        }
    }

    pub fn continuity(self) -> &'static str {
        match self {
            Kernel::Ngp | Kernel::Lambda2 => "discontinuous",
            Kernel::Linear => "C0",
            Kernel::M4Prime => "C1",
            Kernel::M6Prime => "C2",
        }
    }

    pub fn weight(self, u: f64) -> f64 {
        match self {
            Kernel::Ngp => ngp(u),
            Kernel::Linear => linear(u),
            Kernel::Lambda2 => lambda2(u),
            Kernel::M4Prime => m4_prime(u),
            Kernel::M6Prime => m6_prime(u),
        }
    }
}

/// Eq. 52: 1 on [-1/2, 1/2).
pub fn ngp(u: f64) -> f64 {
    if (-0.5..0.5).contains(&u) {
        1.0
    } else {
        0.0
    }
}

/// Eq. 53: 1 - |u| for |u| < 1.
pub fn linear(u: f64) -> f64 {
    (1.0 - u.abs()).max(0.0)
}

/// Eq. 54 (docs/REFERENCE.md, "Interpolation kernels": 1 - u^2 inside,
/// (1 - |u|)(2 - |u|)/2 outside).
pub fn lambda2(u: f64) -> f64 {
    if (-0.5..0.5).contains(&u) {
        1.0 - u * u
    } else if (-1.5..1.5).contains(&u) {
        let a = u.abs();
        0.5 * (1.0 - a) * (2.0 - a)
    } else {
        0.0
    }
}

/// Monaghan's M4' (J. Comput. Phys. 60:253, 1985; docs/REFERENCE.md).
pub fn m4_prime(u: f64) -> f64 {
    let a = u.abs();
    if a < 1.0 {
        1.0 - 2.5 * a * a + 1.5 * a * a * a
    } else if a < 2.0 {
        0.5 * (2.0 - a) * (2.0 - a) * (1.0 - a)
    } else {
        0.0
    }
}

/// M4' at the four nodes around a point at fractional offset f in [0, 1)
/// past node 0: the weights of nodes -1, 0, 1, 2, i.e. m4_prime at 1 + f,
/// f, 1 - f, 2 - f, without its branches (the outer piece 0.5 (2 - a)^2
/// (1 - a) is -f (1 - f)^2 / 2 at a = 1 + f and -f^2 (1 - f) / 2 at a = 2 - f).
/// For loops over every particle at every step (vortex-in-cell). Equal to
/// m4_prime to rounding (m4_prime rounds 1 + f and 2 - f first).
#[inline]
pub fn m4_prime_stencil(f: f64) -> [f64; 4] {
    let g = 1.0 - f;
    [
        -0.5 * f * g * g,
        1.0 - f * f * (2.5 - 1.5 * f),
        1.0 - g * g * (2.5 - 1.5 * g),
        -0.5 * f * f * g,
    ]
}

/// M6' (docs/REFERENCE.md, "Interpolation kernels").
pub fn m6_prime(u: f64) -> f64 {
    let a = u.abs();
    if a < 1.0 {
        -(a - 1.0) * (25.0 * a.powi(4) - 38.0 * a.powi(3) - 3.0 * a * a + 12.0 * a + 12.0) / 12.0
    } else if a < 2.0 {
        (a - 1.0) * (a - 2.0) * (25.0 * a.powi(3) - 114.0 * a * a + 153.0 * a - 48.0) / 24.0
    } else if a < 3.0 {
        -(a - 2.0) * (5.0 * a - 8.0) * (a - 3.0).powi(3) / 24.0
    } else {
        0.0
    }
}

/// The moment sum S_k(x) = sum_j (x - j)^k W(x - j) over the mesh j in Z.
pub fn moment_sum(kernel: Kernel, x: f64, k: i32) -> f64 {
    let reach = kernel.support().ceil() as i64 + 1;
    let base = x.floor() as i64;
    (base - reach..=base + reach)
        .map(|j| {
            let u = x - j as f64;
            u.powi(k) * kernel.weight(u)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn m4_prime_stencil_is_m4_prime_at_the_four_nodes() {
        for k in 0..=1000 {
            let f = k as f64 / 1000.0 * (1.0 - 1e-12);
            let w = m4_prime_stencil(f);
            let want = [
                m4_prime(1.0 + f),
                m4_prime(f),
                m4_prime(1.0 - f),
                m4_prime(2.0 - f),
            ];
            for (a, b) in w.iter().zip(want) {
                assert!((a - b).abs() < 2e-15, "f {f}: {a} against {b}");
            }
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        }
    }
}
