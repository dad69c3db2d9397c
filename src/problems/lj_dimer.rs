//! Two Lennard-Jones atoms (reduced units, unit masses) on a line, in the
//! relative coordinate r with reduced mass 1/2: r'' = 2 F(r),
//! F = 24 (2 r^-13 - r^-7). Started at r = 2 moving inward at total energy
//! E; at high E the pair runs deep into the r^-12 wall, whose curvature
//! grows like r^-14.

use super::TestProblem;
use crate::integrators::Problem;

pub struct LjDimer {
    pub energy: f64,
}

/// The start separation.
const R0: f64 = 2.0;

fn potential(r: f64) -> f64 {
    let s6 = libm::pow(r, -6.0);
    4.0 * (s6 * s6 - s6)
}

impl Problem for LjDimer {
    fn dim(&self) -> usize {
        1
    }
    fn accumulate(&self, x: &[f64], _v: &[f64], _t: f64, scale: f64, out: &mut [f64]) {
        let inv = 1.0 / x[0];
        let s6 = libm::pow(inv, 6.0);
        out[0] += scale * 2.0 * 24.0 * (2.0 * s6 * s6 - s6) * inv;
    }
    fn jacobian(&self, x: &[f64], _v: &[f64], _t: f64, da_dx: &mut [f64], da_dv: &mut [f64]) {
        let inv = 1.0 / x[0];
        let s6 = libm::pow(inv, 6.0);
        da_dx[0] = 2.0 * 24.0 * (-26.0 * s6 * s6 + 7.0 * s6) * inv * inv;
        da_dv[0] = 0.0;
    }
    fn energy(&self, x: &[f64], v: &[f64]) -> f64 {
        0.25 * v[0] * v[0] + potential(x[0])
    }
}

impl TestProblem for LjDimer {
    fn initial(&self) -> (Vec<f64>, Vec<f64>) {
        let kinetic = (self.energy - potential(R0)).max(1e-6);
        (vec![R0], vec![-libm::sqrt(4.0 * kinetic)])
    }
    /// The time to cross from r0 to the wall and back, roughly.
    fn period(&self) -> f64 {
        let (_, v) = self.initial();
        4.0 * R0 / v[0].abs().max(0.1)
    }
    fn portrait_axes(&self) -> (&'static str, &'static str) {
        ("r", "r'")
    }
}
