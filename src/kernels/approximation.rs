//! Point and smoothed particle approximations of a function on a lattice of
//! spacing h (notes eqs. 40 and 45): weights w_k u(x_k) with w_k = h^d, and
//! u_h_eps(x) = sum_k w_k u(x_k) zeta_eps(x - x_k).

use super::{Convention, Mollifier};

/// The mollifier in use with its core and convention.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Smoothing {
    pub mollifier: Mollifier,
    pub eps: f64,
    pub convention: Convention,
}

/// Lattice particles (x_k, w_k u(x_k)) covering [-reach, reach] in 1-D.
pub fn particles_1d(u: &dyn Fn(f64) -> f64, h: f64, reach: f64) -> Vec<(f64, f64)> {
    let n = (reach / h).ceil() as i64;
    (-n..=n)
        .map(|k| (k as f64 * h, h * u(k as f64 * h)))
        .collect()
}

/// Eq. 45 at x in 1-D.
pub fn smoothed_1d(particles: &[(f64, f64)], s: Smoothing, x: f64) -> f64 {
    let cut = 8.0 * s.eps;
    particles
        .iter()
        .filter(|(xk, _)| (x - xk).abs() < cut)
        .map(|(xk, w)| w * s.mollifier.zeta_eps((x - xk).abs(), s.eps, 1, s.convention))
        .sum()
}

/// Lattice particles (x, y, h^2 u) covering [-reach, reach]^2.
pub fn particles_2d(u: &dyn Fn(f64, f64) -> f64, h: f64, reach: f64) -> Vec<(f64, f64, f64)> {
    let n = (reach / h).ceil() as i64;
    let mut out = Vec::with_capacity(((2 * n + 1) * (2 * n + 1)) as usize);
    for j in -n..=n {
        for i in -n..=n {
            let (x, y) = (i as f64 * h, j as f64 * h);
            out.push((x, y, h * h * u(x, y)));
        }
    }
    out
}

/// Eq. 45 at (x, y) in 2-D. The algebraic kernel's tail is long (r^-6): it
/// is cut at 20 eps, the Gaussians at 8 eps.
pub fn smoothed_2d(particles: &[(f64, f64, f64)], s: Smoothing, x: f64, y: f64) -> f64 {
    let cut = if s.mollifier == Mollifier::Algebraic {
        20.0
    } else {
        8.0
    } * s.eps;
    particles
        .iter()
        .filter(|(px, py, _)| (x - px).abs() < cut && (y - py).abs() < cut)
        .map(|(px, py, w)| {
            w * s
                .mollifier
                .zeta_eps(libm::hypot(x - px, y - py), s.eps, 2, s.convention)
        })
        .sum()
}

/// The L2 error of eq. 45 over [-a, a] (midpoint rule, `probes` points),
/// particles covering the window plus 8 eps.
pub fn l2_error_1d(u: &dyn Fn(f64) -> f64, s: Smoothing, h: f64, a: f64, probes: usize) -> f64 {
    let particles = particles_1d(u, h, a + 8.0 * s.eps + 2.0 * h);
    let dx = 2.0 * a / probes as f64;
    let sum: f64 = (0..probes)
        .map(|i| {
            let x = -a + (i as f64 + 0.5) * dx;
            (smoothed_1d(&particles, s, x) - u(x)).powi(2)
        })
        .sum();
    libm::sqrt(sum * dx)
}
