//! Implicit Euler and the trapezoidal rule (notes sec.5.0.1, Example 1.2) as
//! the theta method y^{n+1} = y^n + dt [theta f(y^{n+1}) + (1 - theta) f(y^n)],
//! solved by Newton's method with the problem's Jacobian.

use super::explicit::FirstOrder;
use super::problem::{rhs, Problem};
use super::scheme::{Integrator, Scheme, StepError};
use crate::numerics::linalg::solve_in_place;

/// Newton stops when the correction is below this, relative to |y| + 1.
pub const NEWTON_TOLERANCE: f64 = 1e-12;
/// And gives up (reporting it) after this many iterations.
pub const NEWTON_MAX_ITERATIONS: u32 = 20;

/// theta of implicit Euler (notes sec.5.0.1) and of the trapezoidal rule.
pub const IMPLICIT_EULER_THETA: f64 = 1.0;
pub const TRAPEZOIDAL_THETA: f64 = 0.5;

pub struct Theta {
    theta: f64,
    scheme: Scheme,
    s: FirstOrder,
    next: Vec<f64>,
    f: Vec<f64>,
    residual: Vec<f64>,
    f_old: Vec<f64>,
    da_dx: Vec<f64>,
    da_dv: Vec<f64>,
    jac: Vec<f64>,
    iterations: u32,
}

impl Theta {
    fn new(theta: f64, scheme: Scheme) -> Self {
        Theta {
            theta,
            scheme,
            s: FirstOrder::default(),
            next: Vec::new(),
            f: Vec::new(),
            residual: Vec::new(),
            f_old: Vec::new(),
            da_dx: Vec::new(),
            da_dv: Vec::new(),
            jac: Vec::new(),
            iterations: 0,
        }
    }

    pub fn implicit_euler() -> Self {
        Theta::new(IMPLICIT_EULER_THETA, Scheme::ImplicitEuler)
    }

    pub fn trapezoidal() -> Self {
        Theta::new(TRAPEZOIDAL_THETA, Scheme::Trapezoidal)
    }

    /// I - dt theta J_f with J_f = [[0, I], [da/dx, da/dv]] (size 2n).
    fn newton_matrix(&mut self, p: &dyn Problem, t: f64) {
        let n = self.s.n;
        let m = 2 * n;
        let (x, v) = self.next.split_at(n);
        p.jacobian(x, v, t, &mut self.da_dx, &mut self.da_dv);
        let h = self.s.dt * self.theta;
        self.jac.fill(0.0);
        for i in 0..m {
            self.jac[i * m + i] = 1.0;
        }
        for i in 0..n {
            self.jac[i * m + n + i] -= h;
            for j in 0..n {
                self.jac[(n + i) * m + j] -= h * self.da_dx[i * n + j];
                self.jac[(n + i) * m + n + j] -= h * self.da_dv[i * n + j];
            }
        }
    }
}

impl Integrator for Theta {
    fn scheme(&self) -> Scheme {
        self.scheme
    }

    fn start(
        &mut self,
        _p: &dyn Problem,
        x0: &[f64],
        v0: &[f64],
        dt: f64,
    ) -> Result<(), StepError> {
        self.s = FirstOrder::new(x0, v0, dt);
        let (n, m) = (self.s.n, 2 * self.s.n);
        self.next = self.s.y.clone();
        self.f = vec![0.0; m];
        self.residual = vec![0.0; m];
        self.f_old = if self.theta < 1.0 {
            vec![0.0; m]
        } else {
            Vec::new()
        };
        self.da_dx = vec![0.0; n * n];
        self.da_dv = vec![0.0; n * n];
        self.jac = vec![0.0; m * m];
        Ok(())
    }

    fn step(&mut self, p: &dyn Problem) -> Result<(), StepError> {
        let (t, dt, theta) = (self.s.t, self.s.dt, self.theta);
        if theta < 1.0 {
            rhs(p, &self.s.y, t, &mut self.f_old);
        }
        self.next.copy_from_slice(&self.s.y);
        let mut correction = f64::INFINITY;
        for k in 1..=NEWTON_MAX_ITERATIONS {
            self.iterations = k;
            rhs(p, &self.next, t + dt, &mut self.f);
            // G(Y) = Y - y - dt [theta f(Y) + (1 - theta) f(y)]
            for i in 0..self.next.len() {
                let old = if theta < 1.0 {
                    (1.0 - theta) * self.f_old[i]
                } else {
                    0.0
                };
                self.residual[i] = self.next[i] - self.s.y[i] - dt * (theta * self.f[i] + old);
            }
            self.newton_matrix(p, t + dt);
            if !solve_in_place(&mut self.jac, &mut self.residual) {
                break;
            }
            let size = self.next.iter().fold(1.0_f64, |m, y| m.max(y.abs()));
            correction = self.residual.iter().fold(0.0_f64, |m, d| m.max(d.abs())) / size;
            for (y, d) in self.next.iter_mut().zip(&self.residual) {
                *y -= d;
            }
            if !correction.is_finite() {
                break;
            }
            if correction <= NEWTON_TOLERANCE {
                self.s.y.copy_from_slice(&self.next);
                self.s.t += dt;
                return Ok(());
            }
        }
        Err(StepError::NewtonDidNotConverge {
            iterations: self.iterations,
            correction,
        })
    }

    fn state(&self) -> (f64, &[f64], &[f64]) {
        self.s.state()
    }

    fn last_iterations(&self) -> u32 {
        self.iterations
    }
}
