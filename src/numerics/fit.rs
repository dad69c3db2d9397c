//! Least-squares fits, for measured orders and drifts.

/// Slope and intercept of the least-squares line through (x, y).
pub fn line(points: &[(f64, f64)]) -> (f64, f64) {
    let n = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    let slope = if sxx > 0.0 { sxy / sxx } else { f64::NAN };
    (slope, my - slope * mx)
}

/// The slope of log10(y) against log10(x): a measured order.
pub fn log_log_slope(points: &[(f64, f64)]) -> f64 {
    let logs: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| *x > 0.0 && *y > 0.0)
        .map(|(x, y)| (libm::log10(*x), libm::log10(*y)))
        .collect();
    if logs.len() < 2 {
        return f64::NAN;
    }
    line(&logs).0
}

#[cfg(test)]
mod tests {
    #[test]
    fn recovers_a_power_law() {
        let pts: Vec<(f64, f64)> = (1..10)
            .map(|k| (k as f64, 3.0 * (k as f64).powi(4)))
            .collect();
        assert!((super::log_log_slope(&pts) - 4.0).abs() < 1e-12);
        let (s, c) = super::line(&[(0.0, 1.0), (1.0, 3.0), (2.0, 5.0)]);
        assert!((s - 2.0).abs() < 1e-15 && (c - 1.0).abs() < 1e-15);
    }
}
