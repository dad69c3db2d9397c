//! The Kepler problem x'' = -x / |x|^3 (GM = 1, semi-major axis 1, period
//! 2 pi), started at perihelion r = 1 - e: at e = 0.9 the speed there is
//! sqrt(19), and the time step that is fine at aphelion is far too long.

use super::TestProblem;
use crate::integrators::Problem;

pub struct Kepler {
    pub eccentricity: f64,
}

impl Kepler {
    /// Solves Kepler's equation M = E - e sin E for the eccentric anomaly.
    fn eccentric_anomaly(&self, mean: f64) -> f64 {
        let e = self.eccentricity;
        let mut big_e = if e > 0.8 { std::f64::consts::PI } else { mean };
        for _ in 0..60 {
            let f = big_e - e * libm::sin(big_e) - mean;
            let step = f / (1.0 - e * libm::cos(big_e));
            big_e -= step;
            if step.abs() < 1e-16 {
                break;
            }
        }
        big_e
    }
}

impl Problem for Kepler {
    fn dim(&self) -> usize {
        2
    }
    fn accumulate(&self, x: &[f64], _v: &[f64], _t: f64, scale: f64, out: &mut [f64]) {
        let r2 = x[0] * x[0] + x[1] * x[1];
        let s = scale / (r2 * libm::sqrt(r2));
        out[0] -= s * x[0];
        out[1] -= s * x[1];
    }
    fn jacobian(&self, x: &[f64], _v: &[f64], _t: f64, da_dx: &mut [f64], da_dv: &mut [f64]) {
        let r2 = x[0] * x[0] + x[1] * x[1];
        let r3 = r2 * libm::sqrt(r2);
        let r5 = r3 * r2;
        for i in 0..2 {
            for j in 0..2 {
                let delta = if i == j { 1.0 } else { 0.0 };
                da_dx[i * 2 + j] = -delta / r3 + 3.0 * x[i] * x[j] / r5;
            }
        }
        da_dv.fill(0.0);
    }
    fn energy(&self, x: &[f64], v: &[f64]) -> f64 {
        0.5 * (v[0] * v[0] + v[1] * v[1]) - 1.0 / libm::hypot(x[0], x[1])
    }
}

impl TestProblem for Kepler {
    fn initial(&self) -> (Vec<f64>, Vec<f64>) {
        let e = self.eccentricity;
        (
            vec![1.0 - e, 0.0],
            vec![0.0, libm::sqrt((1.0 + e) / (1.0 - e))],
        )
    }
    fn exact(&self, t: f64) -> Option<(Vec<f64>, Vec<f64>)> {
        let e = self.eccentricity;
        let mean = t.rem_euclid(2.0 * std::f64::consts::PI);
        let big_e = self.eccentric_anomaly(mean);
        let (s, c) = (libm::sin(big_e), libm::cos(big_e));
        let b = libm::sqrt(1.0 - e * e);
        let rate = 1.0 / (1.0 - e * c); // dE/dt with mean motion 1
        Some((vec![c - e, b * s], vec![-s * rate, b * c * rate]))
    }
    fn period(&self) -> f64 {
        2.0 * std::f64::consts::PI
    }
    fn portrait(&self, x: &[f64], _v: &[f64]) -> (f64, f64) {
        (x[0], x[1])
    }
    fn portrait_axes(&self) -> (&'static str, &'static str) {
        ("x", "y")
    }
}
