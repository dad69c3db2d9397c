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
    let (n, d) = (s.atoms() as f64, s.dim as f64);
    let dof = d * n - d;
    let ke = s.kinetic_energy();
    let temperature = 2.0 * ke / dof;
    Thermo {
        temperature,
        potential_per_atom: potential / n,
        kinetic_per_atom: ke / n,
        total_per_atom: (potential + ke) / n,
        pressure: (dof * temperature + virial) / (d * s.volume()),
    }
}
