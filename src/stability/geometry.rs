//! Per-scheme geometry that depends on nothing but the scheme, computed
//! once and kept: the boundary locus and the axis extents; the shaded
//! region for a view window, kept for the last few windows; and the
//! region's edge along a direction, kept per direction (the eigenvalues of
//! a conservative problem lie on the real and imaginary axes, so a running
//! system asks for the same few directions step after step). Moving a
//! slider rebuilds a scene, not this.

use super::axes::{extent_along, imaginary_axis_extent, real_axis_intercept};
use super::locus::{boundary_locus, Branch};
use super::region::{stable_runs, Window};
use super::{CharPoly, Scheme};
use crate::numerics::Complex;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Angles sampled along the boundary locus.
pub const LOCUS_SAMPLES: usize = 1440;
/// Cells across the region grid (each side).
pub const REGION_CELLS: usize = 280;
/// |z| beyond which a region counts as reaching to infinity along a ray.
pub const REACH: f64 = 1e3;
/// Entries a cache keeps before it starts over.
const KEEP: usize = 4096;

pub struct Geometry {
    pub locus: Vec<Branch>,
    pub real_intercept: Option<f64>,
    pub imag_extent: Option<f64>,
}

/// The geometry of scheme `s`, whose polynomial is `cp`.
pub fn of(s: Scheme, cp: &CharPoly) -> &'static Geometry {
    static CACHE: [OnceLock<Geometry>; Scheme::ALL.len()] =
        [const { OnceLock::new() }; Scheme::ALL.len()];
    CACHE[s as usize].get_or_init(|| {
        let locus = boundary_locus(cp, LOCUS_SAMPLES);
        Geometry {
            real_intercept: real_axis_intercept(cp, &locus),
            imag_extent: imaginary_axis_extent(cp, &locus),
            locus,
        }
    })
}

/// A cache from a key to a value, shared by every scene.
fn cached<K: std::hash::Hash + Eq, V: Clone>(
    cache: &'static OnceLock<Mutex<HashMap<K, V>>>,
    key: K,
    make: impl FnOnce() -> V,
) -> V {
    let mut map = cache
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    if let Some(v) = map.get(&key) {
        return v.clone();
    }
    if map.len() > KEEP {
        map.clear();
    }
    let v = make();
    map.insert(key, v.clone());
    v
}

/// The stable cells of scheme `s` (polynomial `cp`) over `w`, as merged runs.
pub fn region(s: Scheme, cp: &CharPoly, w: Window) -> Arc<Vec<Window>> {
    type Key = (Scheme, [u64; 4]);
    static CACHE: OnceLock<Mutex<HashMap<Key, Arc<Vec<Window>>>>> = OnceLock::new();
    let key = (s, [w.x0, w.x1, w.y0, w.y1].map(f64::to_bits));
    cached(&CACHE, key, || {
        Arc::new(stable_runs(cp, w, REGION_CELLS, REGION_CELLS))
    })
}

/// How far the region of `s` reaches from the origin along the ray of
/// `direction` (any nonzero z): Some(0) if it meets the ray only at the
/// origin, None if it holds the ray up to |z| = REACH.
pub fn edge(s: Scheme, cp: &CharPoly, direction: Complex) -> Option<f64> {
    type Key = (Scheme, [u64; 2]);
    static CACHE: OnceLock<Mutex<HashMap<Key, Option<f64>>>> = OnceLock::new();
    // Directions a hair apart (an eigenvalue on the imaginary axis with a
    // rounding-level real part) share one entry: the unit vector is
    // rounded to 2^-32, which puts such a point on the axis itself.
    let unit = direction.scale(1.0 / direction.abs());
    let q = |x: f64| libm::round(x * 4294967296.0) / 4294967296.0;
    let unit = Complex::new(q(unit.re), q(unit.im));
    let unit = unit.scale(1.0 / unit.abs());
    let key = (s, [unit.re, unit.im].map(f64::to_bits));
    cached(&CACHE, key, || {
        extent_along(cp, &of(s, cp).locus, unit, REACH)
    })
}

/// The z-plane window that holds every region's interesting part.
pub const HOME: Window = Window {
    x0: -4.5,
    x1: 1.5,
    y0: -3.2,
    y1: 3.2,
};

/// HOME, doubled until it holds every finite z of `points` (at most 8
/// times), so a point is never off the plot and the windows repeat, which
/// keeps the region cache warm.
pub fn window_holding(points: &[Complex]) -> Window {
    let mut w = HOME;
    let inside = |w: &Window, z: &Complex| {
        !z.re.is_finite()
            || !z.im.is_finite()
            || (z.re > w.x0 && z.re < w.x1 && z.im > w.y0 && z.im < w.y1)
    };
    for _ in 0..8 {
        if points.iter().all(|z| inside(&w, z)) {
            break;
        }
        w = Window {
            x0: w.x0 * 2.0,
            x1: w.x1 * 2.0,
            y0: w.y0 * 2.0,
            y1: w.y1 * 2.0,
        };
    }
    w
}
