//! Mollifiers zeta(rho), rho = |x| / eps, and zeta_eps(x) = eps^-d zeta(rho)
//! (notes sec.2.2.1). Two normalisations of the Gaussian family are in use:
//! the notes' (2 pi)^(-d/2) e^(-rho^2/2), and pi^(-d/2) e^(-rho^2)
//! (docs/REFERENCE.md, "Mollifiers"); a scene says which one it draws.

use std::f64::consts::PI;

crate::choice_enum! {
    /// The mollifiers of notes sec.2.2.1.
    pub enum Mollifier {
        /// Order r = 2.
        Gaussian = ("gaussian", "Gaussian (r = 2)"),
        /// Order r = 4: (d + 2 - rho^2)/2 times the Gaussian (notes' table).
        HighOrderGaussian = ("high_order_gaussian", "high-order Gaussian (r = 4)"),
        /// 2 (2 - rho^2) / (pi (1 + rho^2)^4), two dimensions only, r = 3.
        Algebraic = ("algebraic", "algebraic (r = 3, 2-D only)"),
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// (2 pi)^(-d/2) e^(-rho^2/2): unit variance per dimension.
    Notes,
    /// pi^(-d/2) e^(-rho^2): variance 1/2 per dimension.
    Exponential,
}

impl Mollifier {
    pub fn order(self) -> u32 {
        match self {
            Mollifier::Gaussian => 2,
            Mollifier::HighOrderGaussian => 4,
            Mollifier::Algebraic => 3,
        }
    }

    /// zeta(rho) in d dimensions. The algebraic kernel exists for d = 2 only
    /// (it ignores the convention); elsewhere it is None.
    pub fn zeta(self, rho: f64, d: u32, c: Convention) -> Option<f64> {
        let rho2 = rho * rho;
        let gaussian = match c {
            Convention::Notes => libm::pow(2.0 * PI, -(d as f64) / 2.0) * libm::exp(-rho2 / 2.0),
            Convention::Exponential => libm::pow(PI, -(d as f64) / 2.0) * libm::exp(-rho2),
        };
        match self {
            Mollifier::Gaussian => Some(gaussian),
            Mollifier::HighOrderGaussian => Some(match c {
                Convention::Notes => 0.5 * (d as f64 + 2.0 - rho2) * gaussian,
                Convention::Exponential => (1.0 + d as f64 / 2.0 - rho2) * gaussian,
            }),
            Mollifier::Algebraic => {
                (d == 2).then(|| 2.0 * (2.0 - rho2) / (PI * (1.0 + rho2).powi(4)))
            }
        }
    }

    /// zeta_eps(x) for |x| = r.
    pub fn zeta_eps(self, r: f64, eps: f64, d: u32, c: Convention) -> f64 {
        self.zeta(r / eps, d, c).unwrap_or(0.0) / libm::pow(eps, d as f64)
    }
}
