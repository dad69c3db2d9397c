//! Example 1.3 made visible: which digits of an increment u dt survive its
//! addition to x in p-digit arithmetic ("0.00yyyy | yy" in the notes).

use super::{Arithmetic, DecimalArithmetic};

/// The increment written out in fixed point, split where x's last digit
/// falls: (kept, lost), and how many significant digits of it survive.
pub fn split_increment(p: u32, x: f64, inc: f64) -> (String, String, u32) {
    let a = DecimalArithmetic::new(p);
    let (xd, id) = (a.nearest(x), a.nearest(inc));
    if id.m == 0 {
        return ("0".into(), String::new(), 0);
    }
    // Decimal places of x's last digit and of the increment's last digit.
    let x_places = (-xd.e).max(0) as usize;
    let inc_places = (-id.e).max(0) as usize;
    let text = format!("{:.*}", inc_places, a.to_f64(id).abs());
    let point = text.find('.').unwrap_or(text.len());
    let cut = (point + 1 + x_places).min(text.len());
    let (kept, lost) = text.split_at(if x_places == 0 { point } else { cut });
    // The increment's leading digit is at 10^(e + p - 1); x keeps down to 10^xd.e.
    let top = id.e + p as i32 - 1;
    let survive = (top - xd.e + 1).clamp(0, p as i32) as u32;
    (kept.to_string(), lost.to_string(), survive)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_notes_two_cases() {
        // Notes Example 1.3, 6 digits, x ~ 1: dt = 1e-3 keeps 0.00yyyy | yy,
        // dt = 1e-5 keeps 0.0000yy | yyyy.
        let (kept, lost, n) = super::split_increment(6, 1.23456, 1.23456e-3);
        assert_eq!((kept.as_str(), lost.as_str(), n), ("0.00123", "456", 3));
        let (kept, lost, n) = super::split_increment(6, 1.23456, 1.23456e-5);
        assert_eq!((kept.as_str(), lost.as_str(), n), ("0.00001", "23456", 1));
    }
}
