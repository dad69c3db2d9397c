//! The boundary locus: every z for which Pi(e^{i theta}, z) = 0 for some
//! real theta, i.e. some root of the scheme sits on the unit circle. The
//! region's boundary is part of this set; for multistep schemes the locus can
//! also run through the unstable region, which is why the region itself is
//! shaded by the root condition ([`super::region`]) and not read off the
//! curve.

use super::CharPoly;
use crate::numerics::poly::roots;
use crate::numerics::Complex;

/// One continuous branch z_j(theta) of the locus; a `None` marks a break
/// (a root that went to infinity, as for the trapezoidal rule at theta = pi).
pub type Branch = Vec<Option<(f64, Complex)>>;

/// Beyond this modulus a locus point is treated as at infinity.
const FAR: f64 = 1e6;

/// Traces the locus at `samples` equally spaced angles in [0, 2 pi] (theta =
/// pi is always a sample, so the real-axis crossing there is exact). Roots at
/// neighbouring angles are matched by least total distance, so each branch
/// is a continuous curve.
pub fn boundary_locus(cp: &CharPoly, samples: usize) -> Vec<Branch> {
    let samples = samples.max(4) & !1; // even, so that theta = pi is sampled
    let degree = cp.in_z(Complex::ONE).len() - 1;
    let mut branches: Vec<Branch> = vec![Vec::with_capacity(samples + 1); degree];
    let mut previous: Option<Vec<Complex>> = None;
    for k in 0..=samples {
        let theta = 2.0 * std::f64::consts::PI * k as f64 / samples as f64;
        let mut zs = roots(&cp.in_z(Complex::cis(theta)), previous.as_deref());
        if zs.len() != degree {
            // The degree fell: a root is at infinity. Break every branch.
            branches.iter_mut().for_each(|b| b.push(None));
            previous = None;
            continue;
        }
        if let Some(prev) = &previous {
            zs = match_nearest(prev, zs);
        }
        for (branch, z) in branches.iter_mut().zip(&zs) {
            let keep = z.is_finite() && z.abs() < FAR;
            branch.push(keep.then_some((theta, *z)));
        }
        previous = Some(zs);
    }
    branches
}

/// Reorders `next` to minimise the total distance to `prev` (degree <= 4:
/// trying every permutation is cheapest and exact).
fn match_nearest(prev: &[Complex], next: Vec<Complex>) -> Vec<Complex> {
    let n = next.len();
    if n <= 1 {
        return next;
    }
    let mut best: Option<(f64, Vec<usize>)> = None;
    let mut perm: Vec<usize> = (0..n).collect();
    permutations(&mut perm, 0, &mut |p| {
        let cost: f64 = p
            .iter()
            .enumerate()
            .map(|(i, &j)| (prev[i] - next[j]).abs())
            .sum();
        if best.as_ref().is_none_or(|(c, _)| cost < *c) {
            best = Some((cost, p.to_vec()));
        }
    });
    let order = best.map(|(_, p)| p).unwrap_or_default();
    order.into_iter().map(|j| next[j]).collect()
}

fn permutations(p: &mut [usize], k: usize, visit: &mut impl FnMut(&[usize])) {
    if k == p.len() {
        visit(p);
        return;
    }
    for i in k..p.len() {
        p.swap(k, i);
        permutations(p, k + 1, visit);
        p.swap(k, i);
    }
}

/// Distance from `z` to the nearest point of the locus polylines.
pub fn distance_to_locus(branches: &[Branch], z: Complex) -> f64 {
    let mut best = f64::INFINITY;
    for b in branches {
        for pair in b.windows(2) {
            match (pair[0], pair[1]) {
                (Some((_, a)), Some((_, c))) => best = best.min(distance_to_segment(z, a, c)),
                (Some((_, a)), None) | (None, Some((_, a))) => best = best.min((z - a).abs()),
                _ => {}
            }
        }
    }
    best
}

fn distance_to_segment(p: Complex, a: Complex, b: Complex) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_sqr();
    if len2 == 0.0 {
        return (p - a).abs();
    }
    let t = (((p - a) * ab.conj()).re / len2).clamp(0.0, 1.0);
    (p - (a + ab.scale(t))).abs()
}
