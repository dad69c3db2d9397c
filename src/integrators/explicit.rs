//! Explicit one-step schemes on the first-order form y = (x, v),
//! f(y) = (v, a): explicit Euler (notes eq. 11-12, Example 1.2), classical
//! RK4 with the 4N storage of notes sec.6.1, Williamson's 2N RK3 (Example
//! 1.4), and a Butcher-tableau stepper for start-up steps.

use super::infos;
use super::problem::{accumulate_rhs, rhs, Problem};
use super::scheme::{finite, Integrator, SchemeInfo, StepError};
use crate::stability::runge_kutta::{ButcherTableau, WILLIAMSON_RK3};

/// The first-order state every scheme here advances.
#[derive(Clone, Debug, Default)]
pub struct FirstOrder {
    pub t: f64,
    pub dt: f64,
    pub n: usize,
    pub y: Vec<f64>,
}

impl FirstOrder {
    pub fn new(x0: &[f64], v0: &[f64], dt: f64) -> Self {
        FirstOrder {
            t: 0.0,
            dt,
            n: x0.len(),
            y: [x0, v0].concat(),
        }
    }

    pub fn state(&self) -> (f64, &[f64], &[f64]) {
        let (x, v) = self.y.split_at(self.n);
        (self.t, x, v)
    }
}

/// One step of an explicit Runge-Kutta scheme given by its tableau, with
/// one register per stage (used for start-up steps, not for storage claims).
pub fn butcher_step(p: &dyn Problem, t: &ButcherTableau, s: &mut FirstOrder) {
    let len = s.y.len();
    let c: Vec<f64> = t.a.iter().map(|row| row.iter().sum()).collect();
    let mut k: Vec<Vec<f64>> = Vec::with_capacity(t.b.len());
    let mut arg = vec![0.0; len];
    for (i, row) in t.a.iter().enumerate() {
        arg.copy_from_slice(&s.y);
        for (a, kj) in row.iter().zip(&k) {
            for (g, kv) in arg.iter_mut().zip(kj) {
                *g += s.dt * a * kv;
            }
        }
        let mut ki = vec![0.0; len];
        rhs(p, &arg, s.t + c[i] * s.dt, &mut ki);
        k.push(ki);
    }
    for (b, ki) in t.b.iter().zip(&k) {
        for (y, kv) in s.y.iter_mut().zip(ki) {
            *y += s.dt * b * kv;
        }
    }
    s.t += s.dt;
}

/// x^{n+1} = x^n + dt u^n, u^{n+1} = u^n + dt a^n: registers y and f (2N).
#[derive(Default)]
pub struct ExplicitEuler {
    s: FirstOrder,
    f: Vec<f64>,
}

impl Integrator for ExplicitEuler {
    fn info(&self) -> &'static SchemeInfo {
        &infos::EXPLICIT_EULER
    }
    fn start(
        &mut self,
        _p: &dyn Problem,
        x0: &[f64],
        v0: &[f64],
        dt: f64,
    ) -> Result<(), StepError> {
        self.s = FirstOrder::new(x0, v0, dt);
        self.f = vec![0.0; self.s.y.len()];
        Ok(())
    }
    fn step(&mut self, p: &dyn Problem) -> Result<(), StepError> {
        rhs(p, &self.s.y, self.s.t, &mut self.f);
        for (y, f) in self.s.y.iter_mut().zip(&self.f) {
            *y += self.s.dt * f;
        }
        self.s.t += self.s.dt;
        finite(&self.s.y)
    }
    fn state(&self) -> (f64, &[f64], &[f64]) {
        self.s.state()
    }
}

/// Classical RK4 with the notes' 4N registers: y, the argument of f, the
/// evaluation of f, and the accumulated k1 + 2k2 + 2k3 + k4 (sec.6.1).
#[derive(Default)]
pub struct ClassicalRk4 {
    s: FirstOrder,
    arg: Vec<f64>,
    k: Vec<f64>,
    acc: Vec<f64>,
}

impl Integrator for ClassicalRk4 {
    fn info(&self) -> &'static SchemeInfo {
        &infos::RK4
    }
    fn start(
        &mut self,
        _p: &dyn Problem,
        x0: &[f64],
        v0: &[f64],
        dt: f64,
    ) -> Result<(), StepError> {
        self.s = FirstOrder::new(x0, v0, dt);
        let len = self.s.y.len();
        (self.arg, self.k, self.acc) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
        Ok(())
    }
    fn step(&mut self, p: &dyn Problem) -> Result<(), StepError> {
        let (t, dt) = (self.s.t, self.s.dt);
        // (stage time, weight in the sum, offset of the next argument)
        let stages = [
            (0.0, 1.0, 0.5),
            (0.5, 2.0, 0.5),
            (0.5, 2.0, 1.0),
            (1.0, 1.0, 0.0),
        ];
        self.arg.copy_from_slice(&self.s.y);
        self.acc.fill(0.0);
        for (c, w, next) in stages {
            rhs(p, &self.arg, t + c * dt, &mut self.k);
            for i in 0..self.k.len() {
                self.acc[i] += w * self.k[i];
                self.arg[i] = self.s.y[i] + next * dt * self.k[i];
            }
        }
        for (y, a) in self.s.y.iter_mut().zip(&self.acc) {
            *y += dt / 6.0 * a;
        }
        self.s.t += dt;
        finite(&self.s.y)
    }
    fn state(&self) -> (f64, &[f64], &[f64]) {
        self.s.state()
    }
}

/// Williamson's low-storage RK3 (notes Example 1.4): exactly two registers,
/// y and q. Per stage q <- A_i q + dt f(y), y <- y + B_i q, with f added
/// straight into q (no third register for the evaluation).
#[derive(Default)]
pub struct WilliamsonRk3 {
    s: FirstOrder,
    q: Vec<f64>,
}

/// Stage times of Williamson's RK3 (REFERENCE.md: 0, 1/3, 3/4).
const WILLIAMSON_C: [f64; 3] = [0.0, 1.0 / 3.0, 0.75];

impl Integrator for WilliamsonRk3 {
    fn info(&self) -> &'static SchemeInfo {
        &infos::WILLIAMSON_RK3
    }
    fn start(
        &mut self,
        _p: &dyn Problem,
        x0: &[f64],
        v0: &[f64],
        dt: f64,
    ) -> Result<(), StepError> {
        self.s = FirstOrder::new(x0, v0, dt);
        self.q = vec![0.0; self.s.y.len()];
        Ok(())
    }
    fn step(&mut self, p: &dyn Problem) -> Result<(), StepError> {
        let (t, dt) = (self.s.t, self.s.dt);
        for ((&a, &b), &c) in WILLIAMSON_RK3
            .a
            .iter()
            .zip(WILLIAMSON_RK3.b)
            .zip(&WILLIAMSON_C)
        {
            self.q.iter_mut().for_each(|q| *q *= a);
            accumulate_rhs(p, &self.s.y, t + c * dt, dt, &mut self.q);
            for (y, q) in self.s.y.iter_mut().zip(&self.q) {
                *y += b * q;
            }
        }
        self.s.t += dt;
        finite(&self.s.y)
    }
    fn state(&self) -> (f64, &[f64], &[f64]) {
        self.s.state()
    }
}
