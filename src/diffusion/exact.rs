//! Problems with exact solutions of dc/dt = nu lap c on R^d, and a smooth
//! field with an exact gradient for the SPH derivatives.
//!
//! - a Gaussian c0 = M (pi a0^2)^(-d/2) e^(-|x|^2/a0^2) spreads as the same
//!   Gaussian with a^2 = a0^2 + 4 nu t;
//! - a point of mass M spreads as the heat kernel M (4 pi nu t)^(-d/2)
//!   e^(-|x|^2/(4 nu t)) (no point values at t = 0);
//! - a step: the top hat c0 = level on |x_k| < w, two steps per axis, each
//!   smoothed into an erf: c = level prod_k (erf((w - x_k)/s) + erf((w +
//!   x_k)/s)) / 2, s = sqrt(4 nu t);
//! - the Lamb-Oseen vortex, omega = Gamma/(4 pi nu t) e^(-r^2/(4 nu t)),
//!   started at the age t0 with 4 nu t0 = a0^2 (core radius a0), and its
//!   velocity u_theta = Gamma/(2 pi r) (1 - e^(-r^2/(4 nu t))).
//!
//! Every one has second moment m2(t) = m2(0) + 2 d nu M t.

use super::particles::{ParticleSet, Point};
use crate::md::rng::SplitMix64;
use std::f64::consts::PI;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Problem {
    Gaussian {
        dim: usize,
        mass: f64,
        a0: f64,
    },
    Point {
        dim: usize,
        mass: f64,
    },
    Step {
        dim: usize,
        level: f64,
        half_width: f64,
    },
    LambOseen {
        circulation: f64,
        a0: f64,
    },
}

impl Problem {
    pub const NAMES: [&'static str; 4] = ["gaussian", "point", "step", "lamb_oseen"];

    pub fn name(&self) -> &'static str {
        match self {
            Problem::Gaussian { .. } => "gaussian",
            Problem::Point { .. } => "point",
            Problem::Step { .. } => "step",
            Problem::LambOseen { .. } => "lamb_oseen",
        }
    }

    /// The problem called `name` in `dim` dimensions with unit mass and unit
    /// length (a0 = 1, w = 1); the Lamb-Oseen vortex is 2-D only.
    pub fn from_name(name: &str, dim: usize) -> Result<Problem, String> {
        if !(1..=2).contains(&dim) {
            return Err(format!("dimension must be 1 or 2, got {dim}"));
        }
        Ok(match name {
            "gaussian" => Problem::Gaussian {
                dim,
                mass: 1.0,
                a0: 1.0,
            },
            "point" => Problem::Point { dim, mass: 1.0 },
            "step" => Problem::Step {
                dim,
                level: 1.0,
                half_width: 1.0,
            },
            "lamb_oseen" if dim == 2 => Problem::LambOseen {
                circulation: 1.0,
                a0: 1.0,
            },
            "lamb_oseen" => return Err("the Lamb-Oseen vortex is two-dimensional".into()),
            _ => {
                return Err(format!(
                    "unknown problem {name:?}; known: {}",
                    Problem::NAMES.join(", ")
                ))
            }
        })
    }

    pub fn dim(&self) -> usize {
        match *self {
            Problem::Gaussian { dim, .. }
            | Problem::Point { dim, .. }
            | Problem::Step { dim, .. } => dim,
            Problem::LambOseen { .. } => 2,
        }
    }

    /// Total c (the circulation for the vortex).
    pub fn mass(&self) -> f64 {
        match *self {
            Problem::Gaussian { mass, .. } | Problem::Point { mass, .. } => mass,
            Problem::Step {
                dim,
                level,
                half_width,
            } => level * (2.0 * half_width).powi(dim as i32),
            Problem::LambOseen { circulation, .. } => circulation,
        }
    }

