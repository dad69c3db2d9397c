//! One run of a scheme on a test problem, measured: the global error at a
//! final time, the local (one-step) error, the energy error, the
//! reversibility, and a point of a work-precision diagram.

use crate::integrators::{Counted, Integrator, StepError};
use crate::problems::TestProblem;

/// |a - b| over the whole state (x and v), Euclidean.
pub fn distance(xa: &[f64], va: &[f64], xb: &[f64], vb: &[f64]) -> f64 {
    let sq = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| (p - q) * (p - q)).sum::<f64>();
    libm::sqrt(sq(xa, xb) + sq(va, vb))
}

/// Runs a fresh `scheme` from the problem's start for `steps` steps.
pub fn run(
    p: &dyn TestProblem,
    scheme: &mut dyn Integrator,
    dt: f64,
    steps: u64,
) -> Result<(Vec<f64>, Vec<f64>), StepError> {
    let (x0, v0) = p.initial();
    scheme.start(p, &x0, &v0, dt)?;
    for _ in 0..steps {
        scheme.step(p)?;
    }
    let (_, x, v) = scheme.state();
    Ok((x.to_vec(), v.to_vec()))
}

/// A state (x, v).
pub type State = (Vec<f64>, Vec<f64>);

/// The reference state at time t: exact where known, otherwise classical
/// RK4 with `steps` steps (stated in the scene where it is used); an error
/// if that run fails (a parameter set that drives RK4 to blow up).
pub fn reference(p: &dyn TestProblem, t: f64, steps: u64) -> Result<State, StepError> {
    if let Some(e) = p.exact(t) {
        return Ok(e);
    }
    let mut rk4 = crate::integrators::explicit::ClassicalRk4::default();
    run(p, &mut rk4, t / steps as f64, steps)
}

/// Steps of the RK4 reference for problems without an exact solution.
pub const REFERENCE_STEPS: u64 = 200_000;

/// Global error at t_final = steps * dt.
pub fn global_error(
    p: &dyn TestProblem,
    scheme: &mut dyn Integrator,
    steps: u64,
    t_final: f64,
    reference: &State,
) -> Result<f64, StepError> {
    let (x, v) = run(p, scheme, t_final / steps as f64, steps)?;
    Ok(distance(&x, &v, &reference.0, &reference.1))
}

/// The local error of one step from the exact (or reference) state at 0.
pub fn local_error(
    p: &dyn TestProblem,
    scheme: &mut dyn Integrator,
    dt: f64,
) -> Result<f64, StepError> {
    let (x, v) = run(p, scheme, dt, 1)?;
    let (xe, ve) = reference(p, dt, 64)?;
    Ok(distance(&x, &v, &xe, &ve))
}

/// The local error of the Stormer position form
/// x^{n+1} = 2x^n - x^{n-1} + dt^2 a(x^n), applied to exact x^n = x(dt) and
/// x^{n-1} = x(0) (notes sec.4.3: O(dt^4), the "fourth order" of positions).
pub fn stormer_position_local_error(p: &dyn TestProblem, dt: f64) -> Result<f64, StepError> {
    let (x0, _) = reference(p, 0.0, 64)?;
    let (x1, v1) = reference(p, dt, 64)?;
    let (x2, _) = reference(p, 2.0 * dt, 128)?;
    let mut a = vec![0.0; x1.len()];
    p.acceleration(&x1, &v1, dt, &mut a);
    let err: f64 = (0..x1.len())
        .map(|i| {
            let next = 2.0 * x1[i] - x0[i] + dt * dt * a[i];
            (next - x2[i]) * (next - x2[i])
        })
        .sum();
    Ok(libm::sqrt(err))
}

/// Relative energy error |E - E_ref(t)| / |E_0| every `every` steps, where
/// E_ref is the exact energy (for dissipative problems with a solution) or
/// E_0 (conservative ones). Stops at the first failed step.
pub fn energy_errors(
    p: &dyn TestProblem,
    scheme: &mut dyn Integrator,
    dt: f64,
    steps: u64,
    every: u64,
) -> Vec<(f64, f64)> {
    let (x0, v0) = p.initial();
    let e0 = p.energy(&x0, &v0);
    let scale = e0.abs().max(1e-300);
    let mut out = Vec::new();
    if scheme.start(p, &x0, &v0, dt).is_err() {
        return out;
    }
    for k in 1..=steps {
        if scheme.step(p).is_err() {
            break;
        }
        if k % every == 0 {
            let (t, x, v) = scheme.state();
            let want = p.exact(t).map_or(e0, |(xe, ve)| p.energy(&xe, &ve));
            out.push((t, (p.energy(x, v) - want).abs() / scale));
        }
    }
    out
}

/// Forward `steps`, velocities flipped, `steps` back: the distance from
/// (x0, -v0), as in notes sec.3's reversibility test.
pub fn reversibility(
    p: &dyn TestProblem,
    scheme: &mut dyn Integrator,
    dt: f64,
    steps: u64,
) -> Result<f64, StepError> {
    let (x0, v0) = p.initial();
    let (x, v) = run(p, scheme, dt, steps)?;
    let back: Vec<f64> = v.iter().map(|u| -u).collect();
    scheme.start(p, &x, &back, dt)?;
    for _ in 0..steps {
        scheme.step(p)?;
    }
    let (_, xr, vr) = scheme.state();
    let flipped: Vec<f64> = v0.iter().map(|u| -u).collect();
    Ok(distance(xr, vr, &x0, &flipped))
}

/// One point of a work-precision diagram.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Work {
    pub steps: u64,
    pub error: f64,
    pub forces: u64,
    pub millis: f64,
}

/// Error, force evaluations and wall time of a run to t_final in `steps`
/// steps; `clock` gives milliseconds (Instant natively, performance.now()
/// in the browser).
pub fn work_point(
    p: &dyn TestProblem,
    scheme: &mut dyn Integrator,
    steps: u64,
    t_final: f64,
    reference: &State,
    clock: &dyn Fn() -> f64,
) -> Result<Work, StepError> {
    let counted = Counted::new(p);
    let (x0, v0) = p.initial();
    let begin = clock();
    scheme.start(&counted, &x0, &v0, t_final / steps as f64)?;
    for _ in 0..steps {
        scheme.step(&counted)?;
    }
    let millis = clock() - begin;
    let (_, x, v) = scheme.state();
    Ok(Work {
        steps,
        error: distance(x, v, &reference.0, &reference.1),
        forces: counted.forces(),
        millis,
    })
}
