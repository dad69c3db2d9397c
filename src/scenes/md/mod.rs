//! Scene `md`: an NVE run of a 3-D Lennard-Jones state (notes ch.1 sec.7),
//! velocity Verlet with a Verlet neighbour list, thermodynamics every k
//! steps as LAMMPS prints them. The default is LAMMPS's bench/in.lj at a
//! size a page can run.

mod figure;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::choice::Switch;
use crate::integrators::verlet::VelocityVerlet;
use crate::integrators::Integrator;
use crate::md::dynamics::LjProblem;
use crate::md::lattice::{fcc, fcc_geometry, thermalise};
use crate::md::neighbours::VerletList;
use crate::md::stiffness::{self, Stiffness};
use crate::md::thermo::{thermo_of, Thermo};
use crate::md::{Cutoff, LennardJones, System};
use crate::render::Figure;

static PARAMS: [ParamSpec; 9] = [
    ParamSpec::integer("cells", "fcc cells per side", "6", 2.0, 20.0)
        .help("N = 4 cells^3 atoms (20: LAMMPS's 32,000-atom in.lj)."),
    ParamSpec::number("density", "density", "0.8442", 0.1, 1.2)
        .help("Atoms per unit volume (in.lj: 0.8442)."),
    ParamSpec::number("temperature", "initial temperature", "1.44", 0.05, 5.0)
        .help("Velocities from the seed, 3N - 3 degrees of freedom."),
    ParamSpec::number("rc", "cutoff rc", "2.5", 1.4, 5.0).help(
        "The Lennard-Jones cutoff; at most half the box (a longer one is shortened, with a note).",
    ),
    ParamSpec::choice("cutoff", "cutoff treatment", "truncated", &Cutoff::OPTIONS)
        .help("How u(r) is cut at rc."),
    ParamSpec::switch("lrc", "long-range correction", Switch::Off)
        .help("Add the tail corrections to the energy and pressure."),
    ParamSpec::number("dt", "time step dt", "0.005", 1e-4, 0.02)
        .log()
        .unit("τ")
        .help("Velocity Verlet step (in.lj: 0.005)."),
    ParamSpec::integer("thermo_every", "thermo every k steps", "10", 1.0, 1000.0)
        .help("How often a thermo line is recorded."),
    ParamSpec::integer("seed", "seed", "87287", 0.0, 1e9).help("Seed of the initial velocities."),
];

pub const SPEC: SceneSpec = SceneSpec {
    name: "md",
    title: "Lennard-Jones MD",
    lesson: "An NVE run of a Lennard-Jones solid or liquid: cutoffs, energy conservation and LAMMPS-style thermodynamics.",
    try_this: "Press Play: potential and kinetic energy trade places while the total energy per atom stays put (its own panel shows how little it moves). Then pick the plain cut and watch the total jump each time a pair crosses rc; the shifted cuts smooth it.",
    units: super::lj::UNITS_3D,
    notes: "ch.1 sec.6.2, 7",
    params: &PARAMS,
    thumbnail: (20, 0),
    speed: 1,
    settle: |p| {
        let g = fcc_geometry(p.number("cells") as usize, p.number("density"));
        super::lj::settle_cutoff(p, &g)
    },
    build: |p| Box::new(Md::new(p)),
};

pub struct Md {
    system: System,
    problem: LjProblem,
    integrator: VelocityVerlet,
    lrc: bool,
    every: u64,
    steps: u64,
    dt: f64,
    /// (step, thermo) every k steps.
    history: Vec<(u64, Thermo)>,
}

impl Md {
    pub fn new(p: &Params) -> Self {
        let mut system = fcc(p.number("cells") as usize, p.number("density"));
        thermalise(
            &mut system,
            p.number("temperature"),
            p.number("seed") as u64,
        );
        let cutoff = p.pick::<Cutoff>("cutoff");
        let rc = p.number("rc");
        let g = system.geometry();
        let problem = LjProblem::new(
            g,
            LennardJones::new(rc, cutoff),
            Box::new(VerletList::new(0.3)),
        );
        let mut integrator = VelocityVerlet::default();
        let dt = p.number("dt");
        let _ = integrator.start(&problem, &system.x, &system.v, dt);
        let mut md = Md {
            system,
            problem,
            integrator,
            lrc: p.flag("lrc"),
            every: p.number("thermo_every") as u64,
            steps: 0,
            dt,
            history: Vec::new(),
        };
        md.record();
        md
    }

    fn now(&self) -> Thermo {
        let (_, _, v) = self.integrator.state();
        let last = self.problem.last.borrow();
        let mut t = thermo_of(3, self.system.volume(), v, last.energy, last.virial);
        if self.lrc {
            let (n, rho) = (self.system.atoms(), self.system.density());
            t.potential_per_atom += self.problem.lj.energy_correction(n, rho) / n as f64;
            t.total_per_atom += self.problem.lj.energy_correction(n, rho) / n as f64;
            t.pressure += self.problem.lj.pressure_correction(rho);
        }
        t
    }

    /// Omega at the closest pair of the last force evaluation.
    fn stiffness(&self) -> Option<Stiffness> {
        let (_, x, _) = self.integrator.state();
        stiffness::of_problem(&self.problem, x)
    }

    fn record(&mut self) {
        let t = self.now();
        self.history.push((self.steps, t));
    }
}

impl Scene for Md {
    fn step(&mut self) -> Result<(), String> {
        self.integrator
            .step(&self.problem)
            .map_err(|e| e.to_string())?;
        self.steps += 1;
        if let Some(why) = self.problem.trouble() {
            return Err(why);
        }
        if self.steps.is_multiple_of(self.every) {
            self.record();
        }
        Ok(())
    }

    fn observables(&self) -> Vec<Observable> {
        let t = self.now();
        let mut out = vec![
            Observable::count("atoms", "atoms N", self.system.atoms() as f64),
            Observable::number("temperature", "temperature", t.temperature, "ε/k_B"),
            Observable::number(
                "e_pair",
                "potential energy per atom",
                t.potential_per_atom,
                "ε",
            ),
            Observable::number("ke", "kinetic energy per atom", t.kinetic_per_atom, "ε"),
            Observable::number("etotal", "total energy per atom", t.total_per_atom, "ε"),
            Observable::number("pressure", "pressure", t.pressure, "ε/σ³"),
            Observable::number(
                "drift",
                "total energy per atom since step 0",
                t.total_per_atom - self.history[0].1.total_per_atom,
                "ε",
            ),
        ];
        out.extend(super::lj::stiffness_readings(self.stiffness(), self.dt));
        out
    }

    fn links(&self) -> Vec<(String, String)> {
        super::lj::stiffness_links(self.stiffness(), self.dt)
    }

    fn series(&self) -> Vec<Series> {
        let rows = self
            .history
            .iter()
            .map(|(k, t)| {
                vec![
                    *k as f64,
                    *k as f64 * self.dt,
                    t.temperature,
                    t.potential_per_atom,
                    t.kinetic_per_atom,
                    t.total_per_atom,
                    t.pressure,
                ]
            })
            .collect();
        vec![Series::new(
            "thermo",
            &["step", "t", "temp", "e_pair", "ke", "etotal", "press"],
            rows,
        )]
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }
}
