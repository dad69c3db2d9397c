//! The time integrators of the vortex library, and the ONE place where they
//! meet the project's scheme catalogue: names and labels come from
//! `stability::Scheme`, the Runge-Kutta coefficients are the Butcher
//! tableaux `diffusion::Scheme` runs (Euler's one stage, `stability::
//! runge_kutta`'s HEUN_RK2 and CLASSICAL_RK4), and AB2's weights are read off
//! its characteristic polynomial in `stability::schemes` (notes ch.1 Example
//! 1.2: x^{n+1} = x^n + dt (3/2 f^n - 1/2 f^{n-1})). When the catalogue
//! moves, only this file changes.

use crate::diffusion;
use crate::stability;
use crate::stability::runge_kutta::ButcherTableau;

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

    /// The global order of accuracy.
    pub fn order(self) -> u32 {
        match self {
            Scheme::Euler => 1,
            Scheme::Rk2 | Scheme::Ab2 => 2,
            Scheme::Rk4 => 4,
        }
    }

    pub fn method(self) -> Method {
        match self {
            Scheme::Euler => Method::RungeKutta(diffusion::Scheme::Euler.tableau()),
            Scheme::Rk2 => Method::RungeKutta(diffusion::Scheme::Rk2.tableau()),
            Scheme::Rk4 => Method::RungeKutta(diffusion::Scheme::Rk4.tableau()),
            Scheme::Ab2 => Method::AdamsBashforth {
                weights: adams_bashforth_2_weights(),
                start: diffusion::Scheme::Rk2.tableau(),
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

/// AB2's beta_1, beta_0 from the stability catalogue's characteristic
/// polynomial: c_i(z) = alpha_i - z beta_i, with alpha_2 = 1.
fn adams_bashforth_2_weights() -> [f64; 2] {
    let cp = stability::Scheme::Ab2.characteristic();
    let beta = |i: usize| -cp.coeffs[i].0.get(1).copied().unwrap_or(0.0);
    [beta(1), beta(0)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schemes_come_from_the_catalogue() {
        assert_eq!(adams_bashforth_2_weights(), [1.5, -0.5]);
        for s in Scheme::ALL {
            assert_eq!(Scheme::from_name(s.name()), Some(s));
        }
        assert_eq!(Scheme::Rk4.evaluations(), 4);
        assert_eq!(Scheme::Euler.evaluations(), 1);
        assert_eq!(Scheme::Ab2.evaluations(), 1);
        assert_eq!(Scheme::from_name("rk3"), None);
    }
}
