//! The arithmetic chosen at run time, and the runs built in it.

use super::example::{Flight, FreeFlight};
use super::oscillator::{Run, Scheme, Stepper};
use super::{Arithmetic, Binary, BinaryFormat, DecimalArithmetic};

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Precision {
    Decimal(u32),
    Binary(BinaryFormat),
}

impl Precision {
    pub fn unit_roundoff(self) -> f64 {
        match self {
            Precision::Decimal(p) => DecimalArithmetic::new(p).unit_roundoff(),
            Precision::Binary(f) => Binary(f).unit_roundoff(),
        }
    }

    /// Significant decimal digits: p, or -log10(2u) for a binary format.
    pub fn digits(self) -> f64 {
        match self {
            Precision::Decimal(p) => p as f64,
            Precision::Binary(_) => -libm::log10(2.0 * self.unit_roundoff()),
        }
    }

    /// The value as this arithmetic stores it.
    pub fn round(self, x: f64) -> f64 {
        match self {
            Precision::Decimal(p) => {
                let a = DecimalArithmetic::new(p);
                a.to_f64(a.nearest(x))
            }
            Precision::Binary(f) => Binary(f).round(x),
        }
    }

    /// An oscillator run of `scheme` in this arithmetic.
    pub fn run(self, scheme: Scheme, kahan: bool, dt: f64, steps: u64) -> Box<dyn Stepper> {
        match self {
            Precision::Decimal(p) => Box::new(Run::new(
                DecimalArithmetic::new(p),
                scheme,
                kahan,
                dt,
                steps,
            )),
            Precision::Binary(f) => Box::new(Run::new(Binary(f), scheme, kahan, dt, steps)),
        }
    }

    /// Example 1.3's x <- x + u dt in this arithmetic.
    pub fn flight(self, x0: f64, u: f64, dt: f64, kahan: bool) -> Box<dyn FreeFlight> {
        match self {
            Precision::Decimal(p) => {
                Box::new(Flight::new(DecimalArithmetic::new(p), x0, u, dt, kahan))
            }
            Precision::Binary(f) => Box::new(Flight::new(Binary(f), x0, u, dt, kahan)),
        }
    }
}
