//! The discrete trajectory of a scheme on the model problem dx/dt = alpha x
//! (eq. 18), x(0) = 1, next to the exact solution e^{alpha t}.
//!
//! The scheme is applied through its recurrence sum_i c_i(z) x^{n+i} = 0,
//! which for a linear right-hand side is exactly what the scheme computes. A
//! k-step scheme is started from the exact values x^j = e^{z j}, j < k, so
//! the start-up adds no error of its own.

use super::CharPoly;
use crate::numerics::Complex;

/// Past this modulus the trajectory counts as blown up.
pub const BLOW_UP: f64 = 1e100;

#[derive(Clone, Debug)]
pub struct Trajectory {
    coeffs: Vec<Complex>,
    /// The last k values, oldest first; at the start, the exact x^0 .. x^{k-1}.
    window: Vec<Complex>,
    /// The step the trajectory is at: `current()` is x^n.
    pub n: u64,
}

impl Trajectory {
    pub fn new(cp: &CharPoly, z: Complex) -> Self {
        let window = (0..cp.steps() as u64).map(|j| exact(z, j)).collect();
        Trajectory {
            coeffs: cp.in_zeta(z),
            window,
            n: 0,
        }
    }

    fn k(&self) -> u64 {
        self.window.len() as u64
    }

    pub fn current(&self) -> Complex {
        let i = self.n.min(self.k() - 1) as usize;
        self.window[i]
    }

    /// Advances to x^{n+1}; `Err` carries the reason when the recurrence
    /// cannot continue (z at the scheme's pole) or the value blew up.
    pub fn step(&mut self) -> Result<Complex, String> {
        if self.n + 1 < self.k() {
            // Still inside the exact starting values.
            self.n += 1;
            return Ok(self.current());
        }
        let k = self.window.len();
        let lead = self.coeffs[k];
        if lead.abs() == 0.0 {
            return Err("z is the scheme's pole: the implicit solve is singular".into());
        }
        let rest = (0..k).fold(Complex::ZERO, |acc, i| {
            acc + self.coeffs[i] * self.window[i]
        });
        let next = -rest / lead;
        self.window.rotate_left(1);
        self.window[k - 1] = next;
        self.n += 1;
        if !next.is_finite() || next.abs() > BLOW_UP {
            return Err(format!("|x_n| = {:.3e} exceeds {BLOW_UP:e}", next.abs()));
        }
        Ok(next)
    }
}

/// The exact solution e^{z n} at step n.
pub fn exact(z: Complex, n: u64) -> Complex {
    z.scale(n as f64).exp()
}
