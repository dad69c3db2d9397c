//! The force loop over a Verlet list, in f64 or f32: for each listed pair
//! within rc, the Lennard-Jones force on both atoms (Newton's third law),
//! the energy and the virial. This is the hot loop of every MD run here,
//! so the dimension is a constant, the minimum image is branch-free, and
//! an atom's own force is summed in registers before it is stored.

use super::neighbours::Geometry;
use super::pair_list::PairList;
use super::real::Real;
use super::LennardJones;

/// What one force evaluation adds up besides the forces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairSums {
    /// Potential energy (summed in f64 whatever the arithmetic: it is read,
    /// never fed back into the dynamics).
    pub energy: f64,
    /// W = sum over pairs of r_ij . f_ij.
    pub virial: f64,
    /// The closest pair within rc and its squared distance.
    pub closest: Option<(usize, usize, f64)>,
}

/// f = the Lennard-Jones forces on atoms at x (dim values per atom).
pub fn lj_pair_forces<T: Real>(
    g: &Geometry,
    lj: &LennardJones,
    list: &PairList,
    x: &[T],
    f: &mut [T],
) -> PairSums {
    match g.dim {
        2 => forces_in::<T, 2>(g, lj, list, x, f),
        _ => forces_in::<T, 3>(g, lj, list, x, f),
    }
}

fn forces_in<T: Real, const D: usize>(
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
    let mut closest = (0, 0, f64::INFINITY);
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
            if r2 >= rc2 {
                continue;
            }
            if r2.wide() < closest.2 {
                closest = (i, j, r2.wide());
            }
            let (u, f_over_r) = lj.pair_in(r2);
            energy += u.wide();
            virial += (f_over_r * r2).wide();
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
    PairSums {
        energy,
        virial,
        closest: closest.2.is_finite().then_some(closest),
    }
}
