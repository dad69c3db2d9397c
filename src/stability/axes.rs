//! Where a stability region meets the axes, recovered from the computed
//! boundary: the region's edge along a ray can only be where the boundary
//! locus meets the ray, so the locus gives the candidates and the root
//! condition, tested between candidates where it is unambiguous, says which
//! stretches are stable. (A tolerance on |zeta| alone cannot see that AB2's
//! region touches the imaginary axis only at 0: there |zeta| - 1 ~ y^4/4
//! sits at the rounding level for y up to 5e-4.)

use super::locus::Branch;
use super::region::{bisect, is_stable};
use super::CharPoly;
use crate::numerics::Complex;

/// Locus points closer than this to the ray count as on it.
const ON_RAY: f64 = 1e-12;
/// Candidates closer than this to the origin are the origin (every
/// consistent scheme's locus passes through z = 0).
const AT_ORIGIN: f64 = 1e-9;

/// How far the region reaches from the origin along t -> t * direction
/// (|direction| = 1), or `None` if it is stable up to `reach`.
pub fn extent_along(
    cp: &CharPoly,
    locus: &[Branch],
    direction: Complex,
    reach: f64,
) -> Option<f64> {
    let stable_at = |t: f64| is_stable(cp, direction.scale(t));
    let mut cuts = ray_crossings(locus, direction);
    cuts.retain(|&t| t > AT_ORIGIN && t < reach);
    cuts.push(reach);
    let mut from = 0.0;
    for (k, &cut) in cuts.iter().enumerate() {
        if !stable_at(0.5 * (from + cut)) {
            if k == 0 {
                return Some(0.0); // the region touches the ray only at the origin
            }
            let inside = 0.5 * (cuts.get(k.wrapping_sub(2)).copied().unwrap_or(0.0) + from);
            return Some(bisect(stable_at, inside, 0.5 * (from + cut)));
        }
        from = cut;
    }
    None
}

/// The parameters t > 0 at which the locus meets the ray, sorted: sampled
/// points lying on it, and sign changes of the distance across it.
fn ray_crossings(locus: &[Branch], d: Complex) -> Vec<f64> {
    // Coordinates along the ray and across it.
    let split = |z: Complex| {
        let w = z * d.conj();
        (w.re, w.im)
    };
    let mut out = Vec::new();
    for branch in locus {
        let points: Vec<(f64, f64)> = branch.iter().flatten().map(|(_, z)| split(*z)).collect();
        for (i, &(along, across)) in points.iter().enumerate() {
            if across.abs() < ON_RAY {
                out.push(along);
            }
            if let Some(&(a2, c2)) = points.get(i + 1) {
                if across.abs() >= ON_RAY && c2.abs() >= ON_RAY && across.signum() != c2.signum() {
                    out.push(along + (a2 - along) * across / (across - c2));
                }
            }
        }
    }
    out.retain(|&t| t > 0.0);
    out.sort_by(f64::total_cmp);
    out.dedup();
    out
}

/// The real-axis intercept (negative), `None` if unbounded.
pub fn real_axis_intercept(cp: &CharPoly, locus: &[Branch]) -> Option<f64> {
    extent_along(cp, locus, Complex::real(-1.0), 1e3).map(|t| 0.0 - t)
}

/// The imaginary-axis extent, `None` if the whole axis is stable.
pub fn imaginary_axis_extent(cp: &CharPoly, locus: &[Branch]) -> Option<f64> {
    extent_along(cp, locus, Complex::I, 1e3)
}
