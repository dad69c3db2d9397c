//! Scene `roundoff`: finite-precision arithmetic (notes ch.1 sec.4.2,
//! Example 1.3, and the Verlet forms of sec.4.3). The digits of u dt lost on
//! each update; the U-curve where truncation meets round-off; Kahan's
//! compensation; and why Verlet's position form loses more than leapfrog.

mod figure;
mod sweep;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::render::Figure;
use crate::roundoff::digits::split_increment;
use crate::roundoff::example::FreeFlight;
use crate::roundoff::oscillator::Scheme;
use crate::roundoff::{BinaryFormat, Precision};
use std::collections::VecDeque;
use sweep::Sweep;

const FORMATS: &[(&str, &str)] = &[
    ("decimal", "p-digit decimal"),
    ("f64", "binary64 (double)"),
    ("f32", "binary32 (single)"),
    ("f16", "binary16 (half)"),
    ("bf16", "bfloat16"),
];

const SCHEMES: &[(&str, &str)] = &[
    ("euler", "explicit Euler"),
    ("leapfrog", "leapfrog (velocity form)"),
    ("stormer_verlet", "Verlet (position form)"),
];

const COMPENSATION: &[(&str, &str)] = &[("off", "plain sums"), ("on", "Kahan compensated sums")];

static PARAMS: [ParamSpec; 6] = [
    ParamSpec::choice("format", "number format", "decimal", FORMATS).help("The arithmetic every operation is rounded to."),
    ParamSpec::integer("digits", "digits p", "6", 1.0, 15.0)
        .help("Significant decimal digits of the decimal format (Example 1.3 uses 6), round half to even."),
    ParamSpec::number("dt", "time step dt", "0.001", 1e-6, 0.5)
        .log()
        .unit("time")
        .help("The step of the live update x + u dt (marked on the U-curve)."),
    ParamSpec::set("scheme", "schemes", "euler,leapfrog,stormer_verlet", SCHEMES)
        .help("Schemes of the U-curve, on x'' = -x from x = 1, u = 0."),
    ParamSpec::choice("compensation", "compensation", "off", COMPENSATION)
        .help("Kahan summation of the position and velocity updates (the U-curve then shows both)."),
    ParamSpec::number("t_final", "final time", "1", 0.1, 10.0)
        .log()
        .unit("time")
        .help("The time the U-curve's global error is measured at."),
];

pub const SPEC: SceneSpec = SceneSpec {
    name: "roundoff",
    title: "Round-off",
    lesson: "Digits lost in x + u dt, the U-curve where truncation meets round-off, Kahan's remedy, and Verlet's position form.",
    try_this: "",
    units: "",
    notes: "ch.1 sec.4.2-4.3",
    params: &PARAMS,
    thumbnail: (0, 2),
    speed: 1,
    settle: super::nothing_to_settle,
    build: |p| Box::new(Roundoff::new(p)),
};

/// Example 1.3's x and u, of order one.
const X0: f64 = 1.234_567_890_123;
const U: f64 = 0.876_543_210_987;
/// Updates kept for the table.
const TABLE_ROWS: usize = 8;

/// One live update, as shown in the table.
#[derive(Clone, Debug)]
pub struct Update {
    pub n: u64,
    pub before: f64,
    pub inc: f64,
    pub after: f64,
    pub kept: String,
    pub lost: String,
    pub survive: u32,
}

pub struct Roundoff {
    precision: Precision,
    dt: f64,
    kahan: bool,
    flight: Box<dyn FreeFlight>,
    steps: u64,
    updates: VecDeque<Update>,
    sweep: Sweep,
}

pub fn precision_from(p: &Params) -> Precision {
    match p.choice("format") {
        "f64" => Precision::Binary(BinaryFormat::F64),
        "f32" => Precision::Binary(BinaryFormat::F32),
        "f16" => Precision::Binary(BinaryFormat::F16),
        "bf16" => Precision::Binary(BinaryFormat::Bf16),
        _ => Precision::Decimal(p.number("digits") as u32),
    }
}

impl Roundoff {
    pub fn new(p: &Params) -> Self {
        let precision = precision_from(p);
        let dt = p.number("dt");
        let kahan = p.choice("compensation") == "on";
        let schemes: Vec<Scheme> = p
            .set("scheme")
            .iter()
            .filter_map(|n| Scheme::from_name(n))
            .collect();
        Roundoff {
            precision,
            dt,
            kahan,
            flight: precision.flight(X0, U, dt, kahan),
            steps: 0,
            updates: VecDeque::new(),
            sweep: Sweep::plan(precision, &schemes, kahan, p.number("t_final")),
        }
    }

    /// The digits of an increment that survive its addition to x, in this
    /// precision's decimal digits (rounded down for binary formats).
    fn split(&self, x: f64, inc: f64) -> (String, String, u32) {
        let p = (self.precision.digits().floor() as u32).clamp(1, 15);
        split_increment(p, x, inc)
    }
}

impl Scene for Roundoff {
    fn step(&mut self) -> Result<(), String> {
        let (before, inc, after) = self.flight.step();
        self.steps += 1;
        if !after.is_finite() {
            return Err(format!("x turned {after} in {:?}", self.precision));
        }
        let (kept, lost, survive) = self.split(before, inc);
        if self.updates.len() == TABLE_ROWS {
            self.updates.pop_front();
        }
        self.updates.push_back(Update {
            n: self.steps,
            before,
            inc,
            after,
            kept,
            lost,
            survive,
        });
        Ok(())
    }

    fn work(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> Option<f64> {
        self.sweep.work(clock, budget_ms)
    }

    fn observables(&self) -> Vec<Observable> {
        let (_, _, survive) = self.split(X0, U * self.dt);
        let x = self
            .updates
            .back()
            .map_or(self.precision.round(X0), |u| u.after);
        let exact = self.flight.exact(self.steps);
        let mut out = vec![
            Observable::legacy(
                "unit_roundoff",
                "unit round-off u",
                self.precision.unit_roundoff(),
            ),
            Observable::legacy(
                "digits_survive",
                "digits of u dt that survive in x + u dt",
                survive as f64,
            ),
            Observable::legacy("x", "x_n (Example 1.3)", x),
            Observable::legacy("x_error", "|x_n - (x_0 + n u dt)|", (x - exact).abs()),
        ];
        out.extend(
            self.sweep
                .observables()
                .into_iter()
                .map(|(n, l, v)| Observable::legacy(n, l, v)),
        );
        out
    }

    fn series(&self) -> Vec<Series> {
        let rows = self
            .updates
            .iter()
            .map(|u| vec![u.n as f64, u.before, u.inc, u.after, u.survive as f64])
            .collect();
        let example = Series {
            name: "example".into(),
            columns: ["n", "x_before", "u_dt", "x_after", "digits_survive"]
                .map(String::from)
                .to_vec(),
            rows,
        };
        let mut out = vec![example];
        out.extend(self.sweep.series());
        out
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }
}
