//! The spectral radii of the iteration matrices M = I - B^{-1} A on the
//! Dirichlet unit square with n unknowns per axis, h = 1/(n+1) (notes ch.2
//! sec.4.2; the exact values are the classical ones, e.g. Young, "Iterative
//! Solution of Large Linear Systems", 1971).

use std::f64::consts::PI;

/// Jacobi: rho = cos(pi h).
pub fn rho_jacobi(h: f64) -> f64 {
    libm::cos(PI * h)
}

/// Gauss-Seidel (lexicographic or red-black): rho = cos^2(pi h).
pub fn rho_gauss_seidel(h: f64) -> f64 {
    let c = libm::cos(PI * h);
    c * c
}

/// The optimal SOR parameter omega = 2 / (1 + sin(pi h)).
pub fn omega_optimal(h: f64) -> f64 {
    2.0 / (1.0 + libm::sin(PI * h))
}

/// Young's optimal omega for a Jacobi radius mu: 2 / (1 + sqrt(1 - mu^2)).
pub fn omega_optimal_for(mu: f64) -> f64 {
    2.0 / (1.0 + libm::sqrt((1.0 - mu * mu).max(0.0)))
}

/// Jacobi's largest eigenvalue below 1 on the periodic box with h = L/n:
/// the mode cos(2 pi x / L), (1 + cos(2 pi h / L)) / 2 = cos^2(pi h / L)
/// (the constant mode, eigenvalue 1, is the null space).
pub fn rho_jacobi_periodic(n: usize) -> f64 {
    let c = libm::cos(PI / n as f64);
    c * c
}

/// SOR's spectral radius at parameter omega (Young's formula with the
/// Jacobi radius mu = cos(pi h)): for omega at or above the optimum,
/// omega - 1; below it, the larger root of
/// lambda^{1/2} = (omega mu + sqrt(omega^2 mu^2 - 4 (omega - 1))) / 2.
pub fn rho_sor(h: f64, omega: f64) -> f64 {
    let mu = rho_jacobi(h);
    if omega >= omega_optimal(h) {
        return (omega - 1.0).abs();
    }
    let root = 0.5 * (omega * mu + libm::sqrt(omega * omega * mu * mu - 4.0 * (omega - 1.0)));
    root * root
}

/// The notes' Jacobi estimate rho = 1 - pi^2 / (2 n^2).
pub fn notes_rho_jacobi(n: usize) -> f64 {
    1.0 - PI * PI / (2.0 * (n * n) as f64)
}

/// The notes' Gauss-Seidel estimate rho = 1 - pi^2 / n^2.
pub fn notes_rho_gauss_seidel(n: usize) -> f64 {
    1.0 - PI * PI / (n * n) as f64
}

/// The asymptotic rate of convergence -ln rho (digits gained per sweep
/// times ln 10).
pub fn rate(rho: f64) -> f64 {
    -libm::log(rho)
}

/// The theoretical spectral radius of a relaxation's iteration matrix on
/// the Dirichlet square (None for damped Jacobi, which the notes do not
/// treat: its radius is 1 - omega (1 - cos(pi h)) all the same).
pub fn rho_of(relaxation: &super::relaxation::Relaxation, h: f64) -> Option<f64> {
    use super::relaxation::Relaxation;
    match *relaxation {
        Relaxation::Jacobi { omega: 1.0 } => Some(rho_jacobi(h)),
        Relaxation::Jacobi { .. } => None,
        Relaxation::Sor { omega, .. } => Some(rho_sor(h, omega)),
    }
}

/// The notes' estimate for Jacobi and Gauss-Seidel (None otherwise).
pub fn notes_rho_of(relaxation: &super::relaxation::Relaxation, n: usize) -> Option<f64> {
    use super::relaxation::Relaxation;
    match *relaxation {
        Relaxation::Jacobi { omega: 1.0 } => Some(notes_rho_jacobi(n)),
        Relaxation::Sor { omega: 1.0, .. } => Some(notes_rho_gauss_seidel(n)),
        _ => None,
    }
}
