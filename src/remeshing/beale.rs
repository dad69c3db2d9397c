//! Beale's method (notes sec.2.3.1): keep new particle positions x_p and
//! find strengths Gamma_q such that the smoothed field they carry equals the
//! old one there, sum_q Gamma_q zeta_eps(x_p - x_q) = u~(x_p), by the
//! iteration Gamma^(n+1)_p = Gamma^n_p + V_p (u~(x_p) - sum_q Gamma^n_q
//! zeta_eps(x_p - x_q)). Expensive, ill-posed for small overlap, and it
//! does not conserve sum Gamma: the notes' reasons to prefer remeshing.

use crate::kernels::{Convention, Mollifier};

pub struct BealeResult {
    pub strengths: Vec<f64>,
    pub iterations: u32,
    /// max_p |u~(x_p) - u(x_p)| at the end.
    pub residual: f64,
    /// The residual before each iteration and at the end.
    pub history: Vec<f64>,
}

/// One-dimensional Beale iteration from old particles (x, Gamma) to new
/// positions `new_x`, each of volume `volume`.
pub fn beale_1d(
    old: &[(f64, f64)],
    new_x: &[f64],
    volume: f64,
    (mollifier, eps, convention): (Mollifier, f64, Convention),
    (tolerance, max_iterations): (f64, u32),
) -> BealeResult {
    let zeta = |r: f64| mollifier.zeta_eps(r.abs(), eps, 1, convention);
    let target: Vec<f64> = new_x
        .iter()
        .map(|&xp| old.iter().map(|&(xq, g)| g * zeta(xp - xq)).sum())
        .collect();
    let mut strengths: Vec<f64> = target.iter().map(|u| u * volume).collect();
    let mut residual = f64::INFINITY;
    let mut iterations = 0;
    let mut history = Vec::new();
    while iterations < max_iterations {
        let current: Vec<f64> = new_x
            .iter()
            .map(|&xp| {
                new_x
                    .iter()
                    .zip(&strengths)
                    .map(|(&xq, g)| g * zeta(xp - xq))
                    .sum()
            })
            .collect();
        residual = target
            .iter()
            .zip(&current)
            .map(|(t, c)| (t - c).abs())
            .fold(0.0, f64::max);
        history.push(residual);
        if residual <= tolerance {
            break;
        }
        for ((g, t), c) in strengths.iter_mut().zip(&target).zip(&current) {
            *g += volume * (t - c);
        }
        iterations += 1;
    }
    BealeResult {
        strengths,
        iterations,
        residual,
        history,
    }
}
