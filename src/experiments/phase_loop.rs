//! Phase-space area (notes sec.7.2): a closed loop of initial conditions
//! carried forward by a scheme; symplectic maps keep its area.

use crate::integrators::{Integrator, StepError};
use crate::problems::TestProblem;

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
