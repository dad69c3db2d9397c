//! The measurements the integrators scene shows and the tests assert:
//! global error at a final time, local (one-step) error, energy error,
//! reversibility, phase-space area and work against precision.

use super::problem::Counted;
use super::scheme::{Integrator, StepError};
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

/// The reference state at time t: exact where known, otherwise classical
/// RK4 with `steps` steps (stated in the scene where it is used).
pub fn reference(p: &dyn TestProblem, t: f64, steps: u64) -> (Vec<f64>, Vec<f64>) {
    if let Some(e) = p.exact(t) {
        return e;
    }
    let mut rk4 = super::explicit::ClassicalRk4::default();
    run(p, &mut rk4, t / steps as f64, steps).expect("the reference run stays finite")
}

/// Steps of the RK4 reference for problems without an exact solution.
pub const REFERENCE_STEPS: u64 = 200_000;

/// Global error at t_final = steps * dt.
pub fn global_error(
    p: &dyn TestProblem,
    scheme: &mut dyn Integrator,
    steps: u64,
    t_final: f64,
    reference: &(Vec<f64>, Vec<f64>),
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
    let (xe, ve) = reference(p, dt, 64);
    Ok(distance(&x, &v, &xe, &ve))
}

/// The local error of the Stormer position form
/// x^{n+1} = 2x^n - x^{n-1} + dt^2 a(x^n), applied to exact x^n = x(dt) and
/// x^{n-1} = x(0) (notes sec.4.3: O(dt^4), the "fourth order" of positions).
pub fn stormer_position_local_error(p: &dyn TestProblem, dt: f64) -> f64 {
    let (x0, _) = reference(p, 0.0, 64);
    let (x1, v1) = reference(p, dt, 64);
    let (x2, _) = reference(p, 2.0 * dt, 128);
    let mut a = vec![0.0; x1.len()];
    p.acceleration(&x1, &v1, dt, &mut a);
    let err: f64 = (0..x1.len())
        .map(|i| {
            let next = 2.0 * x1[i] - x0[i] + dt * dt * a[i];
            (next - x2[i]) * (next - x2[i])
        })
        .sum();
    libm::sqrt(err)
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

/// A closed loop of initial conditions around the start, carried forward:
/// its Poincare integral sum_i (area of the loop projected on (x_i, v_i))
/// is preserved by symplectic maps (notes sec.7.2).
pub struct PhaseLoop {
    members: Vec<Box<dyn Integrator>>,
    initial: f64,
}

impl PhaseLoop {
    /// `points` members on a circle of `radius` in the (x_0, v_0) plane.
    pub fn new(
        p: &dyn TestProblem,
        make: &dyn Fn() -> Box<dyn Integrator>,
        dt: f64,
        points: usize,
        radius: f64,
    ) -> Result<Self, StepError> {
        let (x0, v0) = p.initial();
        let mut members = Vec::with_capacity(points);
        for k in 0..points {
            let phi = 2.0 * std::f64::consts::PI * k as f64 / points as f64;
            let (mut x, mut v) = (x0.clone(), v0.clone());
            x[0] += radius * libm::cos(phi);
            v[0] += radius * libm::sin(phi);
            let mut m = make();
            m.start(p, &x, &v, dt)?;
            members.push(m);
        }
        let mut l = PhaseLoop {
            members,
            initial: 0.0,
        };
        l.initial = l.area();
        Ok(l)
    }

    pub fn step(&mut self, p: &dyn TestProblem) -> Result<(), StepError> {
        self.members.iter_mut().try_for_each(|m| m.step(p))
    }

    /// The summed projected area (shoelace formula per plane), with the
    /// loop shifted to its first vertex: the area is ~radius^2 while the
    /// coordinates are ~1, and unshifted the terms would cancel to noise.
    pub fn area(&self) -> f64 {
        let n = self.members.first().map_or(0, |m| m.state().1.len());
        (0..n)
            .map(|i| {
                let origin = self
                    .members
                    .first()
                    .map_or((0.0, 0.0), |m| (m.state().1[i], m.state().2[i]));
                let pts: Vec<(f64, f64)> = self
                    .members
                    .iter()
                    .map(|m| (m.state().1[i] - origin.0, m.state().2[i] - origin.1))
                    .collect();
                let k = pts.len();
                0.5 * (0..k)
                    .map(|j| pts[j].0 * pts[(j + 1) % k].1 - pts[(j + 1) % k].0 * pts[j].1)
                    .sum::<f64>()
            })
            .sum()
    }

    /// Area now over area at the start.
    pub fn ratio(&self) -> f64 {
        self.area() / self.initial
    }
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
    reference: &(Vec<f64>, Vec<f64>),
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
