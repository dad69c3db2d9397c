//! Time integrators for particle methods (notes ch.1 sec.2-4, 6.1, 7.1).
//!
//! Every scheme of the notes is a small unit behind one trait,
//! [`Integrator`], and declares its order, storage and force evaluations
//! ([`SchemeInfo`]); the tests measure each declaration.

pub mod experiments;
pub mod explicit;
pub mod implicit;
pub mod infos;
pub mod multistep;
pub mod problem;
pub mod scheme;
pub mod verlet;

pub use problem::{Counted, Problem, Split};
pub use scheme::{Evals, Integrator, SchemeInfo, StepError};

/// A fresh integrator by its name (`infos::ALL`); r-RESPA takes its number
/// of fast substeps per step.
pub fn build(name: &str, respa_substeps: u32) -> Option<Box<dyn Integrator>> {
    use explicit::*;
    use implicit::Theta;
    use multistep::*;
    use verlet::*;
    Some(match name {
        "euler" => Box::new(ExplicitEuler::default()),
        "implicit_euler" => Box::new(Theta::implicit_euler()),
        "trapezoidal" => Box::new(Theta::trapezoidal()),
        "ab2" => Box::new(AdamsBashforth::ab2()),
        "ab3" => Box::new(AdamsBashforth::ab3()),
        "two_step_leapfrog" => Box::new(TwoStepLeapfrog::default()),
        "leapfrog" => Box::new(Leapfrog::default()),
        "stormer_verlet" => Box::new(StormerVerlet::default()),
        "velocity_verlet" => Box::new(VelocityVerlet::default()),
        "position_verlet" => Box::new(PositionVerlet::default()),
        "velocity_corrected_verlet" => Box::new(VelocityCorrectedVerlet::default()),
        "rk4" => Box::new(ClassicalRk4::default()),
        "williamson_rk3" => Box::new(WilliamsonRk3::default()),
        "respa" => Box::new(Respa::new(respa_substeps)),
        _ => return None,
    })
}

/// The declaration of a scheme by name.
pub fn info(name: &str) -> Option<&'static SchemeInfo> {
    infos::ALL.iter().copied().find(|i| i.name == name)
}
