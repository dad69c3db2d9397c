//! x'' = -Omega^2 x: the exact solution every order is measured against.

use super::TestProblem;
use crate::integrators::Problem;
use crate::numerics::Complex;

pub struct Oscillator {
    pub omega: f64,
}

impl Problem for Oscillator {
    fn dim(&self) -> usize {
        1
    }
    fn accumulate(&self, x: &[f64], _v: &[f64], _t: f64, scale: f64, out: &mut [f64]) {
        out[0] -= scale * self.omega * self.omega * x[0];
    }
    fn jacobian(&self, _x: &[f64], _v: &[f64], _t: f64, da_dx: &mut [f64], da_dv: &mut [f64]) {
        da_dx[0] = -self.omega * self.omega;
        da_dv[0] = 0.0;
    }
    fn energy(&self, x: &[f64], v: &[f64]) -> f64 {
        0.5 * v[0] * v[0] + 0.5 * self.omega * self.omega * x[0] * x[0]
    }
}

impl TestProblem for Oscillator {
    fn initial(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![1.0], vec![0.0])
    }
    fn exact(&self, t: f64) -> Option<(Vec<f64>, Vec<f64>)> {
        let w = self.omega;
        Some((vec![libm::cos(w * t)], vec![-w * libm::sin(w * t)]))
    }
    fn period(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.omega
    }
    fn rates(&self) -> Option<Vec<Complex>> {
        Some(vec![
            Complex::new(0.0, self.omega),
            Complex::new(0.0, -self.omega),
        ])
    }
}
