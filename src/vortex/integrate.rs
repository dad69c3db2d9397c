//! dx/dt = u(x) for a set of points (the particles, then the tracers) with
//! the schemes of [`super::schemes`]: Runge-Kutta stages from a Butcher
//! tableau, or Adams-Bashforth 2 from the stored previous velocity (started
//! by Heun, restarted whenever the particle set changes: a remeshed set has
//! no previous velocity).

use super::particles::Point;
use super::schemes::{Method, Scheme};
use crate::integrators::tableau::ButcherTableau;

/// The stage and history buffers of one scheme.
#[derive(Clone, Debug)]
pub struct Integrator {
    pub scheme: Scheme,
    stages: Vec<Vec<Point>>,
    y: Vec<Point>,
    /// u(x^{n-1}) for AB2, when valid for the current points.
    previous: Option<Vec<Point>>,
}

/// A velocity evaluation: u at the points y, written into the second slice.
pub type Velocity<'a> = dyn FnMut(&[Point], &mut [Point]) -> Result<(), String> + 'a;

impl Integrator {
    pub fn new(scheme: Scheme) -> Integrator {
        Integrator {
            scheme,
            stages: Vec::new(),
            y: Vec::new(),
            previous: None,
        }
    }

    /// Forgets AB2's history (the points changed other than by a step).
    pub fn restart(&mut self) {
        self.previous = None;
    }

    /// Whether the next step is a start-up step (AB2 without history).
    pub fn starting(&self) -> bool {
        matches!(self.scheme.method(), Method::AdamsBashforth { .. }) && self.previous.is_none()
    }

    /// One step of size dt; returns the number of velocity evaluations.
    pub fn step(
        &mut self,
        x: &mut [Point],
        dt: f64,
        u: &mut Velocity<'_>,
    ) -> Result<usize, String> {
        if self.previous.as_ref().is_some_and(|p| p.len() != x.len()) {
            self.previous = None;
        }
        match self.scheme.method() {
            Method::RungeKutta(t) => self.runge_kutta(t, x, dt, u),
            Method::AdamsBashforth { weights, start } => match self.previous.take() {
                None => {
                    let n = self.runge_kutta(start, x, dt, u)?;
                    // k_1 = u(x^n) before the step: the history of the next one.
                    self.previous = Some(self.stages[0].clone());
                    Ok(n)
                }
                Some(mut prev) => {
                    self.resize(1, x.len());
                    let now = &mut self.stages[0];
                    u(x, now)?;
                    for ((p, a), b) in x.iter_mut().zip(now.iter()).zip(&prev) {
                        p[0] += dt * (weights[0] * a[0] + weights[1] * b[0]);
                        p[1] += dt * (weights[0] * a[1] + weights[1] * b[1]);
                    }
                    prev.copy_from_slice(now);
                    self.previous = Some(prev);
                    Ok(1)
                }
            },
        }
    }

    fn resize(&mut self, stages: usize, n: usize) {
        if self.stages.len() < stages {
            self.stages.resize(stages, Vec::new());
        }
        for s in &mut self.stages {
            s.resize(n, [0.0; 2]);
        }
        self.y.resize(n, [0.0; 2]);
    }

    /// y_i = x + dt sum_j a_ij k_j, k_i = u(y_i); x += dt sum_i b_i k_i.
    fn runge_kutta(
        &mut self,
        t: &ButcherTableau,
        x: &mut [Point],
        dt: f64,
        u: &mut Velocity<'_>,
    ) -> Result<usize, String> {
        let s = t.b.len();
        self.resize(s, x.len());
        for (i, row) in t.a.iter().enumerate() {
            let (done, rest) = self.stages.split_at_mut(i);
            let k = &mut rest[0];
            if row.iter().all(|&a| a == 0.0) {
                u(x, k)?;
                continue;
            }
            self.y.copy_from_slice(x);
            for (kj, &a) in done.iter().zip(row.iter()) {
                if a != 0.0 {
                    for (y, v) in self.y.iter_mut().zip(kj) {
                        y[0] += dt * a * v[0];
                        y[1] += dt * a * v[1];
                    }
                }
            }
            u(&self.y, k)?;
        }
        for (k, &b) in self.stages.iter().zip(t.b) {
            for (p, v) in x.iter_mut().zip(k) {
                p[0] += dt * b * v[0];
                p[1] += dt * b * v[1];
            }
        }
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rigid rotation u = (-y, x): the exact solution turns by dt per step.
    fn rotation(y: &[Point], out: &mut [Point]) -> Result<(), String> {
        for (o, p) in out.iter_mut().zip(y) {
            *o = [-p[1], p[0]];
        }
        Ok(())
    }

    fn error_after(scheme: Scheme, steps: usize) -> f64 {
        let dt = 1.0 / steps as f64;
        let mut x = vec![[1.0, 0.0]];
        let mut it = Integrator::new(scheme);
        for _ in 0..steps {
            it.step(&mut x, dt, &mut rotation).expect("finite");
        }
        libm::hypot(x[0][0] - libm::cos(1.0), x[0][1] - libm::sin(1.0))
    }

    #[test]
    fn every_scheme_has_its_order_on_a_rotation() {
        for s in Scheme::ALL {
            let (e1, e2) = (error_after(s, 40), error_after(s, 80));
            let order = libm::log2(e1 / e2);
            assert!(
                (order - s.order() as f64).abs() < 0.15,
                "{}: measured order {order}",
                s.name()
            );
        }
    }

    #[test]
    fn ab2_starts_with_heun_and_restarts_when_asked() {
        let mut it = Integrator::new(Scheme::Ab2);
        let mut x = vec![[1.0, 0.0]];
        assert!(it.starting());
        assert_eq!(it.step(&mut x, 0.1, &mut rotation), Ok(2));
        assert!(!it.starting());
        assert_eq!(it.step(&mut x, 0.1, &mut rotation), Ok(1));
        it.restart();
        assert_eq!(it.step(&mut x, 0.1, &mut rotation), Ok(2));
    }
}