    /// c(x, t), or None where it has no value (the point at t = 0).
    pub fn value(&self, x: Point, t: f64, nu: f64) -> Option<f64> {
        let d = self.dim();
        let r2 = x[0] * x[0] + if d == 2 { x[1] * x[1] } else { 0.0 };
        match *self {
            Problem::Gaussian { mass, a0, .. }
            | Problem::LambOseen {
                circulation: mass,
                a0,
            } => Some(gaussian(d, mass, a0 * a0 + 4.0 * nu * t, r2)),
            Problem::Point { mass, .. } => {
                (t > 0.0 && nu > 0.0).then(|| gaussian(d, mass, 4.0 * nu * t, r2))
            }
            Problem::Step {
                level,
                half_width: w,
                ..
            } => {
                let s = libm::sqrt(4.0 * nu * t);
                let edge = |u: f64| -> f64 {
                    if s > 0.0 {
                        0.5 * (libm::erf((w - u) / s) + libm::erf((w + u) / s))
                    } else if u.abs() < w {
                        1.0
                    } else if u.abs() == w {
                        0.5
                    } else {
                        0.0
                    }
                };
                Some(level * (0..d).map(|k| edge(x[k])).product::<f64>())
            }
        }
    }

    /// int |x|^2 c dx at time t.
    pub fn second_moment(&self, t: f64, nu: f64) -> f64 {
        let (d, m) = (self.dim() as f64, self.mass());
        let m0 = match *self {
            Problem::Gaussian { a0, .. } | Problem::LambOseen { a0, .. } => 0.5 * a0 * a0,
            Problem::Point { .. } => 0.0,
            Problem::Step { half_width, .. } => half_width * half_width / 3.0,
        };
        m * d * (m0 + 2.0 * nu * t)
    }

    /// Gamma_p = V_p c0(x_p); the point puts its whole mass on the particle
    /// nearest the origin.
    pub fn initial_strengths(&self, set: &ParticleSet) -> Vec<f64> {
        if let Problem::Point { mass, .. } = *self {
            let mut g = vec![0.0; set.len()];
            if let Some(i) = set.nearest([0.0, 0.0]) {
                g[i] = mass;
            }
            return g;
        }
        set.x
            .iter()
            .zip(&set.volume)
            .map(|(&x, v)| v * self.value(x, 0.0, 0.0).unwrap_or(0.0))
            .collect()
    }

    /// A position drawn from c0 / M (random-walk particles start there).
    pub fn sample(&self, rng: &mut SplitMix64) -> Point {
        let d = self.dim();
        let mut p = [0.0; 2];
        for c in p.iter_mut().take(d) {
            *c = match *self {
                Problem::Gaussian { a0, .. } | Problem::LambOseen { a0, .. } => {
                    a0 * std::f64::consts::FRAC_1_SQRT_2 * rng.normal()
                }
                Problem::Point { .. } => 0.0,
                Problem::Step { half_width, .. } => half_width * (2.0 * rng.uniform() - 1.0),
            };
        }
        p
    }

    /// The Lamb-Oseen velocity at x (None for the other problems).
    pub fn velocity(&self, x: Point, t: f64, nu: f64) -> Option<Point> {
        let Problem::LambOseen { circulation, a0 } = *self else {
            return None;
        };
        let a2 = a0 * a0 + 4.0 * nu * t;
        let r2 = x[0] * x[0] + x[1] * x[1];
        if r2 == 0.0 {
            return Some([0.0, 0.0]);
        }
        // u_theta / r = Gamma (1 - e^(-r^2/a^2)) / (2 pi r^2), without cancellation.
        let s = -circulation * libm::expm1(-r2 / a2) / (2.0 * PI * r2);
        Some([-s * x[1], s * x[0]])
    }
}

/// M (pi a2)^(-d/2) e^(-r2/a2).
fn gaussian(d: usize, mass: f64, a2: f64, r2: f64) -> f64 {
    mass * libm::pow(PI * a2, -(d as f64) / 2.0) * libm::exp(-r2 / a2)
}

/// c(x) = mean + amplitude sin(k_x x) cos(k_y y) (cos(0) = 1 in 1-D): a
/// smooth field with an exact gradient, periodic on a box of edge 2 pi / k.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wave {
    pub mean: f64,
    pub amplitude: f64,
    pub k: Point,
}

impl Wave {
    pub fn value(&self, x: Point) -> f64 {
        self.mean + self.amplitude * libm::sin(self.k[0] * x[0]) * libm::cos(self.k[1] * x[1])
    }

    pub fn gradient(&self, x: Point) -> Point {
        let (sx, cx) = (libm::sin(self.k[0] * x[0]), libm::cos(self.k[0] * x[0]));
        let (sy, cy) = (libm::sin(self.k[1] * x[1]), libm::cos(self.k[1] * x[1]));
        [
            self.amplitude * self.k[0] * cx * cy,
            -self.amplitude * self.k[1] * sx * sy,
        ]
    }
}
