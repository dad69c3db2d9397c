//! The arithmetic chosen at run time, and the runs built in it.

use super::example::{Flight, FreeFlight};
use super::oscillator::{Run, Stepper};
use super::{Arithmetic, Binary, BinaryFormat, DecimalArithmetic};
use crate::choice_enum;
use crate::integrators::Scheme;

choice_enum! {
    /// The number formats the round-off scene offers.
    pub enum NumberFormat {
        Decimal = ("decimal", "p-digit decimal"),
        F64 = ("f64", "binary64 (double)"),
        F32 = ("f32", "binary32 (single)"),
        F16 = ("f16", "binary16 (half)"),
        Bf16 = ("bf16", "bfloat16"),
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Precision {
    Decimal(u32),
    Binary(BinaryFormat),
}

impl Precision {
    /// The arithmetic of a format (`digits` for the decimal one, 1..=15).
    pub fn of(format: NumberFormat, digits: u32) -> Self {
        match format {
            NumberFormat::Decimal => Precision::Decimal(digits.clamp(1, 15)),
            NumberFormat::F64 => Precision::Binary(BinaryFormat::F64),
            NumberFormat::F32 => Precision::Binary(BinaryFormat::F32),
            NumberFormat::F16 => Precision::Binary(BinaryFormat::F16),
            NumberFormat::Bf16 => Precision::Binary(BinaryFormat::Bf16),
        }
    }

    /// "6-digit decimal", "binary16 (half)".
    pub fn label(self) -> String {
        match self {
            Precision::Decimal(p) => format!("{p}-digit decimal"),
            Precision::Binary(f) => match f {
                BinaryFormat::F64 => NumberFormat::F64,
                BinaryFormat::F32 => NumberFormat::F32,
                BinaryFormat::F16 => NumberFormat::F16,
                BinaryFormat::Bf16 => NumberFormat::Bf16,
            }
            .label()
            .to_string(),
        }
    }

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

    /// An oscillator run of `scheme` in this arithmetic; None for a scheme
    /// the round-off library does not write (see `oscillator::SCHEMES`).
    pub fn run(self, scheme: Scheme, kahan: bool, dt: f64, steps: u64) -> Option<Box<dyn Stepper>> {
        Some(match self {
            Precision::Decimal(p) => Box::new(Run::new(
                DecimalArithmetic::new(p),
                scheme,
                kahan,
                dt,
                steps,
            )?),
            Precision::Binary(f) => Box::new(Run::new(Binary(f), scheme, kahan, dt, steps)?),
        })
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
