//! The largest stable step of a scheme on a linear test problem (notes
//! sec.5): every eigenvalue lambda of the problem's first-order system must
//! have lambda dt inside the scheme's stability region, so along the ray of
//! each lambda dt may grow until lambda dt reaches the region's edge. For
//! the Verlet family, which acts on x'' = a and has no region in the z
//! plane, the oscillator's G gives Omega dt <= 2 (sec.5.1-5.2).

use crate::experiments::{reference, REFERENCE_STEPS};
use crate::integrators::Scheme;
use crate::numerics::Complex;
use crate::problems::{linearise, TestProblem};
use crate::stability::axes::extent_along;
use crate::stability::characteristic;
use crate::stability::locus::boundary_locus;
use crate::stability::region::{max_root_modulus, ROOT_TOLERANCE};

/// Samples of the boundary locus for the edge along a ray.
const LOCUS_SAMPLES: usize = 1440;
/// |z| beyond which a region counts as reaching to infinity along a ray.
const REACH: f64 = 1e3;

/// Why `scheme` at step `dt` is linearly unstable on `p`, with the step
/// limit: the eigenvalue lambda whose lambda dt lies furthest outside the
/// region, and the largest dt that would bring it inside. None if the
/// problem is not linear, or every lambda dt is inside (the blow-up then
/// has another cause).
pub fn explain_instability(scheme: Scheme, p: &dyn TestProblem, dt: f64) -> Option<String> {
    let rates: Vec<Complex> = p.rates()?.into_iter().filter(|l| l.abs() > 0.0).collect();
    let Some(cp) = characteristic(scheme) else {
        return verlet_limit(scheme, &rates, dt);
    };
    let (lambda, growth) = rates
        .iter()
        .map(|l| (*l, max_root_modulus(&cp, l.scale(dt))))
        .max_by(|a, b| a.1.total_cmp(&b.1))?;
    if growth <= 1.0 + ROOT_TOLERANCE {
        return None;
    }
    let locus = boundary_locus(&cp, LOCUS_SAMPLES);
    let edge = extent_along(&cp, &locus, lambda.scale(1.0 / lambda.abs()), REACH);
    let z = lambda.scale(dt);
    let limit = match edge {
        Some(e) if e > 0.0 => format!("dt < {:.4e} keeps it inside", e / lambda.abs()),
        _ => "no dt > 0 keeps it inside (the region only touches this ray at 0)".into(),
    };
    Some(format!(
        "z = λ dt = {:.4} {:+.4}i (λ = {:.4} {:+.4}i) is outside the stability region, |ζ| = {growth:.4} > 1 per step; {limit} (notes sec.5)",
        z.re, z.im, lambda.re, lambda.im
    ))
}

/// The problem's z = lambda dt at time t: the eigenvalues of the Jacobian
/// at its state then (exact where the problem knows it, else an RK4 run
/// at steps of at most 1e-3), times dt.
pub fn z_values(p: &dyn TestProblem, t: f64, dt: f64) -> Result<Vec<Complex>, String> {
    let steps = libm::ceil(t / 1e-3).clamp(1.0, REFERENCE_STEPS as f64) as u64;
    let (x, v) = reference(p, t, steps).map_err(|e| format!("the state at t = {t}: {e}"))?;
    let lambdas = linearise(p, &x, &v, t).eigenvalues()?;
    Ok(lambdas.into_iter().map(|l| l.scale(dt)).collect())
}

/// The Verlet family on an undamped linear problem: stable for Omega dt <= 2.
fn verlet_limit(scheme: Scheme, rates: &[Complex], dt: f64) -> Option<String> {
    let verlet = matches!(
        scheme,
        Scheme::StaggeredLeapfrog
            | Scheme::StormerVerlet
            | Scheme::VelocityVerlet
            | Scheme::PositionVerlet
            | Scheme::VelocityCorrectedVerlet
    );
    if !verlet || rates.iter().any(|l| l.re != 0.0) {
        return None;
    }
    let omega = rates.iter().map(|l| l.im.abs()).fold(0.0, f64::max);
    (omega * dt > 2.0).then(|| {
        format!(
            "Ω dt = {:.4} > 2: the eigenvalues of G leave the unit circle; dt < {:.4e} is stable (notes sec.5.2)",
            omega * dt,
            2.0 / omega
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problems::{Oscillator, StiffPair};

    #[test]
    fn euler_on_the_stiff_pair_and_verlet_on_the_oscillator_say_their_limits() {
        // The bond's fastest rate, -(2 + sqrt 2) sqrt(k) roughly, is what
        // blows explicit Euler up at dt = 0.1; its edge on the negative real
        // axis is -2, so dt < 2 / |lambda|.
        let stiff = StiffPair { stiffness: 1e4 };
        let why = explain_instability(Scheme::ExplicitEuler, &stiff, 0.1).unwrap();
        let fast = 2.0 * 100.0 + (2.0f64 * 1e4 - 1.0).sqrt();
        assert!(why.contains(&format!("dt < {:.4e}", 2.0 / fast)), "{why}");
        let osc = Oscillator { omega: 2.0 };
        let why = explain_instability(Scheme::VelocityVerlet, &osc, 1.5).unwrap();
        assert!(
            why.contains("Ω dt = 3.0000 > 2") && why.contains("dt < 1.0000e0"),
            "{why}"
        );
        assert_eq!(explain_instability(Scheme::VelocityVerlet, &osc, 0.5), None);
        assert_eq!(
            explain_instability(Scheme::ImplicitEuler, &stiff, 0.1),
            None
        );
    }
}
