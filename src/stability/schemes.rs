//! The schemes of notes ch.1 sec.4-6, each reduced to its characteristic
//! polynomial on the model problem (see [`CharPoly`]).

use super::runge_kutta::{
    butcher_stability_polynomial, low_storage_stability_polynomial, CLASSICAL_RK4, HEUN_RK2,
    KUTTA_RK3, WILLIAMSON_RK3,
};
use super::CharPoly;
use crate::numerics::poly::Poly;

/// A time integration scheme whose linear stability the scene shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Scheme {
    ExplicitEuler,
    ImplicitEuler,
    Trapezoidal,
    Ab2,
    Ab3,
    Leapfrog,
    Rk2,
    Rk3,
    Rk4,
    WilliamsonRk3,
}

impl Scheme {
    pub const ALL: [Scheme; 10] = [
        Scheme::ExplicitEuler,
        Scheme::ImplicitEuler,
        Scheme::Trapezoidal,
        Scheme::Ab2,
        Scheme::Ab3,
        Scheme::Leapfrog,
        Scheme::Rk2,
        Scheme::Rk3,
        Scheme::Rk4,
        Scheme::WilliamsonRk3,
    ];

    /// The name used in URLs, on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Scheme::ExplicitEuler => "euler",
            Scheme::ImplicitEuler => "implicit_euler",
            Scheme::Trapezoidal => "trapezoidal",
            Scheme::Ab2 => "ab2",
            Scheme::Ab3 => "ab3",
            Scheme::Leapfrog => "leapfrog",
            Scheme::Rk2 => "rk2",
            Scheme::Rk3 => "rk3",
            Scheme::Rk4 => "rk4",
            Scheme::WilliamsonRk3 => "williamson_rk3",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Scheme::ExplicitEuler => "explicit Euler",
            Scheme::ImplicitEuler => "implicit Euler",
            Scheme::Trapezoidal => "trapezoidal",
            Scheme::Ab2 => "Adams-Bashforth 2",
            Scheme::Ab3 => "Adams-Bashforth 3",
            Scheme::Leapfrog => "two-step leapfrog",
            Scheme::Rk2 => "RK2 (Heun)",
            Scheme::Rk3 => "RK3 (Kutta)",
            Scheme::Rk4 => "RK4 (classical)",
            Scheme::WilliamsonRk3 => "Williamson RK3 (2N)",
        }
    }

    pub fn from_name(name: &str) -> Option<Scheme> {
        Scheme::ALL.into_iter().find(|s| s.name() == name)
    }

    /// Pi(zeta, z) on dx/dt = alpha x, z = alpha dt.
    pub fn characteristic(self) -> CharPoly {
        let one = Poly::constant(1.0);
        match self {
            // x^{n+1} = (1 + z) x^n (notes eq. 20).
            Scheme::ExplicitEuler => CharPoly::one_step(Poly(vec![1.0, 1.0]), one),
            // x^{n+1} = x^n / (1 - z) (notes sec.5.0.1).
            Scheme::ImplicitEuler => CharPoly::one_step(one, Poly(vec![1.0, -1.0])),
            // x^{n+1} = x^n + dt/2 (f^n + f^{n+1}) (notes Example 1.2).
            Scheme::Trapezoidal => CharPoly::one_step(Poly(vec![1.0, 0.5]), Poly(vec![1.0, -0.5])),
            // x^{n+2} = x^{n+1} + dt/2 (3 f^{n+1} - f^n) (notes Example 1.2).
            Scheme::Ab2 => CharPoly::multistep(&[0.0, -1.0, 1.0], &[-0.5, 1.5, 0.0]),
            // x^{n+3} = x^{n+2} + dt/12 (23 f^{n+2} - 16 f^{n+1} + 5 f^n) (notes Example 1.2).
            Scheme::Ab3 => CharPoly::multistep(
                &[0.0, 0.0, -1.0, 1.0],
                &[5.0 / 12.0, -16.0 / 12.0, 23.0 / 12.0, 0.0],
            ),
            // x^{n+2} = x^n + 2 dt f^{n+1}: the centred first-order form of eqs. 13-14.
            Scheme::Leapfrog => CharPoly::multistep(&[-1.0, 0.0, 1.0], &[0.0, 2.0, 0.0]),
            Scheme::Rk2 => CharPoly::one_step(butcher_stability_polynomial(&HEUN_RK2), one),
            Scheme::Rk3 => CharPoly::one_step(butcher_stability_polynomial(&KUTTA_RK3), one),
            Scheme::Rk4 => CharPoly::one_step(butcher_stability_polynomial(&CLASSICAL_RK4), one),
            Scheme::WilliamsonRk3 => {
                CharPoly::one_step(low_storage_stability_polynomial(&WILLIAMSON_RK3), one)
            }
        }
    }
}
