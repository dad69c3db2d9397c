//! The liquid of Example 1.5: N atoms on a simple cubic lattice at a
//! density, velocities at a temperature, melted by a run of velocity
//! Verlet whose velocities are rescaled to the temperature every few steps
//! (an equilibration, not a thermostat of the measured run).

use crate::integrators::Scheme;
use crate::md::lattice::{simple_cubic, thermalise};
use crate::md::nve::Nve;
use crate::md::{Cutoff, LennardJones, System};

/// Everything that fixes the initial liquid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Liquid {
    pub atoms: usize,
    pub density: f64,
    pub temperature: f64,
    pub lj: LennardJones,
    pub seed: u64,
    /// Time of the melting run before the measurement starts.
    pub equilibrate: f64,
    pub dt: f64,
}

impl Liquid {
    /// Example 1.5 in the state the scene starts from: 10^3 atoms near the
    /// triple point (rho 0.8442, T 0.72), rc = 2.5 energy-shifted, melted
    /// for 2 time units, dt = 0.005.
    pub fn example_1_5() -> Self {
        Liquid {
            atoms: 1000,
            density: 0.8442,
            temperature: 0.72,
            lj: LennardJones::new(2.5, Cutoff::Shifted),
            seed: 1,
            equilibrate: 2.0,
            dt: 0.005,
        }
    }
}

/// Verlet list skin of every run here (LAMMPS's in.lj value).
pub const SKIN: f64 = 0.3;
/// Steps between two velocity rescalings while melting.
const RESCALE_EVERY: usize = 10;

/// The melted state, with velocities at exactly the temperature and zero
/// total momentum.
pub fn prepare(l: &Liquid) -> Result<System, String> {
    let mut s = simple_cubic(l.atoms, l.density, l.seed);
    thermalise(&mut s, l.temperature, l.seed);
    let steps = (l.equilibrate / l.dt).round() as usize;
    let mut md = Nve::<f64>::new(&s, l.lj, SKIN, Scheme::VelocityVerlet, l.dt)?;
    for k in 1..=steps {
        md.step()
            .map_err(|e| format!("melting the lattice at step {k}: {e}"))?;
        if k % RESCALE_EVERY == 0 || k == steps {
            rescale(&mut md.v, l.temperature);
        }
    }
    s.x.copy_from_slice(&md.x);
    s.v.copy_from_slice(&md.v);
    Ok(s)
}

/// Scales velocities to the temperature (3N - 3 degrees of freedom).
fn rescale(v: &mut [f64], temperature: f64) {
    let dof = (v.len() - 3) as f64;
    let now = v.iter().map(|u| u * u).sum::<f64>() / dof;
    let f = libm::sqrt(temperature / now);
    v.iter_mut().for_each(|u| *u *= f);
}
