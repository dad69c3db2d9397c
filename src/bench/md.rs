//! LAMMPS's bench/in.lj problem through this crate's MD: fcc 20^3 cells at
//! rho = 0.8442 (32,000 atoms), rc = 2.5 (plain cut), Verlet list with skin
//! 0.3, T = 1.44, dt = 0.005, 100 NVE steps of velocity Verlet. Prints the
//! time per atom-step and the thermo lines at steps 0 and 100.

use super::Table;
use crate::integrators::verlet::VelocityVerlet;
use crate::integrators::Integrator;
use crate::md::dynamics::{in_lj, LjProblem};
use crate::md::thermo::thermo_of;
use crate::md::System;

pub const STEPS: u64 = 100;

fn thermo_row(step: u64, s: &System, p: &LjProblem) -> Vec<String> {
    let last = p.last.borrow();
    let t = thermo_of(3, s.volume(), &s.v, last.energy, last.virial);
    vec![
        step.to_string(),
        format!("{:.7}", t.temperature),
        format!("{:.7}", t.potential_per_atom),
        format!("{:.7}", t.total_per_atom),
        format!("{:.7}", t.pressure),
        String::new(),
    ]
}

pub fn md(clock: &dyn Fn() -> f64) -> Table {
    let (s, p) = in_lj(20);
    let mut vv = VelocityVerlet::default();
    let begin = clock();
    vv.start(&p, &s.x, &s.v, 0.005)
        .expect("the lattice is not a collision");
    let mut rows = vec![thermo_row(0, &s, &p)];
    for _ in 0..STEPS {
        vv.step(&p).expect("in.lj stays finite");
    }
    let millis = clock() - begin;
    let (_, x, v) = vv.state();
    let end = System {
        x: x.to_vec(),
        v: v.to_vec(),
        ..s.clone()
    };
    let mut last = thermo_row(STEPS, &end, &p);
    let per_atom_step = millis * 1e6 / (STEPS as f64 * s.atoms() as f64);
    last[5] = format!("{per_atom_step:.1} ns/atom-step");
    rows.push(last);
    Table {
        title: format!(
            "md: LAMMPS bench/in.lj, {} atoms, {STEPS} steps (velocity Verlet, Verlet list)",
            s.atoms()
        ),
        columns: vec!["step", "temp", "e_pair", "tot_eng", "press", "time"],
        rows,
        total_ms: millis,
    }
}
