//! The stability region: the set of z for which every root of the
//! characteristic polynomial satisfies the root condition (|zeta| <= 1, and
//! simple where |zeta| = 1). For a one-step scheme this is |R(z)| <= 1.

use super::CharPoly;
use crate::numerics::poly::roots;
use crate::numerics::Complex;

/// How far above 1 a root modulus may sit and still count as on the circle:
/// a few ulps of the root solver, well below what the tests resolve.
pub const ROOT_TOLERANCE: f64 = 1e-14;

/// Largest root modulus of Pi(., z), or infinity where z is a pole (the
/// leading coefficient vanishes, so a root has gone to infinity).
pub fn max_root_modulus(cp: &CharPoly, z: Complex) -> f64 {
    let c = cp.in_zeta(z);
    if c[cp.steps()].abs() == 0.0 {
        return f64::INFINITY;
    }
    roots(&c, None)
        .into_iter()
        .map(Complex::abs)
        .fold(0.0, f64::max)
}

/// The root condition at z.
pub fn is_stable(cp: &CharPoly, z: Complex) -> bool {
    let c = cp.in_zeta(z);
    if c[cp.steps()].abs() == 0.0 {
        return false;
    }
    let rs = roots(&c, None);
    if rs.iter().any(|r| r.abs() > 1.0 + ROOT_TOLERANCE) {
        return false;
    }
    // Roots on the unit circle must be simple: a double root there grows like n.
    let on_circle: Vec<Complex> = rs.into_iter().filter(|r| r.abs() > 1.0 - 1e-9).collect();
    on_circle
        .iter()
        .enumerate()
        .all(|(i, a)| on_circle[i + 1..].iter().all(|b| (*a - *b).abs() > 1e-7))
}

/// A rectangle of the z-plane, [x0, x1] x [y0, y1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
}

/// The stable cells of an nx by ny grid over `w`, merged into horizontal runs
/// (one rectangle per run), so that a renderer fills a few hundred rectangles
/// rather than tens of thousands of pixels. Cells are classified at their
/// centres.
pub fn stable_runs(cp: &CharPoly, w: Window, nx: usize, ny: usize) -> Vec<Window> {
    let dx = (w.x1 - w.x0) / nx as f64;
    let dy = (w.y1 - w.y0) / ny as f64;
    let mut runs = Vec::new();
    for j in 0..ny {
        let y = w.y0 + (j as f64 + 0.5) * dy;
        let mut start: Option<usize> = None;
        for i in 0..=nx {
            let inside = i < nx && is_stable(cp, Complex::new(w.x0 + (i as f64 + 0.5) * dx, y));
            match (inside, start) {
                (true, None) => start = Some(i),
                (false, Some(s)) => {
                    runs.push(Window {
                        x0: w.x0 + s as f64 * dx,
                        x1: w.x0 + i as f64 * dx,
                        y0: w.y0 + j as f64 * dy,
                        y1: w.y0 + (j + 1) as f64 * dy,
                    });
                    start = None;
                }
                _ => {}
            }
        }
    }
    runs
}

/// Bisects for the point in [lo, hi] where `stable_at` switches from true
/// (at lo) to false (at hi), to 1e-13.
pub fn bisect(stable_at: impl Fn(f64) -> bool, mut lo: f64, mut hi: f64) -> f64 {
    while hi - lo > 1e-13 {
        let mid = 0.5 * (lo + hi);
        if stable_at(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}
