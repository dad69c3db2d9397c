//! Axis ranges from data that never degenerate: a linear range padded
//! around the finite values, and whole decades for log10 data. A constant
//! series (one sample at load, a conserved quantity to round-off) gets a
//! span of its own size instead of one at round-off level, which would
//! print ticks like "5.00e-1" seven times or "2.12e-22" where 0 belongs.

use super::figure::finite_range;

/// A spread below this fraction of the values' size is round-off: the
/// series is drawn as the constant it is.
pub const ROUND_OFF_SPREAD: f64 = 1e-9;

/// [min, max] of the finite values widened by `pad` of the span on each
/// side; `fallback` if there is none. A constant c (or a spread at
/// round-off level) gets c ± 10% of |c|, or ± 1 for c = 0.
pub fn padded(values: impl IntoIterator<Item = f64>, pad: f64, fallback: (f64, f64)) -> (f64, f64) {
    padded_at_least(values, pad, 0.0, fallback)
}

/// As [`padded`], with a span of at least `min_span` (centred on the data):
/// a quantity that is conserved shows its fluctuation only once that is
/// larger than what the reader is told to expect.
pub fn padded_at_least(
    values: impl IntoIterator<Item = f64>,
    pad: f64,
    min_span: f64,
    fallback: (f64, f64),
) -> (f64, f64) {
    let Some((lo, hi)) = finite_range(values) else {
        return fallback;
    };
    let size = lo.abs().max(hi.abs());
    let (mid, mut half) = (0.5 * (lo + hi), 0.5 * (hi - lo) * (1.0 + 2.0 * pad));
    if hi - lo <= ROUND_OFF_SPREAD * size {
        half = if size > 0.0 { 0.1 * size } else { 1.0 };
    }
    half = half.max(0.5 * min_span);
    (mid - half, mid + half)
}

/// Whole decades around finite log10 data: [floor(min), ceil(max)], at
/// least one decade wide, and no lower than `floor` (errors below 1e-17
/// are round-off in f64); `fallback` if there is nothing finite.
pub fn decades(
    values: impl IntoIterator<Item = f64>,
    floor: f64,
    fallback: (f64, f64),
) -> (f64, f64) {
    let Some((lo, hi)) = finite_range(values) else {
        return fallback;
    };
    let lo = libm::floor(lo).max(floor);
    let hi = libm::ceil(hi).max(lo + 1.0);
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_series_gets_a_span_of_its_own_size() {
        assert_eq!(padded([0.5, 0.5], 0.05, (0.0, 1.0)), (0.45, 0.55));
        assert_eq!(padded([0.0], 0.05, (0.0, 1.0)), (-1.0, 1.0));
        let (lo, hi) = padded([1.0 + 1e-15, 1.0 - 1e-15], 0.05, (0.0, 1.0));
        assert!((hi - lo - 0.2).abs() < 1e-12, "{lo} {hi}");
        assert_eq!(padded([1.0, 3.0], 0.5, (0.0, 1.0)), (0.0, 4.0));
        assert_eq!(padded([f64::NAN], 0.05, (2.0, 3.0)), (2.0, 3.0));
        assert_eq!(
            padded_at_least([0.0, 1e-9], 0.0, 2.0, (0.0, 1.0)),
            (-0.9999999995, 1.0000000005)
        );
    }

    #[test]
    fn decades_are_whole_and_at_least_one_wide() {
        assert_eq!(decades([-3.2, -1.5], -17.0, (0.0, 1.0)), (-4.0, -1.0));
        assert_eq!(decades([-20.0, -20.0], -17.0, (0.0, 1.0)), (-17.0, -16.0));
        assert_eq!(
            decades([f64::NEG_INFINITY], -17.0, (-3.0, 0.0)),
            (-3.0, 0.0)
        );
    }
}
