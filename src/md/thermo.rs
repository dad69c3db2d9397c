//! Thermodynamic output as LAMMPS prints it: temperature with dim N - dim
//! degrees of freedom, energies per atom, and the virial pressure
//! P = (dof T + W) / (dim V), W = sum over pairs of r_ij . f_ij.

use super::System;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thermo {
    pub temperature: f64,
    pub potential_per_atom: f64,
    pub kinetic_per_atom: f64,
    pub total_per_atom: f64,
    pub pressure: f64,
}

pub fn thermo(s: &System, potential: f64, virial: f64) -> Thermo {
    thermo_of(s.dim, s.volume(), &s.v, potential, virial)
}

/// The same from the velocities alone (positions do not enter), so a
/// running integrator's state needs no copy into a `System`.
pub fn thermo_of(dim: usize, volume: f64, v: &[f64], potential: f64, virial: f64) -> Thermo {
    let (n, d) = ((v.len() / dim) as f64, dim as f64);
    let dof = d * n - d;
    let ke = 0.5 * v.iter().map(|u| u * u).sum::<f64>();
    let temperature = 2.0 * ke / dof;
    Thermo {
        temperature,
        potential_per_atom: potential / n,
        kinetic_per_atom: ke / n,
        total_per_atom: (potential + ke) / n,
        pressure: (dof * temperature + virial) / (d * volume),
    }
}
