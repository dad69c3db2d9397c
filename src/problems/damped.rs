//! x'' = -Omega^2 x - gamma x': a velocity-dependent force, under which the
//! leapfrog family is no longer time reversible (notes footnote 1).

use super::TestProblem;
use crate::integrators::Problem;
use crate::numerics::Complex;

/// The exact (x, v) of x'' + gamma x' + omega2 x = 0 from (x0, v0): the
/// characteristic roots r = -gamma/2 +- sqrt(gamma^2/4 - omega2), complex
/// when under-damped; the critical case (a double root) separately.
pub fn damped_mode(omega2: f64, gamma: f64, x0: f64, v0: f64, t: f64) -> (f64, f64) {
    let disc = Complex::real(0.25 * gamma * gamma - omega2).sqrt();
    let half = Complex::real(-0.5 * gamma);
    let (rp, rm) = (half + disc, half - disc);
    if disc.abs() <= 1e-9 * (1.0 + gamma.abs()) {
        let r = -0.5 * gamma;
        let e = libm::exp(r * t);
        let c = v0 - r * x0;
        let x = (x0 + c * t) * e;
        return (x, c * e + r * x);
    }
    let cp = (Complex::real(v0) - rm * Complex::real(x0)) / (rp - rm);
    let cm = Complex::real(x0) - cp;
    let (ep, em) = ((rp * Complex::real(t)).exp(), (rm * Complex::real(t)).exp());
    let x = cp * ep + cm * em;
    let v = cp * rp * ep + cm * rm * em;
    (x.re, v.re)
}

/// The rates r of x'' + gamma x' + omega2 x = 0, the roots of
/// r^2 + gamma r + omega2 = 0 (the same as `damped_mode` uses).
pub fn damped_rates(omega2: f64, gamma: f64) -> Vec<Complex> {
    let disc = Complex::real(0.25 * gamma * gamma - omega2).sqrt();
    vec![
        Complex::real(-0.5 * gamma) + disc,
        Complex::real(-0.5 * gamma) - disc,
    ]
}

pub struct DampedOscillator {
    pub omega: f64,
    pub gamma: f64,
}

impl Problem for DampedOscillator {
    fn dim(&self) -> usize {
        1
    }
    fn accumulate(&self, x: &[f64], v: &[f64], _t: f64, scale: f64, out: &mut [f64]) {
        out[0] -= scale * (self.omega * self.omega * x[0] + self.gamma * v[0]);
    }
    fn jacobian(&self, _x: &[f64], _v: &[f64], _t: f64, da_dx: &mut [f64], da_dv: &mut [f64]) {
        da_dx[0] = -self.omega * self.omega;
        da_dv[0] = -self.gamma;
    }
    fn velocity_dependent(&self) -> bool {
        self.gamma != 0.0
    }
    fn energy(&self, x: &[f64], v: &[f64]) -> f64 {
        0.5 * v[0] * v[0] + 0.5 * self.omega * self.omega * x[0] * x[0]
    }
}

impl TestProblem for DampedOscillator {
    fn initial(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![1.0], vec![0.0])
    }
    fn exact(&self, t: f64) -> Option<(Vec<f64>, Vec<f64>)> {
        let (x, v) = damped_mode(self.omega * self.omega, self.gamma, 1.0, 0.0, t);
        Some((vec![x], vec![v]))
    }
    fn period(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.omega
    }
    fn rates(&self) -> Option<Vec<Complex>> {
        Some(damped_rates(self.omega * self.omega, self.gamma))
    }
}
