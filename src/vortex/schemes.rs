//! The time integrators of the vortex library, and the ONE place where they
//! meet the project's scheme catalogue (`integrators::catalogue`): names and
//! labels are the catalogue's, the Runge-Kutta coefficients its Butcher
//! tableaus (`integrators::tableau`), and AB2's weights its beta (notes ch.1
//! Example 1.2: x^{n+1} = x^n + dt (3/2 f^n - 1/2 f^{n-1})).

use crate::diffusion;
use crate::integrators::multistep::AB2_BETA;
use crate::integrators::tableau::{ButcherTableau, CLASSICAL_RK4, EXPLICIT_EULER, HEUN_RK2};
use crate::stability;

/// A scheme for dx/dt = u(x) (notes ch.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    Euler,
    Rk2,
    Rk4,
    Ab2,
}

/// How a scheme advances: by stages, or from the stored previous velocity.
#[derive(Clone, Copy)]
pub enum Method {
    RungeKutta(&'static ButcherTableau),
    /// Weights of f^n and f^{n-1}; `start` takes the first step (Heun, so
    /// the start-up does not spoil second order).
    AdamsBashforth {
        weights: [f64; 2],
        start: &'static ButcherTableau,
    },
}

impl Scheme {
    pub const ALL: [Scheme; 4] = [Scheme::Euler, Scheme::Rk2, Scheme::Rk4, Scheme::Ab2];

    /// The same scheme in the stability catalogue (its name and label).
    pub fn stability(self) -> stability::Scheme {
        match self {
            Scheme::Euler => stability::Scheme::ExplicitEuler,
            Scheme::Rk2 => stability::Scheme::Rk2,
            Scheme::Rk4 => stability::Scheme::Rk4,
            Scheme::Ab2 => stability::Scheme::Ab2,
        }
    }

    pub fn name(self) -> &'static str {
        self.stability().name()
    }

    pub fn label(self) -> &'static str {
        self.stability().label()
    }

    pub fn from_name(name: &str) -> Option<Scheme> {
        Scheme::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The names, for messages.
    pub fn names() -> String {
        Scheme::ALL.map(Scheme::name).join(", ")
    }

    /// The global order of accuracy (the catalogue's).
    pub fn order(self) -> u32 {
        self.stability().info().order
    }

    pub fn method(self) -> Method {
        match self {
            Scheme::Euler => Method::RungeKutta(&EXPLICIT_EULER),
            Scheme::Rk2 => Method::RungeKutta(&HEUN_RK2),
            Scheme::Rk4 => Method::RungeKutta(&CLASSICAL_RK4),
            Scheme::Ab2 => Method::AdamsBashforth {
                weights: AB2_BETA,
                start: &HEUN_RK2,
            },
        }
    }

    /// The diffusion library's scheme for a viscous sub-step (PSE): the same
    /// one where it exists, Heun for AB2 (a one-step scheme, so the
    /// strengths need no history across remeshing).
    pub fn diffusion(self) -> diffusion::Scheme {
        match self {
            Scheme::Euler => diffusion::Scheme::Euler,
            Scheme::Rk2 | Scheme::Ab2 => diffusion::Scheme::Rk2,
            Scheme::Rk4 => diffusion::Scheme::Rk4,
        }
    }

    /// Velocity evaluations per step (AB2: one, two for its first step).
    pub fn evaluations(self) -> usize {
        match self.method() {
            Method::RungeKutta(t) => t.b.len(),
            Method::AdamsBashforth { .. } => 1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schemes_come_from_the_catalogue() {
        assert_eq!(Scheme::Ab2.order(), 2);
        assert_eq!(Scheme::Rk4.order(), 4);
        for s in Scheme::ALL {
            assert_eq!(Scheme::from_name(s.name()), Some(s));
        }
        assert_eq!(Scheme::Rk4.evaluations(), 4);
        assert_eq!(Scheme::Euler.evaluations(), 1);
        assert_eq!(Scheme::Ab2.evaluations(), 1);
        assert_eq!(Scheme::from_name("rk3"), None);
    }
}
