//! WebAssembly simd128 backends (built when the target has simd128, see
//! .cargo/config.toml): four f64 lanes as two f64x2, four f32 lanes as one
//! f32x4. wasm's `pmin(a, b)` is `b < a ? b : a`, so `min` swaps its
//! arguments to be x86's `a < b ? a : b`.

use super::{Lanes, Slot, LANES};
use core::arch::wasm32::*;

/// Four f64 lanes: lanes 0 and 1 in the first f64x2, 2 and 3 in the second.
#[derive(Clone, Copy, Debug)]
pub struct F64x4([v128; 2]);

/// Four f32 lanes in one f32x4.
#[derive(Clone, Copy, Debug)]
pub struct F32x4(v128);

#[inline(always)]
fn both(a: F64x4, b: F64x4, f: impl Fn(v128, v128) -> v128) -> F64x4 {
    F64x4([f(a.0[0], b.0[0]), f(a.0[1], b.0[1])])
}

#[inline(always)]
fn load(p: *const f64) -> v128 {
    unsafe { v128_load(p as *const v128) }
}

impl Lanes for F64x4 {
    type T = f64;
    #[inline(always)]
    fn splat(v: f64) -> Self {
        F64x4([f64x2_splat(v); 2])
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        both(self, o, |a, b| f64x2_add(a, b))
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        both(self, o, |a, b| f64x2_sub(a, b))
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        both(self, o, |a, b| f64x2_mul(a, b))
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        both(self, o, |a, b| f64x2_div(a, b))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F64x4([f64x2_sqrt(self.0[0]), f64x2_sqrt(self.0[1])])
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        both(self, o, |a, b| f64x2_pmin(b, a))
    }
    #[inline(always)]
    fn keep_below(self, bound: Self, v: Self) -> Self {
        let m = both(self, bound, |a, b| f64x2_lt(a, b));
        both(m, v, |a, b| v128_and(a, b))
    }
    #[inline(always)]
    fn gather(p: &[Slot<f64>], j: &[u32; LANES]) -> [Self; 3] {
        let s = j.map(|j| p[j as usize].as_ptr());
        let half = |a: *const f64, b: *const f64| {
            let (xy_a, xy_b) = (load(a), load(b));
            let (zw_a, zw_b) = unsafe { (load(a.add(2)), load(b.add(2))) };
            [
                i64x2_shuffle::<0, 2>(xy_a, xy_b),
                i64x2_shuffle::<1, 3>(xy_a, xy_b),
                i64x2_shuffle::<0, 2>(zw_a, zw_b),
            ]
        };
        let (lo, hi) = (half(s[0], s[1]), half(s[2], s[3]));
        std::array::from_fn(|k| F64x4([lo[k], hi[k]]))
    }
    #[inline(always)]
    fn scatter_sub(f: &mut [Slot<f64>], j: &[u32; LANES], d: [Self; 3]) {
        let zero = f64x2_splat(0.0);
        for (l, &j) in j.iter().enumerate() {
            let h = l / 2;
            let (xy, zw) = if l % 2 == 0 {
                (
                    i64x2_shuffle::<0, 2>(d[0].0[h], d[1].0[h]),
                    i64x2_shuffle::<0, 2>(d[2].0[h], zero),
                )
            } else {
                (
                    i64x2_shuffle::<1, 3>(d[0].0[h], d[1].0[h]),
                    i64x2_shuffle::<1, 3>(d[2].0[h], zero),
                )
            };
            let q = f[j as usize].as_mut_ptr();
            unsafe {
                v128_store(q as *mut v128, f64x2_sub(load(q), xy));
                v128_store(q.add(2) as *mut v128, f64x2_sub(load(q.add(2)), zw));
            }
        }
    }
    #[inline(always)]
    fn sum(self) -> f64 {
        let s = f64x2_add(self.0[0], self.0[1]);
        f64x2_extract_lane::<0>(s) + f64x2_extract_lane::<1>(s)
    }
    #[inline(always)]
    fn lowest(self) -> f64 {
        let m = f64x2_pmin(self.0[1], self.0[0]);
        let (a, b) = (f64x2_extract_lane::<0>(m), f64x2_extract_lane::<1>(m));
        if a < b {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn to_array(self) -> [f64; LANES] {
        [
            f64x2_extract_lane::<0>(self.0[0]),
            f64x2_extract_lane::<1>(self.0[0]),
            f64x2_extract_lane::<0>(self.0[1]),
            f64x2_extract_lane::<1>(self.0[1]),
        ]
    }
}

impl Lanes for F32x4 {
    type T = f32;
    #[inline(always)]
    fn splat(v: f32) -> Self {
        F32x4(f32x4_splat(v))
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        F32x4(f32x4_add(self.0, o.0))
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        F32x4(f32x4_sub(self.0, o.0))
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        F32x4(f32x4_mul(self.0, o.0))
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        F32x4(f32x4_div(self.0, o.0))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F32x4(f32x4_sqrt(self.0))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        F32x4(f32x4_pmin(o.0, self.0))
    }
    #[inline(always)]
    fn keep_below(self, bound: Self, v: Self) -> Self {
        F32x4(v128_and(f32x4_lt(self.0, bound.0), v.0))
    }
    #[inline(always)]
    fn gather(p: &[Slot<f32>], j: &[u32; LANES]) -> [Self; 3] {
        let r = j.map(|j| unsafe { v128_load(p[j as usize].as_ptr() as *const v128) });
        let t0 = i32x4_shuffle::<0, 4, 1, 5>(r[0], r[1]); // x0 x1 y0 y1
        let t1 = i32x4_shuffle::<0, 4, 1, 5>(r[2], r[3]); // x2 x3 y2 y3
        let t2 = i32x4_shuffle::<2, 6, 3, 7>(r[0], r[1]); // z0 z1 w0 w1
        let t3 = i32x4_shuffle::<2, 6, 3, 7>(r[2], r[3]); // z2 z3 w2 w3
        [
            F32x4(i64x2_shuffle::<0, 2>(t0, t1)),
            F32x4(i64x2_shuffle::<1, 3>(t0, t1)),
            F32x4(i64x2_shuffle::<0, 2>(t2, t3)),
        ]
    }
    #[inline(always)]
    fn scatter_sub(f: &mut [Slot<f32>], j: &[u32; LANES], d: [Self; 3]) {
        let zero = f32x4_splat(0.0);
        let t0 = i32x4_shuffle::<0, 4, 1, 5>(d[0].0, d[1].0); // fx0 fy0 fx1 fy1
        let t1 = i32x4_shuffle::<0, 4, 1, 5>(d[2].0, zero); // fz0 0 fz1 0
        let t2 = i32x4_shuffle::<2, 6, 3, 7>(d[0].0, d[1].0); // fx2 fy2 fx3 fy3
        let t3 = i32x4_shuffle::<2, 6, 3, 7>(d[2].0, zero); // fz2 0 fz3 0
        let rows = [
            i64x2_shuffle::<0, 2>(t0, t1),
            i64x2_shuffle::<1, 3>(t0, t1),
            i64x2_shuffle::<0, 2>(t2, t3),
            i64x2_shuffle::<1, 3>(t2, t3),
        ];
        for (l, &j) in j.iter().enumerate() {
            let q = f[j as usize].as_mut_ptr() as *mut v128;
            unsafe { v128_store(q, f32x4_sub(v128_load(q), rows[l])) };
        }
    }
    #[inline(always)]
    fn sum(self) -> f32 {
        let s = f32x4_add(self.0, i64x2_shuffle::<1, 0>(self.0, self.0));
        f32x4_extract_lane::<0>(s) + f32x4_extract_lane::<1>(s)
    }
    #[inline(always)]
    fn lowest(self) -> f32 {
        let m = f32x4_pmin(i64x2_shuffle::<1, 0>(self.0, self.0), self.0);
        let (a, b) = (f32x4_extract_lane::<0>(m), f32x4_extract_lane::<1>(m));
        if a < b {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn to_array(self) -> [f32; LANES] {
        [
            f32x4_extract_lane::<0>(self.0),
            f32x4_extract_lane::<1>(self.0),
            f32x4_extract_lane::<2>(self.0),
            f32x4_extract_lane::<3>(self.0),
        ]
    }
}
