//! The Lyapunov exponent from a measured separation, and what it implies
//! (notes sec.7.3): delta(t) = eps e^{lambda t}, so with D = delta^2,
//! ln D = ln D_0 + 2 lambda t over the window where D grows exponentially;
//! the horizon t = ln(delta_max / eps) / lambda, and the perturbation a
//! horizon t_max tolerates, eps ~ delta_max e^{-lambda t_max}.

use crate::numerics::fit;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fit {
    pub lambda: f64,
    /// ln D at t = 0 of the fitted line.
    pub ln_d0: f64,
    pub window: (f64, f64),
    pub points: usize,
}

impl Fit {
    /// The fitted D at time t.
    pub fn at(&self, t: f64) -> f64 {
        libm::exp(self.ln_d0 + 2.0 * self.lambda * t)
    }
}

/// Least squares of ln D against t over the window (positive D only).
pub fn fit_exponent(history: &[(f64, f64)], window: (f64, f64)) -> Option<Fit> {
    let points: Vec<(f64, f64)> = history
        .iter()
        .filter(|(t, d)| *t >= window.0 && *t <= window.1 && *d > 0.0)
        .map(|(t, d)| (*t, libm::log(*d)))
        .collect();
    if points.len() < 10 || points.last()?.0 - points[0].0 <= 0.0 {
        return None;
    }
    let (slope, intercept) = fit::line(&points);
    Some(Fit {
        lambda: 0.5 * slope,
        ln_d0: intercept,
        window,
        points: points.len(),
    })
}

/// Time the perturbation needs to align with the fastest-growing direction
/// before the growth is a clean exponential.
pub const TRANSIENT: f64 = 1.0;

/// Per atom, the squared separation at which the growth stops being
/// linearised dynamics: (0.03 sigma)^2, a thirtieth of an atom.
pub const LINEAR_LIMIT: f64 = 1e-3;

/// The window of exponential growth: from the transient to the first time
/// D reaches N * LINEAR_LIMIT (or to the end of the record); the start
/// moves back to half the end when the growth is that short.
pub fn auto_window(history: &[(f64, f64)], atoms: usize) -> Option<(f64, f64)> {
    let limit = atoms as f64 * LINEAR_LIMIT;
    let end = history
        .iter()
        .find(|(_, d)| *d >= limit)
        .or(history.last())?
        .0;
    let start = TRANSIENT.min(0.5 * end);
    (end > start).then_some((start, end))
}

/// t at which delta = sqrt(D) reaches delta_max, by the notes' estimate
/// from delta(0) = eps.
pub fn horizon(lambda: f64, delta_max: f64, eps: f64) -> f64 {
    libm::log(delta_max / eps) / lambda
}

/// The perturbation a run to t_max may have: eps ~ delta_max e^{-lambda t_max}.
pub fn tolerable_perturbation(lambda: f64, delta_max: f64, t_max: f64) -> f64 {
    delta_max * libm::exp(-lambda * t_max)
}

/// The first recorded time at which sqrt(D) reaches delta_max.
pub fn measured_horizon(history: &[(f64, f64)], delta_max: f64) -> Option<f64> {
    history
        .iter()
        .find(|(_, d)| *d >= delta_max * delta_max)
        .map(|h| h.0)
}

/// D of two uncorrelated configurations in a cubic box of edge l: each atom
/// uniformly placed relative to its twin within the minimum image,
/// E|dr|^2 = 3 l^2 / 12.
pub fn saturation(atoms: usize, edge: f64) -> f64 {
    atoms as f64 * edge * edge / 4.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_exact_exponential_gives_its_rate_and_horizon() {
        let history: Vec<(f64, f64)> = (0..200)
            .map(|k| {
                let t = k as f64 * 0.05;
                (t, 1e-20 * libm::exp(2.0 * 1.5 * t))
            })
            .collect();
        let f = fit_exponent(&history, (1.0, 8.0)).unwrap();
        assert!((f.lambda - 1.5).abs() < 1e-9);
        assert!((f.at(0.0) / 1e-20 - 1.0).abs() < 1e-6);
        assert!((horizon(1.5, 1.0, 1e-10) - 23.0259 / 1.5).abs() < 1e-3);
        assert!((tolerable_perturbation(1.5, 1.0, 10.0) - libm::exp(-15.0)).abs() < 1e-15);
        let (from, to) = auto_window(&history, 1000).unwrap();
        assert!(from == 1.0 && (to - 9.95).abs() < 1e-12, "{from} {to}");
    }
}
