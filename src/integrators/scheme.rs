//! The Integrator trait, the schemes by name, and how a step fails.
//! What each scheme declares is in [`super::catalogue`].

use super::problem::Problem;
use std::fmt;

/// How many force evaluations a step costs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Evals {
    /// A fixed number per step (after start-up).
    Fixed(u32),
    /// One per Newton iteration, plus `extra` (the implicit schemes).
    PerNewtonIteration { extra: u32 },
    /// r-RESPA: one slow and M fast evaluations per step (M substeps).
    Respa,
}

/// A scheme of the notes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Scheme {
    ExplicitEuler,
    ImplicitEuler,
    Trapezoidal,
    Ab2,
    Ab3,
    TwoStepLeapfrog,
    StaggeredLeapfrog,
    StormerVerlet,
    VelocityVerlet,
    PositionVerlet,
    VelocityCorrectedVerlet,
    Rk2,
    Rk3,
    Rk4,
    WilliamsonRk3,
    Respa,
}

/// Why a step could not be taken.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// Newton's method did not reach the tolerance within the cap.
    NewtonDidNotConverge { iterations: u32, correction: f64 },
    /// The state turned non-finite.
    NonFinite,
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::NewtonDidNotConverge { iterations, correction } => write!(
                f,
                "Newton's method did not converge in {iterations} iterations (last correction {correction:.3e})"
            ),
            StepError::NonFinite => f.write_str("the state is no longer finite"),
        }
    }
}

pub trait Integrator {
    /// Which scheme of the catalogue this is.
    fn scheme(&self) -> Scheme;

    /// Starts at t = 0 from (x0, v0) with step dt. Multistep schemes and
    /// those that run ahead of their output do their stated start-up here.
    fn start(&mut self, p: &dyn Problem, x0: &[f64], v0: &[f64], dt: f64) -> Result<(), StepError>;

    fn step(&mut self, p: &dyn Problem) -> Result<(), StepError>;

    /// The synchronised output (t, x, v) after the last step.
    fn state(&self) -> (f64, &[f64], &[f64]);

    /// Newton iterations of the last step (implicit schemes only).
    fn last_iterations(&self) -> u32 {
        0
    }
}

/// Checks a state for NaN or infinity.
pub fn finite(x: &[f64]) -> Result<(), StepError> {
    if x.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(StepError::NonFinite)
    }
}
