//! A stiff linear system: two unit masses in a soft trap (k_s = 1) joined by
//! a stiff, strongly damped bond (k_f, damping c = 2 sqrt(k_f)). The centre
//! of mass oscillates at frequency 1; the bond relaxes with rates up to
//! about 3.4 sqrt(k_f), so an explicit scheme needs dt below ~0.6/sqrt(k_f)
//! long after the fast mode has died, while implicit schemes do not care.
//! Exact by normal modes. Split for r-RESPA: the bond is fast, the trap slow.

use super::{damped_mode, damped_rates, TestProblem};
use crate::integrators::{Problem, Split};
use crate::numerics::Complex;

pub struct StiffPair {
    pub stiffness: f64,
}

impl StiffPair {
    fn damping(&self) -> f64 {
        2.0 * libm::sqrt(self.stiffness)
    }
}

impl Split for StiffPair {
    fn accumulate_fast(&self, x: &[f64], v: &[f64], _t: f64, scale: f64, out: &mut [f64]) {
        let f = self.stiffness * (x[0] - x[1]) + self.damping() * (v[0] - v[1]);
        out[0] -= scale * f;
        out[1] += scale * f;
    }
    fn accumulate_slow(&self, x: &[f64], _v: &[f64], _t: f64, scale: f64, out: &mut [f64]) {
        out[0] -= scale * x[0];
        out[1] -= scale * x[1];
    }
}

impl Problem for StiffPair {
    fn dim(&self) -> usize {
        2
    }
    fn accumulate(&self, x: &[f64], v: &[f64], t: f64, scale: f64, out: &mut [f64]) {
        self.accumulate_fast(x, v, t, scale, out);
        self.accumulate_slow(x, v, t, scale, out);
    }
    fn jacobian(&self, _x: &[f64], _v: &[f64], _t: f64, da_dx: &mut [f64], da_dv: &mut [f64]) {
        let (k, c) = (self.stiffness, self.damping());
        da_dx.copy_from_slice(&[-1.0 - k, k, k, -1.0 - k]);
        da_dv.copy_from_slice(&[-c, c, c, -c]);
    }
    fn velocity_dependent(&self) -> bool {
        true
    }
    fn energy(&self, x: &[f64], v: &[f64]) -> f64 {
        let bond = x[0] - x[1];
        0.5 * (v[0] * v[0] + v[1] * v[1] + x[0] * x[0] + x[1] * x[1] + self.stiffness * bond * bond)
    }
    fn split(&self) -> Option<&dyn Split> {
        Some(self)
    }
}

impl TestProblem for StiffPair {
    /// Centre of mass displaced by 1, bond stretched by 0.5.
    fn initial(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![1.25, 0.75], vec![0.0, 0.0])
    }
    fn exact(&self, t: f64) -> Option<(Vec<f64>, Vec<f64>)> {
        // s = (x1 + x2)/2: s'' = -s. d = (x1 - x2)/2: d'' = -(1 + 2k) d - 2c d'.
        let (s, sv) = damped_mode(1.0, 0.0, 1.0, 0.0, t);
        let (d, dv) = damped_mode(
            1.0 + 2.0 * self.stiffness,
            2.0 * self.damping(),
            0.25,
            0.0,
            t,
        );
        Some((vec![s + d, s - d], vec![sv + dv, sv - dv]))
    }
    fn period(&self) -> f64 {
        2.0 * std::f64::consts::PI
    }
    /// The centre of mass (s'' = -s) and the bond (d'' = -(1 + 2k) d - 2c d').
    fn rates(&self) -> Option<Vec<Complex>> {
        let mut r = damped_rates(1.0, 0.0);
        r.extend(damped_rates(
            1.0 + 2.0 * self.stiffness,
            2.0 * self.damping(),
        ));
        Some(r)
    }
    fn portrait_axes(&self) -> (&'static str, &'static str) {
        ("x1", "v1")
    }
}
