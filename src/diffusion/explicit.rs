//! Explicit time stepping of dGamma/dt = nu L Gamma: explicit Euler and the
//! Runge-Kutta schemes of the scheme catalogue, run from their Butcher
//! tableaux (`integrators::tableau`), so the coefficients and the stability polynomials have one
//! home. `integrators::Problem` does not fit: it is Newton's second-order
//! system (x, v, a(x, v, t), a Jacobian and an energy), while diffusion is a
//! first-order linear system in the strengths.
//!
//! L's spectrum is real and non-positive (see [`super::Laplacian`]), so a
//! scheme is stable when nu dt |lambda|max does not pass its stability
//! region's negative real-axis intercept (2 for Euler and RK2, 2.785 for
//! RK4), which `stability::axes` finds from the characteristic polynomial.

use super::Laplacian;
use crate::integrators::tableau::{ButcherTableau, CLASSICAL_RK4, EXPLICIT_EULER, HEUN_RK2};
use crate::stability;
use crate::stability::axes::real_axis_intercept;
use crate::stability::locus::boundary_locus;

/// Boundary-locus samples for the real-axis intercept (as the stability
/// reference tests use).
const LOCUS_SAMPLES: usize = 1440;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    Euler,
    Rk2,
    Rk4,
}

impl Scheme {
    pub const ALL: [Scheme; 3] = [Scheme::Euler, Scheme::Rk2, Scheme::Rk4];

    /// The same scheme in the stability module (its name, label, polynomial).
    pub const fn stability(self) -> stability::Scheme {
        match self {
            Scheme::Euler => stability::Scheme::ExplicitEuler,
            Scheme::Rk2 => stability::Scheme::Rk2,
            Scheme::Rk4 => stability::Scheme::Rk4,
        }
    }

    pub const fn name(self) -> &'static str {
        self.stability().name()
    }

    pub const fn label(self) -> &'static str {
        self.stability().label()
    }

    /// `(name, label)` of each scheme, from the catalogue, for a parameter.
    pub const OPTIONS: [(&'static str, &'static str); 3] =
        crate::integrators::catalogue::options([
            Scheme::Euler.stability(),
            Scheme::Rk2.stability(),
            Scheme::Rk4.stability(),
        ]);

    pub fn from_name(name: &str) -> Option<Scheme> {
        Scheme::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The Butcher tableau (Euler's one stage; RK2 and RK4 from
    /// `stability::runge_kutta`).
    pub fn tableau(self) -> &'static ButcherTableau {
        match self {
            Scheme::Euler => &EXPLICIT_EULER,
            Scheme::Rk2 => &HEUN_RK2,
            Scheme::Rk4 => &CLASSICAL_RK4,
        }
    }

    /// Applications of L per step.
    pub fn stages(self) -> usize {
        self.tableau().b.len()
    }

    /// x_s > 0 with the region reaching z = -x_s on the real axis: the step
    /// is stable for nu dt |lambda|max <= x_s.
    pub fn real_axis_limit(self) -> f64 {
        let Some(cp) = stability::characteristic(self.stability()) else {
            return 2.0;
        };
        let locus = boundary_locus(&cp, LOCUS_SAMPLES);
        // Every explicit scheme's region is bounded; 2 is Euler's exact value.
        real_axis_intercept(&cp, &locus).map_or(2.0, |z| -z)
    }
}

impl crate::choice::Choice for Scheme {
    fn all() -> &'static [Self] {
        &Scheme::ALL
    }
    fn name(self) -> &'static str {
        Scheme::name(self)
    }
    fn label(self) -> &'static str {
        Scheme::label(self)
    }
}

/// The stage vectors of one scheme, reused from step to step.
#[derive(Clone, Debug)]
pub struct Stepper {
    pub scheme: Scheme,
    k: Vec<Vec<f64>>,
    y: Vec<f64>,
}

impl Stepper {
    pub fn new(scheme: Scheme, n: usize) -> Stepper {
        Stepper {
            scheme,
            k: vec![vec![0.0; n]; scheme.stages()],
            y: vec![0.0; n],
        }
    }

    /// Gamma <- Gamma + nu dt sum_i b_i L(y_i), y_i = Gamma + sum_j a_ij k_j
    /// with k_j = nu dt L(y_j).
    pub fn step(&mut self, op: &mut dyn Laplacian, nu_dt: f64, gamma: &mut [f64]) {
        let t = self.scheme.tableau();
        for (i, row) in t.a.iter().enumerate() {
            self.y.copy_from_slice(gamma);
            for (j, &a) in row.iter().enumerate() {
                if a != 0.0 {
                    for (y, k) in self.y.iter_mut().zip(&self.k[j]) {
                        *y += a * k;
                    }
                }
            }
            let (y, k) = (&self.y, &mut self.k[i]);
            op.apply(y, k);
            for v in k.iter_mut() {
                *v *= nu_dt;
            }
        }
        for (b, k) in t.b.iter().zip(&self.k) {
            for (g, kv) in gamma.iter_mut().zip(k) {
                *g += b * kv;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diffusion::{Cost, Laplacian};

    /// L = -a on one particle of unit volume.
    struct Decay(f64, [f64; 1]);

    impl Laplacian for Decay {
        fn name(&self) -> &'static str {
            "decay"
        }
        fn len(&self) -> usize {
            1
        }
        fn volumes(&self) -> &[f64] {
            &self.1
        }
        fn apply(&mut self, gamma: &[f64], out: &mut [f64]) {
            out[0] = -self.0 * gamma[0];
        }
        fn cost(&self) -> Cost {
            Cost::default()
        }
    }

    #[test]
    fn schemes_step_with_their_stability_polynomials_and_limits() {
        // REFERENCE.md: real-axis intercepts -2 (Euler, RK2), -2.78529356341 (RK4).
        let want = [2.0, 2.0, 2.78529356341];
        for (s, w) in Scheme::ALL.iter().zip(want) {
            assert!(
                (s.real_axis_limit() - w).abs() < 1e-9,
                "{}: {}",
                s.name(),
                s.real_axis_limit()
            );
        }
        for s in Scheme::ALL {
            let z = -0.7;
            let mut op = Decay(1.0, [1.0]);
            let mut stepper = Stepper::new(s, 1);
            let mut g = [1.0];
            stepper.step(&mut op, -z, &mut g);
            let r = match s {
                Scheme::Euler => 1.0 + z,
                Scheme::Rk2 => 1.0 + z + z * z / 2.0,
                Scheme::Rk4 => 1.0 + z + z * z / 2.0 + z.powi(3) / 6.0 + z.powi(4) / 24.0,
            };
            assert!(
                (g[0] - r).abs() < 1e-15,
                "{}: {} against {r}",
                s.name(),
                g[0]
            );
            assert_eq!(Scheme::from_name(s.name()), Some(s));
        }
    }
}
