//! The spectral radius of an assembled operator by power iteration, and the
//! explicit step limit it implies. The operators here are self-adjoint in
//! <a, b> = sum_p a_p b_p / V_p, so each iterate's ||L x|| / ||x|| in that
//! norm is a lower bound on |lambda|max that rises to it; a Gershgorin
//! bound, where the operator has one, brackets it from above.

use super::explicit::Scheme;
use super::Laplacian;
use crate::md::rng::SplitMix64;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spectrum {
    /// The estimate of |lambda|max (a lower bound).
    pub radius: f64,
    /// Iterations done.
    pub iterations: usize,
    /// ||L x - rho x|| / (|rho| ||x||) at the end, rho the Rayleigh quotient:
    /// zero for an eigenvector.
    pub residual: f64,
    /// An upper bound on |lambda|max, if the operator gives one.
    pub bound: Option<f64>,
}

impl Spectrum {
    /// The largest dt for which `scheme` is stable with viscosity nu:
    /// nu dt |lambda|max <= the scheme's real-axis intercept.
    pub fn step_limit(&self, scheme: Scheme, nu: f64) -> f64 {
        scheme.real_axis_limit() / (nu * self.radius)
    }
}

/// Power iteration from a seeded random start, until the relative residual
/// falls below `tolerance` or after `max_iterations`.
pub fn power_iteration(
    op: &mut dyn Laplacian,
    max_iterations: usize,
    tolerance: f64,
    seed: u64,
) -> Spectrum {
    let n = op.len();
    let inv_v: Vec<f64> = op.volumes().iter().map(|v| 1.0 / v).collect();
    let norm = |a: &[f64]| -> f64 {
        libm::sqrt(a.iter().zip(&inv_v).map(|(x, w)| x * x * w).sum::<f64>())
    };
    let mut rng = SplitMix64(seed);
    let mut x: Vec<f64> = (0..n).map(|_| 2.0 * rng.uniform() - 1.0).collect();
    let mut y = vec![0.0; n];
    let mut out = Spectrum {
        radius: 0.0,
        iterations: 0,
        residual: f64::INFINITY,
        bound: op.spectral_bound(),
    };
    let s = norm(&x);
    if n == 0 || !(s.is_finite() && s > 0.0) {
        return out;
    }
    x.iter_mut().for_each(|v| *v /= s);
    while out.iterations < max_iterations {
        op.apply(&x, &mut y);
        out.iterations += 1;
        let ly = norm(&y);
        if !(ly.is_finite() && ly > 0.0) {
            out.radius = if ly.is_finite() { 0.0 } else { f64::INFINITY };
            break;
        }
        let rho: f64 = x
            .iter()
            .zip(&y)
            .zip(&inv_v)
            .map(|((a, b), w)| a * b * w)
            .sum();
        let r2: f64 = x
            .iter()
            .zip(&y)
            .zip(&inv_v)
            .map(|((a, b), w)| (b - rho * a) * (b - rho * a) * w)
            .sum();
        out.radius = ly;
        out.residual = libm::sqrt(r2) / rho.abs().max(f64::MIN_POSITIVE);
        for (a, b) in x.iter_mut().zip(&y) {
            *a = b / ly;
        }
        if out.residual <= tolerance {
            break;
        }
    }
    out
}
