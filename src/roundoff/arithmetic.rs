//! The arithmetic a scheme runs in: a value type and its four operations,
//! each rounded to the format.

use half::{bf16, f16};

/// Copy: an arithmetic is a small description (a format, a digit count).
pub trait Arithmetic: Copy {
    type Num: Copy;
    /// The nearest representable value (correctly rounded).
    fn nearest(&self, x: f64) -> Self::Num;
    fn to_f64(&self, x: Self::Num) -> f64;
    fn add(&self, a: Self::Num, b: Self::Num) -> Self::Num;
    fn sub(&self, a: Self::Num, b: Self::Num) -> Self::Num;
    fn mul(&self, a: Self::Num, b: Self::Num) -> Self::Num;
    fn div(&self, a: Self::Num, b: Self::Num) -> Self::Num;
    /// The unit round-off u: the largest relative error of one rounding.
    fn unit_roundoff(&self) -> f64;
}

/// IEEE binary formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinaryFormat {
    F64,
    F32,
    /// binary16: 11 significant bits.
    F16,
    /// bfloat16: 8 significant bits, f32's exponent range.
    Bf16,
}

/// Binary arithmetic on f64 carriers: each operation is done in f64 and
/// rounded once to the format. For +, -, *, / that is the correctly rounded
/// result, since f64's 53 bits exceed twice the format's bits plus two
/// (24 for f32, 11 for f16, 8 for bf16): no double-rounding error.
#[derive(Clone, Copy, Debug)]
pub struct Binary(pub BinaryFormat);

impl Binary {
    pub fn round(&self, x: f64) -> f64 {
        match self.0 {
            BinaryFormat::F64 => x,
            BinaryFormat::F32 => x as f32 as f64,
            BinaryFormat::F16 => f16::from_f64(x).to_f64(),
            BinaryFormat::Bf16 => bf16::from_f64(x).to_f64(),
        }
    }
}

impl Arithmetic for Binary {
    type Num = f64;
    fn nearest(&self, x: f64) -> f64 {
        self.round(x)
    }
    fn to_f64(&self, x: f64) -> f64 {
        x
    }
    fn add(&self, a: f64, b: f64) -> f64 {
        self.round(a + b)
    }
    fn sub(&self, a: f64, b: f64) -> f64 {
        self.round(a - b)
    }
    fn mul(&self, a: f64, b: f64) -> f64 {
        self.round(a * b)
    }
    fn div(&self, a: f64, b: f64) -> f64 {
        self.round(a / b)
    }
    fn unit_roundoff(&self) -> f64 {
        let bits = match self.0 {
            BinaryFormat::F64 => 53,
            BinaryFormat::F32 => 24,
            BinaryFormat::F16 => 11,
            BinaryFormat::Bf16 => 8,
        };
        libm::ldexp(1.0, -bits)
    }
}
