//! The force loop over a Verlet list, in f64 or f32: for each listed pair
//! within rc, the Lennard-Jones force on both atoms (Newton's third law),
//! the energy and the virial. This is the hot loop of every MD run here,
//! so the dimension is a constant, the minimum image is branch-free, and
//! an atom's own force is summed in registers before it is stored.

use super::geometry::Geometry;
use super::pair_list::PairList;
use super::real::Real;
use super::LennardJones;

/// What one force evaluation adds up besides the forces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairSums {
    /// Potential energy (summed in f64 whatever the arithmetic: it is read,
    /// never fed back into the dynamics); NaN unless asked for.
    pub energy: f64,
    /// W = sum over pairs of r_ij . f_ij; NaN unless asked for.
    pub virial: f64,
    /// The closest pair within rc and its squared distance.
    pub closest: Option<(usize, usize, f64)>,
    /// Whether every force came out finite.
    pub finite: bool,
}

/// f = the Lennard-Jones forces on atoms at x (dim values per atom), and
/// with `sums` the energy and virial too (a tenth of the cost: a run that
/// reads them every k steps asks only then).
pub fn lj_pair_forces<T: Real>(
    g: &Geometry,
    lj: &LennardJones,
    list: &PairList,
    x: &[T],
    f: &mut [T],
    sums: bool,
) -> PairSums {
    match (g.dim, sums) {
        (2, true) => forces_in::<T, 2, true>(g, lj, list, x, f),
        (2, false) => forces_in::<T, 2, false>(g, lj, list, x, f),
        (_, true) => forces_in::<T, 3, true>(g, lj, list, x, f),
        (_, false) => forces_in::<T, 3, false>(g, lj, list, x, f),
    }
}

fn forces_in<T: Real, const D: usize, const SUMS: bool>(
    g: &Geometry,
    lj: &LennardJones,
    list: &PairList,
    x: &[T],
    f: &mut [T],
) -> PairSums {
    let (xs, _) = x.as_chunks::<D>();
    let (fs, _) = f.as_chunks_mut::<D>();
    fs.iter_mut().for_each(|fi| *fi = [T::ZERO; D]);
    let edge: [T; D] = std::array::from_fn(|k| T::of(g.edge[k]));
    let inverse: [T; D] = std::array::from_fn(|k| T::of(1.0 / g.edge[k]));
    let rc2 = T::of(lj.rc2());
    let (mut energy, mut virial) = (0.0, 0.0);
    let mut closest = (0, 0, lj.rc2());
    let (zero, one) = (T::ZERO, T::of(1.0));
    for i in 0..xs.len().min(list.atoms()) {
        let xi = xs[i];
        let mut fi = [T::ZERO; D];
        for &j in list.partners(i) {
            let j = j as usize;
            let mut d = [T::ZERO; D];
            let mut r2 = T::ZERO;
            for k in 0..D {
                let s = xi[k] - xs[j][k];
                d[k] = s - edge[k] * (s * inverse[k]).nearest();
                r2 += d[k] * d[k];
            }
            if r2.wide() < closest.2 {
                closest = (i, j, r2.wide());
            }
            // Pairs in the skin (rc <= r < rc + skin) get the force times
            // 0: a select instead of a branch taken a third of the time at
            // random, which costs more than the arithmetic it would skip.
            // Adding +-0 leaves every sum's bits as skipping would.
            let inside = if r2 < rc2 { one } else { zero };
            let (u, f_over_r) = lj.pair_in(r2);
            let (u, f_over_r) = (u * inside, f_over_r * inside);
            if SUMS {
                energy += u.wide();
                virial += (f_over_r * r2).wide();
            }
            for k in 0..D {
                let fk = f_over_r * d[k];
                fi[k] += fk;
                fs[j][k] -= fk;
            }
        }
        for k in 0..D {
            fs[i][k] += fi[k];
        }
    }
    // Infinities and NaNs survive a sum: one pass finds any.
    let total = fs.iter().flatten().fold(T::ZERO, |a, &b| a + b);
    let unread = |v: f64| if SUMS { v } else { f64::NAN };
    PairSums {
        energy: unread(energy),
        virial: unread(virial),
        closest: (closest.2 < lj.rc2()).then_some(closest),
        finite: total.is_finite(),
    }
}
