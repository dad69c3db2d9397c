//! x86-64 backends: four f64 lanes in one AVX register (used only where
//! the CPU says it has AVX, detected at run time), four f32 lanes in one
//! SSE register (every x86-64 has SSE2). No FMA: a fused multiply-add
//! rounds once where the other targets round twice, which would change
//! the bits.

use super::{Lanes, Slot, LANES};
use std::arch::x86_64::*;

/// Four f64 lanes in a 256-bit AVX register. A value of this type only
/// exists inside a function compiled with AVX enabled, which is only
/// called after `is_x86_feature_detected!("avx")` (see `pair_forces`).
#[derive(Clone, Copy, Debug)]
pub struct Avx(__m256d);

/// Four f32 lanes in a 128-bit SSE register (SSE2 is x86-64's baseline).
#[derive(Clone, Copy, Debug)]
pub struct Sse(__m128);

/// True where the AVX backend may run.
pub fn has_avx() -> bool {
    is_x86_feature_detected!("avx")
}

impl Lanes for Avx {
    type T = f64;
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Avx(unsafe { _mm256_set1_pd(v) })
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Avx(unsafe { _mm256_add_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Avx(unsafe { _mm256_sub_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Avx(unsafe { _mm256_mul_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        Avx(unsafe { _mm256_div_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Avx(unsafe { _mm256_sqrt_pd(self.0) })
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Avx(unsafe { _mm256_min_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn keep_below(self, bound: Self, v: Self) -> Self {
        Avx(unsafe { _mm256_and_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(self.0, bound.0), v.0) })
    }
    #[inline(always)]
    fn gather(p: &[Slot<f64>], j: &[u32; LANES]) -> [Self; 3] {
        let s = j.map(|j| p[j as usize].as_ptr());
        unsafe {
            // [x0 y0 x2 y2], [x1 y1 x3 y3], [z0 w0 z2 w2], [z1 w1 z3 w3]
            let pair = |a: *const f64, b: *const f64| {
                _mm256_insertf128_pd::<1>(_mm256_castpd128_pd256(_mm_loadu_pd(a)), _mm_loadu_pd(b))
            };
            let (xy02, xy13) = (pair(s[0], s[2]), pair(s[1], s[3]));
            let (zw02, zw13) = (
                pair(s[0].add(2), s[2].add(2)),
                pair(s[1].add(2), s[3].add(2)),
            );
            [
                Avx(_mm256_unpacklo_pd(xy02, xy13)),
                Avx(_mm256_unpackhi_pd(xy02, xy13)),
                Avx(_mm256_unpacklo_pd(zw02, zw13)),
            ]
        }
    }
    #[inline(always)]
    fn scatter_sub(f: &mut [Slot<f64>], j: &[u32; LANES], d: [Self; 3]) {
        unsafe {
            let zero = _mm256_setzero_pd();
            let a = _mm256_unpacklo_pd(d[0].0, d[1].0); // fx0 fy0 fx2 fy2
            let b = _mm256_unpackhi_pd(d[0].0, d[1].0); // fx1 fy1 fx3 fy3
            let c = _mm256_unpacklo_pd(d[2].0, zero); // fz0 0 fz2 0
            let e = _mm256_unpackhi_pd(d[2].0, zero); // fz1 0 fz3 0
            let rows = [
                _mm256_permute2f128_pd::<0x20>(a, c),
                _mm256_permute2f128_pd::<0x20>(b, e),
                _mm256_permute2f128_pd::<0x31>(a, c),
                _mm256_permute2f128_pd::<0x31>(b, e),
            ];
            for (l, &j) in j.iter().enumerate() {
                let q = f[j as usize].as_mut_ptr();
                _mm256_storeu_pd(q, _mm256_sub_pd(_mm256_loadu_pd(q), rows[l]));
            }
        }
    }
    #[inline(always)]
    fn sum(self) -> f64 {
        unsafe {
            let s = _mm_add_pd(
                _mm256_castpd256_pd128(self.0),
                _mm256_extractf128_pd::<1>(self.0),
            );
            _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)))
        }
    }
    #[inline(always)]
    fn lowest(self) -> f64 {
        unsafe {
            let m = _mm_min_pd(
                _mm256_castpd256_pd128(self.0),
                _mm256_extractf128_pd::<1>(self.0),
            );
            _mm_cvtsd_f64(_mm_min_sd(m, _mm_unpackhi_pd(m, m)))
        }
    }
    #[inline(always)]
    fn to_array(self) -> [f64; LANES] {
        let mut out = [0.0; LANES];
        unsafe { _mm256_storeu_pd(out.as_mut_ptr(), self.0) };
        out
    }
}

impl Lanes for Sse {
    type T = f32;
    #[inline(always)]
    fn splat(v: f32) -> Self {
        Sse(unsafe { _mm_set1_ps(v) })
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Sse(unsafe { _mm_add_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Sse(unsafe { _mm_sub_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Sse(unsafe { _mm_mul_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        Sse(unsafe { _mm_div_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Sse(unsafe { _mm_sqrt_ps(self.0) })
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Sse(unsafe { _mm_min_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn keep_below(self, bound: Self, v: Self) -> Self {
        Sse(unsafe { _mm_and_ps(_mm_cmplt_ps(self.0, bound.0), v.0) })
    }
    #[inline(always)]
    fn gather(p: &[Slot<f32>], j: &[u32; LANES]) -> [Self; 3] {
        let r = j.map(|j| unsafe { _mm_loadu_ps(p[j as usize].as_ptr()) });
        unsafe {
            let t0 = _mm_unpacklo_ps(r[0], r[1]); // x0 x1 y0 y1
            let t1 = _mm_unpacklo_ps(r[2], r[3]); // x2 x3 y2 y3
            let t2 = _mm_unpackhi_ps(r[0], r[1]); // z0 z1 w0 w1
            let t3 = _mm_unpackhi_ps(r[2], r[3]); // z2 z3 w2 w3
            [
                Sse(_mm_movelh_ps(t0, t1)),
                Sse(_mm_movehl_ps(t1, t0)),
                Sse(_mm_movelh_ps(t2, t3)),
            ]
        }
    }
    #[inline(always)]
    fn scatter_sub(f: &mut [Slot<f32>], j: &[u32; LANES], d: [Self; 3]) {
        unsafe {
            let zero = _mm_setzero_ps();
            let t0 = _mm_unpacklo_ps(d[0].0, d[1].0); // fx0 fy0 fx1 fy1
            let t1 = _mm_unpacklo_ps(d[2].0, zero); // fz0 0 fz1 0
            let t2 = _mm_unpackhi_ps(d[0].0, d[1].0); // fx2 fy2 fx3 fy3
            let t3 = _mm_unpackhi_ps(d[2].0, zero); // fz2 0 fz3 0
            let rows = [
                _mm_movelh_ps(t0, t1),
                _mm_movehl_ps(t1, t0),
                _mm_movelh_ps(t2, t3),
                _mm_movehl_ps(t3, t2),
            ];
            for (l, &j) in j.iter().enumerate() {
                let q = f[j as usize].as_mut_ptr();
                _mm_storeu_ps(q, _mm_sub_ps(_mm_loadu_ps(q), rows[l]));
            }
        }
    }
    #[inline(always)]
    fn sum(self) -> f32 {
        unsafe {
            let s = _mm_add_ps(self.0, _mm_movehl_ps(self.0, self.0));
            _mm_cvtss_f32(_mm_add_ss(s, _mm_shuffle_ps::<0b01>(s, s)))
        }
    }
    #[inline(always)]
    fn lowest(self) -> f32 {
        unsafe {
            let m = _mm_min_ps(self.0, _mm_movehl_ps(self.0, self.0));
            _mm_cvtss_f32(_mm_min_ss(m, _mm_shuffle_ps::<0b01>(m, m)))
        }
    }
    #[inline(always)]
    fn to_array(self) -> [f32; LANES] {
        let mut out = [0.0; LANES];
        unsafe { _mm_storeu_ps(out.as_mut_ptr(), self.0) };
        out
    }
}
