//! The oscillator x'' = -Omega^2 x under leapfrog / velocity Verlet (notes
//! ch.1 sec.5.1-5.2): the error vector (e_x^n, e_u^{n-1/2}) is multiplied by
//! the amplification matrix G each step.

use crate::numerics::Complex;

/// G of notes sec.5.2: [[1 - Omega^2 dt^2, dt], [-Omega^2 dt, 1]].
pub fn leapfrog_amplification_matrix(omega: f64, dt: f64) -> [[f64; 2]; 2] {
    let w2 = omega * omega;
    [[1.0 - w2 * dt * dt, dt], [-w2 * dt, 1.0]]
}

/// The two eigenvalues of G: the roots of lambda^2 - tr lambda + det = 0,
/// which is eq. 22 since det G = 1 and tr G = 2 - (Omega dt)^2.
pub fn eigenvalues(g: [[f64; 2]; 2]) -> [Complex; 2] {
    let tr = g[0][0] + g[1][1];
    let det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    let disc = Complex::real(tr * tr - 4.0 * det).sqrt();
    let half_tr = Complex::real(0.5 * tr);
    // Cancellation-free for the real pair beyond Omega dt = 2.
    let big = if tr >= 0.0 {
        half_tr + disc.scale(0.5)
    } else {
        half_tr - disc.scale(0.5)
    };
    [big, Complex::real(det) / big]
}

/// max |lambda| of G at the given Omega dt (G depends on Omega dt alone).
pub fn spectral_radius(omega_dt: f64) -> f64 {
    let [a, b] = eigenvalues(leapfrog_amplification_matrix(omega_dt, 1.0));
    a.abs().max(b.abs())
}

/// The numerical frequency w / Omega from cos(w dt) = 1 - (Omega dt)^2 / 2,
/// defined while the scheme is stable (Omega dt <= 2).
pub fn frequency_ratio(omega_dt: f64) -> Option<f64> {
    if omega_dt <= 0.0 || omega_dt > 2.0 {
        return None;
    }
    Some(libm::acos(1.0 - 0.5 * omega_dt * omega_dt) / omega_dt)
}
