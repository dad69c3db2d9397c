//! Per-scheme geometry that depends on nothing but the scheme: the boundary
//! locus and the axis extents, computed once per scheme and kept; and the
//! shaded region for a view window, kept for the last few windows. Moving a
//! slider rebuilds the scene, not this.

use crate::stability::axes::{imaginary_axis_extent, real_axis_intercept};
use crate::stability::locus::{boundary_locus, Branch};
use crate::stability::region::{stable_runs, Window};
use crate::stability::{CharPoly, Scheme};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Angles sampled along the boundary locus.
pub const LOCUS_SAMPLES: usize = 1440;
/// Cells across the region grid (each side).
pub const REGION_CELLS: usize = 280;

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

/// The stable cells of scheme `s` (polynomial `cp`) over `w`, as merged runs.
pub fn region(s: Scheme, cp: &CharPoly, w: Window) -> Arc<Vec<Window>> {
    type Key = (Scheme, [u64; 4]);
    static CACHE: OnceLock<Mutex<HashMap<Key, Arc<Vec<Window>>>>> = OnceLock::new();
    let key = (s, [w.x0, w.x1, w.y0, w.y1].map(f64::to_bits));
    let mut cache = CACHE
        .get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    if let Some(r) = cache.get(&key) {
        return r.clone();
    }
    if cache.len() > 64 {
        cache.clear();
    }
    let runs = Arc::new(stable_runs(cp, w, REGION_CELLS, REGION_CELLS));
    cache.insert(key, runs.clone());
    runs
}
