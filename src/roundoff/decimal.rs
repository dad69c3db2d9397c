//! p-significant-digit decimal arithmetic, as in the notes' Example 1.3.
//!
//! The rounding rule: every result is the exact result of the operation on
//! the (exact) operands, rounded to p significant decimal digits, ties to
//! even. Exactness comes from i128 intermediates: operands have at most 15
//! digits, so products (30 digits) and aligned sums (33 digits) are exact;
//! a sum whose operands are further apart, and a quotient, keep a sticky
//! digit that stands for what was cut off, which decides the rounding
//! exactly as the cut-off part would.

use super::Arithmetic;

/// m * 10^e with |m| < 10^p (normalised to exactly p digits unless zero).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Decimal {
    pub m: i64,
    pub e: i32,
}

/// p-digit arithmetic, p in 1..=15.
#[derive(Clone, Copy, Debug)]
pub struct DecimalArithmetic {
    pub p: u32,
}

fn digits(m: u128) -> u32 {
    if m == 0 {
        0
    } else {
        m.ilog10() + 1
    }
}

const fn pow10(k: u32) -> u128 {
    10u128.pow(k)
}

/// Rounds `mag * 10^e` to p digits (half to even): (mantissa, exponent),
/// the mantissa possibly 10^p (the caller renormalises).
fn round_digits(mag: u64, e: i32, p: u32) -> (u128, i32) {
    let d = mag.ilog10() + 1;
    if d <= p {
        return ((mag as u128) * pow10(p - d), e - (p - d) as i32);
    }
    let s = d - p;
    let unit = 10u64.pow(s);
    let (q, r) = (mag / unit, mag % unit);
    let half = unit / 2;
    let up = r > half || (r == half && q % 2 == 1);
    ((q + up as u64) as u128, e + s as i32)
}

fn round_digits_wide(mag: u128, e: i32, p: u32) -> (u128, i32) {
    let d = digits(mag);
    if d <= p {
        return (mag * pow10(p - d), e - (p - d) as i32);
    }
    let s = d - p;
    let unit = pow10(s);
    let (q, r) = (mag / unit, mag % unit);
    let half = unit / 2;
    let up = r > half || (r == half && q % 2 == 1);
    (q + up as u128, e + s as i32)
}

impl DecimalArithmetic {
    pub fn new(p: u32) -> Self {
        assert!(
            (1..=15).contains(&p),
            "p-digit arithmetic needs 1 <= p <= 15"
        );
        DecimalArithmetic { p }
    }

    /// Rounds the exact value big * 10^e to p digits, ties to even.
    fn round(&self, big: i128, e: i32) -> Decimal {
        if big == 0 {
            return Decimal { m: 0, e: 0 };
        }
        let negative = big < 0;
        let mag = big.unsigned_abs();
        let p = self.p;
        // u64 arithmetic where the magnitude fits: i128 division is slow.
        let (mut q, mut exp) = match u64::try_from(mag) {
            Ok(small) => round_digits(small, e, p),
            Err(_) => round_digits_wide(mag, e, p),
        };
        if q == pow10(p) {
            q /= 10;
            exp += 1;
        }
        let m = q as i64;
        Decimal {
            m: if negative { -m } else { m },
            e: exp,
        }
    }

    /// The exact sum a + b as (integer, exponent), with a sticky unit when
    /// the smaller operand lies wholly below the larger one's rounding digits.
    fn exact_sum(&self, a: Decimal, b: Decimal) -> (i128, i32) {
        let (hi, lo) = if a.m == 0 || (b.m != 0 && b.e > a.e) {
            (b, a)
        } else {
            (a, b)
        };
        if lo.m == 0 {
            return (hi.m as i128, hi.e);
        }
        let shift = (hi.e - lo.e) as u32;
        if shift <= 18 {
            return (hi.m as i128 * pow10(shift) as i128 + lo.m as i128, lo.e);
        }
        // |lo| < 10^(lo.e + 15) <= 10^(hi.e - 4): less than one unit three
        // digits below hi's last digit. A signed sticky unit there rounds as lo would.
        (hi.m as i128 * 1000 + lo.m.signum() as i128, hi.e - 3)
    }
}

impl Arithmetic for DecimalArithmetic {
    type Num = Decimal;

    /// Rust's `{:e}` formatting with a precision is correctly rounded (half
    /// to even on the exact binary value), so this is the nearest p-digit
    /// decimal to x.
    fn nearest(&self, x: f64) -> Decimal {
        if x == 0.0 || !x.is_finite() {
            return Decimal { m: 0, e: 0 };
        }
        let text = format!("{:.*e}", (self.p - 1) as usize, x);
        let (mantissa, exp) = text.split_once('e').expect("exponent form");
        let exp: i32 = exp.parse().expect("an integer exponent");
        let m: i64 = mantissa.replace('.', "").parse().expect("digits");
        Decimal {
            m,
            e: exp - (self.p as i32 - 1),
        }
    }

    fn to_f64(&self, x: Decimal) -> f64 {
        format!("{}e{}", x.m, x.e).parse().unwrap_or(f64::NAN)
    }

    fn add(&self, a: Decimal, b: Decimal) -> Decimal {
        let (big, e) = self.exact_sum(a, b);
        self.round(big, e)
    }

    fn sub(&self, a: Decimal, b: Decimal) -> Decimal {
        self.add(a, Decimal { m: -b.m, e: b.e })
    }

    fn mul(&self, a: Decimal, b: Decimal) -> Decimal {
        self.round(a.m as i128 * b.m as i128, a.e + b.e)
    }

    /// (m_a 10^(p+2) / m_b) has p+2 or p+3 digits; a non-zero remainder
    /// becomes a sticky last digit.
    fn div(&self, a: Decimal, b: Decimal) -> Decimal {
        assert!(b.m != 0, "division by zero in p-digit arithmetic");
        if a.m == 0 {
            return Decimal { m: 0, e: 0 };
        }
        let k = self.p + 2;
        let num = a.m as i128 * pow10(k) as i128;
        let (q, r) = (num / b.m as i128, num % b.m as i128);
        let sticky = if r == 0 {
            0
        } else if (r < 0) != (b.m < 0) {
            -1
        } else {
            1
        };
        self.round(q * 10 + sticky, a.e - b.e - k as i32 - 1)
    }

    fn unit_roundoff(&self) -> f64 {
        0.5 * libm::pow(10.0, 1.0 - self.p as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(m: i64, e: i32) -> Decimal {
        Decimal { m, e }
    }

    #[test]
    fn example_1_3_loses_the_digits_after_the_bar() {
        // x = 1.23456, u dt = 0.0000123456 in 6 digits: only 0.00001 survives.
        let a = DecimalArithmetic::new(6);
        let x = a.nearest(1.23456);
        let udt = a.nearest(1.23456e-5);
        assert_eq!(a.add(x, udt), d(123457, -5));
    }

    #[test]
    fn ties_go_to_even() {
        let a = DecimalArithmetic::new(3);
        assert_eq!(a.add(d(100, -2), d(5, -3)), d(100, -2)); // 1.005 -> 1.00
        assert_eq!(a.add(d(101, -2), d(5, -3)), d(102, -2)); // 1.015 -> 1.02
        assert_eq!(a.mul(d(125, -2), d(200, -2)), d(250, -2));
        assert_eq!(a.nearest(2.5), d(250, -2));
    }
}
