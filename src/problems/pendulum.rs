//! theta'' = -sin theta, started at rest at amplitude theta0: near pi the
//! orbit creeps past the unstable top (the separatrix), where small phase
//! errors grow fastest.

use super::TestProblem;
use crate::integrators::Problem;

pub struct Pendulum {
    pub amplitude: f64,
}

/// The complete elliptic integral K(k) by the arithmetic-geometric mean.
fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0, libm::sqrt(1.0 - k * k));
    while (a - b).abs() > 1e-15 * a {
        (a, b) = (0.5 * (a + b), libm::sqrt(a * b));
    }
    std::f64::consts::PI / (2.0 * a)
}

impl Problem for Pendulum {
    fn dim(&self) -> usize {
        1
    }
    fn accumulate(&self, x: &[f64], _v: &[f64], _t: f64, scale: f64, out: &mut [f64]) {
        out[0] -= scale * libm::sin(x[0]);
    }
    fn jacobian(&self, x: &[f64], _v: &[f64], _t: f64, da_dx: &mut [f64], da_dv: &mut [f64]) {
        da_dx[0] = -libm::cos(x[0]);
        da_dv[0] = 0.0;
    }
    fn energy(&self, x: &[f64], v: &[f64]) -> f64 {
        0.5 * v[0] * v[0] - libm::cos(x[0])
    }
}

impl TestProblem for Pendulum {
    fn initial(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![self.amplitude], vec![0.0])
    }
    /// 4 K(sin(theta0 / 2)): it diverges as theta0 -> pi.
    fn period(&self) -> f64 {
        4.0 * elliptic_k(libm::sin(0.5 * self.amplitude))
    }
    fn portrait_axes(&self) -> (&'static str, &'static str) {
        ("θ", "θ'")
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn small_amplitude_period_is_two_pi() {
        let p = super::Pendulum { amplitude: 1e-6 };
        use super::TestProblem;
        assert!((p.period() - 2.0 * std::f64::consts::PI).abs() < 1e-9);
        // K(1/sqrt 2) = 1.854074677301372 (Abramowitz and Stegun 17.3).
        assert!(
            (super::elliptic_k(std::f64::consts::FRAC_1_SQRT_2) - 1.854074677301372).abs() < 1e-14
        );
    }
}
