//! Four lanes of f64 or f32: the vector width the force loop is written
//! in on every target (AVX natively, simd128 in wasm, plain arrays
//! elsewhere). Every operation is the lane type's own IEEE operation, and
//! the only cross-lane operations (`sum`, `lowest`) have one fixed order,
//! so a backend is a speed-up, never a different result: the same
//! positions give the same force bits natively and in the browser
//! (docs/ARCHITECTURE.md, "Bit-identical wasm and native").
//!
//! Positions and forces are stored one atom per `[T; 4]` (x, y, z and a
//! pad), so four atoms' coordinates come in as four short loads and a
//! transpose, and their forces go back the same way.

use super::real::Real;

pub mod scalar;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub mod wasm;
#[cfg(target_arch = "x86_64")]
pub mod x86;

/// The number of lanes: shared by every target, it fixes which partners
/// share an accumulator and therefore the order of every sum.
pub const LANES: usize = 4;

/// One atom's coordinates or force (x, y, z, pad; 2-D uses x and y).
pub type Slot<T> = [T; 4];

/// Four lanes of `T`. Implementations must perform exactly the IEEE
/// operation named on each lane.
pub trait Lanes: Copy {
    type T: Real;
    fn splat(v: Self::T) -> Self;
    fn add(self, o: Self) -> Self;
    fn sub(self, o: Self) -> Self;
    fn mul(self, o: Self) -> Self;
    fn div(self, o: Self) -> Self;
    fn sqrt(self) -> Self;
    /// `self < o ? self : o` per lane (x86's minpd, wasm's pmin swapped).
    fn min(self, o: Self) -> Self;
    /// `v` where `self < bound`, +0 elsewhere (a mask, so a NaN or an
    /// infinity in a masked lane becomes +0).
    fn keep_below(self, bound: Self, v: Self) -> Self;
    /// x, y, z of the four slots `j` (z is read but unused in 2-D).
    fn gather(p: &[Slot<Self::T>], j: &[u32; LANES]) -> [Self; 3];
    /// Subtracts lane l of (fx, fy, fz) from slot j[l], lane after lane.
    fn scatter_sub(f: &mut [Slot<Self::T>], j: &[u32; LANES], d: [Self; 3]);
    /// (l0 + l2) + (l1 + l3): the one horizontal order.
    fn sum(self) -> Self::T;
    /// The smallest lane (order-free).
    fn lowest(self) -> Self::T;
    fn to_array(self) -> [Self::T; LANES];
}

/// The horizontal sum in the shared order, for backends that spill.
#[inline(always)]
pub fn sum_of<T: Real>(l: [T; LANES]) -> T {
    (l[0] + l[2]) + (l[1] + l[3])
}

/// The smallest of four, `a < b ? a : b` pairwise.
#[inline(always)]
pub fn lowest_of<T: Real>(l: [T; LANES]) -> T {
    let m = |a: T, b: T| if a < b { a } else { b };
    m(m(l[0], l[2]), m(l[1], l[3]))
}
