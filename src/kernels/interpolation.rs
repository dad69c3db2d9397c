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
