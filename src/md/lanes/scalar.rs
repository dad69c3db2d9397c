//! The portable backend: four lanes as an array, one scalar operation per
//! lane. It defines what the vector backends must compute.

use super::{lowest_of, sum_of, Lanes, Slot, LANES};
use crate::md::real::Real;

#[derive(Clone, Copy, Debug)]
pub struct Array<T>(pub [T; LANES]);

impl<T: Real> Array<T> {
    #[inline(always)]
    fn map2(self, o: Self, f: impl Fn(T, T) -> T) -> Self {
        Array(std::array::from_fn(|l| f(self.0[l], o.0[l])))
    }
}

impl<T: Real> Lanes for Array<T> {
    type T = T;
    #[inline(always)]
    fn splat(v: T) -> Self {
        Array([v; LANES])
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.map2(o, |a, b| a + b)
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.map2(o, |a, b| a - b)
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.map2(o, |a, b| a * b)
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        self.map2(o, |a, b| a / b)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Array(self.0.map(|a| a.sqrt()))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        self.map2(o, |a, b| if a < b { a } else { b })
    }
    #[inline(always)]
    fn keep_below(self, bound: Self, v: Self) -> Self {
        Array(std::array::from_fn(|l| {
            if self.0[l] < bound.0[l] {
                v.0[l]
            } else {
                T::ZERO
            }
        }))
    }
    #[inline(always)]
    fn gather(p: &[Slot<T>], j: &[u32; LANES]) -> [Self; 3] {
        let s = j.map(|j| p[j as usize]);
        std::array::from_fn(|k| Array(std::array::from_fn(|l| s[l][k])))
    }
    #[inline(always)]
    fn scatter_sub(f: &mut [Slot<T>], j: &[u32; LANES], d: [Self; 3]) {
        for (l, &j) in j.iter().enumerate() {
            let slot = &mut f[j as usize];
            for k in 0..3 {
                slot[k] -= d[k].0[l];
            }
        }
    }
    #[inline(always)]
    fn sum(self) -> T {
        sum_of(self.0)
    }
    #[inline(always)]
    fn lowest(self) -> T {
        lowest_of(self.0)
    }
    #[inline(always)]
    fn to_array(self) -> [T; LANES] {
        self.0
    }
}
