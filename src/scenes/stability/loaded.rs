//! A real problem's z = lambda dt as points on the stability scene's plane
//! (notes ch.1 sec.5.0.1): the eigenvalues of the Jacobian of one of the
//! integrators scene's problems at its state at time t, so the model
//! problem's plane and a running system's are one view.

use crate::choice_enum;
use crate::experiments::limits::z_values;
use crate::numerics::Complex;
use crate::render::{Item, Rgba};
use crate::scenes::integrators::{problem_from, problem_inactive, ProblemChoice};
use crate::scenes::{Observable, ParamSpec, Params, Reading};
use crate::stability::overlay::Overlay;
use crate::stability::Scheme;

choice_enum! {
    /// Where the points on the plane come from.
    pub enum Points {
        Model = ("model", "the model problem's z = αδt only"),
        Problem = ("problem", "also a problem's z = λδt"),
    }
}

pub const POINTS: ParamSpec = ParamSpec::choice("points", "points", "model", &Points::OPTIONS)
    .help("Add a real problem's z = λδt: the eigenvalues of its Jacobian at time t, times δt.");

pub const AT_T: ParamSpec = ParamSpec::number("at_t", "problem state at time t", "0", 0.0, 200.0)
    .unit("time")
    .help(
        "The problem's state (exact where known, else a fine RK4 run) at which it is linearised.",
    );

/// The loaded points: which problem, when, and its z values (or why none).
pub struct Loaded {
    pub problem: ProblemChoice,
    pub t: f64,
    pub zs: Result<Vec<Complex>, String>,
}

impl Loaded {
    /// The problem's points at dt, if the parameters ask for them.
    pub fn from(p: &Params, dt: f64) -> Option<Loaded> {
        if p.pick::<Points>("points") != Points::Problem {
            return None;
        }
        let t = p.number("at_t");
        Some(Loaded {
            problem: p.pick("problem"),
            t,
            zs: z_values(problem_from(p).as_ref(), t, dt),
        })
    }

    /// Markers at the points, labelled with the problem.
    pub fn items(&self) -> Vec<Item> {
        let Ok(zs) = &self.zs else {
            return Vec::new();
        };
        vec![Item::Markers {
            points: zs.iter().map(|z| (z.re, z.im)).collect(),
            color: Rgba(200, 0, 120, 1.0),
            size: 5,
            label: Some(format!(
                "{}: z = λδt at t = {}",
                self.problem.name(),
                self.t
            )),
        }]
    }

    /// The points' readouts, and each scheme's margin on them.
    pub fn readings(&self, schemes: &[Scheme]) -> Vec<Observable> {
        let zs = match &self.zs {
            Ok(zs) => zs,
            Err(why) => {
                return vec![Observable::new(
                    "problem_z",
                    "the problem's z = λδt",
                    Reading::Missing(format!("none: {why}")),
                )]
            }
        };
        let mut out = Vec::new();
        for (k, z) in zs.iter().enumerate() {
            out.push(Observable::count(
                format!("problem_z{k}_re"),
                format!("problem z{k}: Re"),
                z.re,
            ));
            out.push(Observable::count(
                format!("problem_z{k}_im"),
                format!("problem z{k}: Im"),
                z.im,
            ));
        }
        for &s in schemes {
            let (n, l) = (s.name(), s.label());
            let margin = Overlay::first_order(s, zs).and_then(|o| o.margin().map_err(String::from));
            out.push(Observable::new(
                format!("problem_margin_{n}"),
                format!("{l}: margin |z_edge| - |z| of the problem's stiffest z"),
                match margin {
                    Ok(m) => Reading::number(m, ""),
                    Err(why) => Reading::Missing(why),
                },
            ));
        }
        out
    }
}

/// The parameters the points choice makes irrelevant, each with why.
pub fn inactive(p: Points, problem: ProblemChoice) -> Vec<(&'static str, &'static str)> {
    match p {
        Points::Model => [
            "problem",
            "eccentricity",
            "amplitude",
            "energy",
            "damping",
            "stiffness",
            "at_t",
        ]
        .into_iter()
        .map(|name| (name, "only used when the points come from a problem"))
        .collect(),
        Points::Problem => problem_inactive(problem),
    }
}
