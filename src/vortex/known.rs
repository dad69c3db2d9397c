//! The known answers the presets are measured against.
//!
//! - Lamb-Oseen (Oseen 1912; Lamb, "Hydrodynamics", 1932): omega = Gamma /
//!   (pi a^2) e^(-r^2/a^2), a^2 = a0^2 + 4 nu t, u_theta = Gamma / (2 pi r)
//!   (1 - e^(-r^2/a^2)) (`diffusion::Problem::LambOseen`).
//! - Two vortices Gamma1, Gamma2 at distance d turn at (Gamma1 + Gamma2) /
//!   (2 pi d^2) (Helmholtz 1858; Saffman, "Vortex Dynamics", 1992, sec.
//!   2.1): period 2 pi^2 d^2 / Gamma for a pair of Gamma each, while the
//!   cores are small against d. Equal Gaussian vortices merge once a / d
//!   exceeds about 0.22-0.24, a the core radius with a^2 = int r^2 omega /
//!   int omega (Meunier, Ehrenstein, Leweke & Rossi, Phys. Fluids 14, 2002;
//!   Le Dizes & Verga, J. Fluid Mech. 467, 2002).
//! - A pair +Gamma, -Gamma at distance d translates at Gamma / (2 pi d).
//! - Kirchhoff's ellipse (Kirchhoff 1876; Lamb sec. 159) of uniform omega
//!   and semi-axes a, b turns rigidly at omega a b / (a + b)^2, and is
//!   linearly stable for a / b < 3 (Love, Proc. London Math. Soc. 25, 1893).
//! - Krasny's sheet at delta = 0 forms a curvature singularity at t ~ 0.375
//!   (Moore 1979; Krasny, J. Fluid Mech. 167, 1986).

use super::sheet::SINGULARITY_TIME;
use crate::diffusion::Problem;
use std::f64::consts::PI;

/// The published range of the critical core-to-separation ratio for merger.
pub const MERGER_RATIO: (f64, f64) = (0.22, 0.24);

/// Kirchhoff's ellipse is linearly stable below this aspect ratio (Love 1893).
pub const KIRCHHOFF_STABLE_ASPECT: f64 = 3.0;

/// A preset's known answer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Known {
    LambOseen {
        circulation: f64,
        a0: f64,
    },
    CoRotating {
        circulation: f64,
        separation: f64,
        core: f64,
    },
    Dipole {
        circulation: f64,
        separation: f64,
    },
    Kirchhoff {
        omega: f64,
        a: f64,
        b: f64,
    },
    Sheet {
        delta: f64,
    },
    None,
}

impl Known {
    /// The rigid rotation rate, where there is one.
    pub fn rotation_rate(&self) -> Option<f64> {
        match *self {
            Known::CoRotating {
                circulation,
                separation,
                ..
            } => Some(2.0 * circulation / (2.0 * PI * separation * separation)),
            Known::Kirchhoff { omega, a, b } => Some(omega * a * b / ((a + b) * (a + b))),
            _ => None,
        }
    }

    /// 2 pi / rate: 2 pi^2 d^2 / Gamma for the co-rotating pair.
    pub fn period(&self) -> Option<f64> {
        self.rotation_rate().map(|r| 2.0 * PI / r)
    }

    /// The dipole's translation speed Gamma / (2 pi d).
    pub fn speed(&self) -> Option<f64> {
        match *self {
            Known::Dipole {
                circulation,
                separation,
            } => Some(circulation.abs() / (2.0 * PI * separation)),
            _ => None,
        }
    }

    /// The Lamb-Oseen problem of the diffusion library.
    pub fn lamb_oseen(&self) -> Option<Problem> {
        match *self {
            Known::LambOseen { circulation, a0 } => Some(Problem::LambOseen { circulation, a0 }),
            _ => None,
        }
    }

    /// The exact vorticity at x and time t (Lamb-Oseen only).
    pub fn vorticity(&self, x: [f64; 2], t: f64, nu: f64) -> Option<f64> {
        self.lamb_oseen()?.value(x, t, nu)
    }

    /// The exact velocity at x and time t (Lamb-Oseen only).
    pub fn velocity(&self, x: [f64; 2], t: f64, nu: f64) -> Option<[f64; 2]> {
        self.lamb_oseen()?.velocity(x, t, nu)
    }

    /// Moore's singularity time, for the point-vortex sheet.
    pub fn singularity_time(&self) -> Option<f64> {
        match *self {
            Known::Sheet { delta: 0.0 } => Some(SINGULARITY_TIME),
            _ => None,
        }
    }

    /// The core-to-separation ratio a / d a co-rotating pair starts at.
    pub fn core_ratio(&self) -> Option<f64> {
        match *self {
            Known::CoRotating {
                separation, core, ..
            } => Some(core / separation),
            _ => None,
        }
    }

    /// Whether the flow is expected to stay near its initial shape (a pair
    /// below the merger range, an ellipse below Love's limit).
    pub fn expected_stable(&self) -> Option<bool> {
        match *self {
            Known::CoRotating { .. } => self.core_ratio().map(|r| r < MERGER_RATIO.0),
            Known::Kirchhoff { a, b, .. } => Some(a.max(b) / a.min(b) < KIRCHHOFF_STABLE_ASPECT),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classical_answers() {
        let c = Known::CoRotating {
            circulation: 1.0,
            separation: 1.0,
            core: 0.1,
        };
        assert!((c.period().expect("pair") - 2.0 * PI * PI).abs() < 1e-12);
        assert_eq!(c.expected_stable(), Some(true));
        let k = Known::Kirchhoff {
            omega: 1.0,
            a: 2.0,
            b: 1.0,
        };
        assert!((k.rotation_rate().expect("ellipse") - 2.0 / 9.0).abs() < 1e-15);
        let d = Known::Dipole {
            circulation: 1.0,
            separation: 0.5,
        };
        assert!((d.speed().expect("dipole") - 1.0 / PI).abs() < 1e-15);
        assert_eq!(Known::Sheet { delta: 0.0 }.singularity_time(), Some(0.375));
        assert_eq!(Known::Sheet { delta: 0.1 }.singularity_time(), None);
    }
}
