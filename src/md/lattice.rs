//! Initial states: fcc (3-D) and hexagonal (2-D) lattices at a density, and
//! velocities from a seeded generator with zero total momentum scaled to a
//! temperature (dim N - dim degrees of freedom, as LAMMPS counts them).

use super::rng::SplitMix64;
use super::System;

/// An fcc lattice of cells^3 cubic cells (4 atoms each) at density rho.
pub fn fcc(cells: usize, density: f64) -> System {
    let a = libm::cbrt(4.0 / density);
    let basis = [
        [0.0, 0.0, 0.0],
        [0.5, 0.5, 0.0],
        [0.5, 0.0, 0.5],
        [0.0, 0.5, 0.5],
    ];
    let mut x = Vec::with_capacity(12 * cells * cells * cells);
    for i in 0..cells {
        for j in 0..cells {
            for k in 0..cells {
                for b in basis {
                    x.extend([
                        (i as f64 + b[0]) * a,
                        (j as f64 + b[1]) * a,
                        (k as f64 + b[2]) * a,
                    ]);
                }
            }
        }
    }
    let l = cells as f64 * a;
    System {
        dim: 3,
        edge: [l, l, l],
        v: vec![0.0; x.len()],
        x,
    }
}

/// A hexagonal (triangular) lattice of nx by ny rectangular cells of two
/// atoms each, at density rho.
pub fn hexagonal(nx: usize, ny: usize, density: f64) -> System {
    let a = libm::sqrt(2.0 / (density * libm::sqrt(3.0)));
    let b = a * libm::sqrt(3.0);
    let mut x = Vec::with_capacity(4 * nx * ny);
    for i in 0..nx {
        for j in 0..ny {
            x.extend([i as f64 * a, j as f64 * b]);
            x.extend([(i as f64 + 0.5) * a, (j as f64 + 0.5) * b]);
        }
    }
    System {
        dim: 2,
        edge: [nx as f64 * a, ny as f64 * b, 1.0],
        v: vec![0.0; x.len()],
        x,
    }
}

/// Gaussian velocities from `seed`, total momentum removed, scaled so that
/// the temperature (2 KE / (dim N - dim)) is exactly `temperature`.
pub fn thermalise(s: &mut System, temperature: f64, seed: u64) {
    let mut rng = SplitMix64(seed);
    for v in &mut s.v {
        *v = rng.normal();
    }
    let (n, d) = (s.atoms(), s.dim);
    for (k, p) in s.momentum().into_iter().enumerate() {
        let mean = p / n as f64;
        s.v.iter_mut().skip(k).step_by(d).for_each(|v| *v -= mean);
    }
    let dof = (d * n - d) as f64;
    let now = 2.0 * s.kinetic_energy() / dof;
    let scale = libm::sqrt(temperature / now);
    s.v.iter_mut().for_each(|v| *v *= scale);
}
