//! Two Lennard-Jones atoms (reduced units, unit masses) on a line, in the
//! relative coordinate r with reduced mass 1/2: r'' = 2 F(r),
//! F = 24 (2 r^-13 - r^-7). Started at r = 2 moving inward at total energy
//! E (or, for E below u(2), at rest at its outer turning point); at high E
//! the pair runs deep into the r^-12 wall, whose curvature grows like
//! r^-14.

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

/// The minimum of u, at r = 2^(1/6).
fn well() -> f64 {
    libm::pow(2.0, 1.0 / 6.0)
}

/// The r in [2^(1/6), r0] with u(r) = E (u rises monotonically there), by
/// bisection; the bottom of the well for E at or below -1.
fn outer_turning_point(energy: f64) -> f64 {
    let (mut lo, mut hi) = (well(), R0);
    if energy <= potential(lo) {
        return lo;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if potential(mid) < energy {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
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
    /// At r0 = 2 moving inward if E is above u(2); a bound pair with less
    /// energy starts at rest at its outer turning point, u(r) = E.
    fn initial(&self) -> (Vec<f64>, Vec<f64>) {
        let kinetic = self.energy - potential(R0);
        if kinetic > 0.0 {
            return (vec![R0], vec![-libm::sqrt(4.0 * kinetic)]);
        }
        (vec![outer_turning_point(self.energy)], vec![0.0])
    }
    /// The time to cross from r0 to the wall and back, roughly.
    fn period(&self) -> f64 {
        let (r, v) = self.initial();
        if v[0] == 0.0 {
            // Bound at rest: the small-oscillation period 2 pi / sqrt(2 u''),
            // u'' = 57.15 at the well's bottom.
            return 2.0 * std::f64::consts::PI / libm::sqrt(2.0 * 57.15);
        }
        4.0 * r[0] / v[0].abs().max(0.1)
    }
    fn portrait_axes(&self) -> (&'static str, &'static str) {
        ("r", "r'")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_energy_of_the_range_is_the_energy_of_the_start() {
        for e in [-0.9, -0.5, -0.0615, 0.0, 2.0, 20.0] {
            let d = LjDimer { energy: e };
            let (x, v) = d.initial();
            assert!(
                (d.energy(&x, &v) - e).abs() < 1e-12,
                "E = {e}: {}",
                d.energy(&x, &v)
            );
        }
    }
}
