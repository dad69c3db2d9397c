//! The order of a convergence sweep: where on a grid of halving dt the
//! errors fall at one slope, and why there is no fit where they do not.

use crate::numerics::fit::log_log_slope;

/// Errors the order may be fitted to: below 1e-11 round-off takes over;
/// an error of order one (the size of the states) has lost the orbit.
pub const FIT_BAND: (f64, f64) = (1e-11, 1.0);
/// Successive errors a fit needs at one slope.
pub const MIN_FIT_POINTS: usize = 3;
/// How far the two local slopes of the fitted points may differ: where
/// they agree, the error is asymptotic (C dt^p).
pub const SLOPE_TOLERANCE: f64 = 0.05;

/// The order of (dt, error) points on a grid of halving dt (coarse
/// first; an infinite error is a run that failed, NaN one not made): the
/// least-squares slope over the finest three successive errors inside the
/// fit band and above the round-off floor that fall at one slope, their
/// two local slopes agreeing within [`SLOPE_TOLERANCE`]. Coarser errors are
/// pre-asymptotic; finer ones can be at round-off (or, without an exact
/// solution, at the reference's own error). (order, points used), or why
/// there is no fit.
pub fn fit_order(points: &[(f64, f64)]) -> Result<(f64, usize), String> {
    let (lo, hi) = FIT_BAND;
    let failed = points.iter().filter(|p| p.1 == f64::INFINITY).count();
    let Some(&(finest_dt, finest_error)) = points.iter().rev().find(|p| p.1.is_finite()) else {
        return Err(format!("no fit: no run gave an error ({failed} failed)"));
    };
    let points = above_round_off(points);
    let settled = (0..points.len())
        .rev()
        .filter_map(|k| triple(points, k))
        .find(|(_, s)| one_slope(s));
    if let Some((t, _)) = settled {
        return Ok((log_log_slope(t), t.len()));
    }
    let who = if failed > 0 {
        format!("{failed} of the runs failed (diverged or did not converge), and the other errors")
    } else {
        "the errors".into()
    };
    Err(if finest_error >= hi {
        format!("no fit: {who} are still pre-asymptotic (above {hi}) down to dt = {finest_dt:.3e}")
    } else if points.iter().all(|p| !in_fit_band(p.1)) && finest_error <= lo {
        format!("no fit: every error is below {lo:e}, at round-off")
    } else if let Some((t, s)) = (0..points.len()).rev().find_map(|k| triple(points, k)) {
        let (a, b, at) = (s[0], s[1], t[2].0);
        if a > 0.0 && b > 0.0 && a.min(b) > 0.5 * a.max(b) {
            format!("no fit: {who} are still pre-asymptotic (local slopes {a:.2} and {b:.2} down to dt = {at:.3e}, not one slope within {SLOPE_TOLERANCE})")
        } else {
            format!("no fit: {who} scatter at the finest dt (local slopes {a:.2} and {b:.2} down to dt = {at:.3e}): round-off, or the reference's own error")
        }
    } else {
        format!("no fit: {who} give no {MIN_FIT_POINTS} successive points between {lo:e} and {hi}")
    })
}

/// The points above the round-off floor. Where the errors reach a smallest
/// value and then grow again as dt shrinks, that smallest error is the
/// floor (round-off, or the reference's own error): only coarser points
/// ten times above it count, as on the round-off scene's U-curve. Errors
/// that fall to the finest dt show no floor.
fn above_round_off(points: &[(f64, f64)]) -> &[(f64, f64)] {
    let finite = |p: &&(f64, f64)| p.1.is_finite();
    let Some((m, min)) = points
        .iter()
        .enumerate()
        .filter(|(_, p)| finite(p))
        .min_by(|a, b| a.1 .1.total_cmp(&b.1 .1))
    else {
        return points;
    };
    if points[m + 1..].iter().filter(finite).count() == 0 {
        return points;
    }
    let end = points[..m]
        .iter()
        .rposition(|p| p.1 > 10.0 * min.1)
        .map_or(0, |k| k + 1);
    &points[..end]
}

/// Three successive points and their two local slopes.
type Triple<'a> = (&'a [(f64, f64)], Vec<f64>);

/// Points k, k+1, k+2 if all are in the fit band, with their two local slopes.
fn triple(points: &[(f64, f64)], k: usize) -> Option<Triple<'_>> {
    let t = points.get(k..k + MIN_FIT_POINTS)?;
    if !t.iter().all(|p| in_fit_band(p.1)) {
        return None;
    }
    Some((t, t.windows(2).map(|w| local_slope(w[0], w[1])).collect()))
}

/// Positive local slopes within SLOPE_TOLERANCE of each other.
fn one_slope(s: &[f64]) -> bool {
    let spread = s.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - s.iter().copied().fold(f64::INFINITY, f64::min);
    s.iter().all(|v| *v > 0.0) && spread <= SLOPE_TOLERANCE
}

/// True once the finest three errors in the band fall at one slope: finer
/// points would not change the fit.
pub fn settled_at_the_finest(points: &[(f64, f64)]) -> bool {
    (0..points.len())
        .rev()
        .find_map(|k| triple(points, k))
        .is_some_and(|(_, s)| one_slope(&s))
}

fn local_slope(a: (f64, f64), b: (f64, f64)) -> f64 {
    libm::log(a.1 / b.1) / libm::log(a.0 / b.0)
}

/// True for an error the order is fitted to.
pub fn in_fit_band(e: f64) -> bool {
    e > FIT_BAND.0 && e < FIT_BAND.1
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Errors C dt^p (1 + a dt) on a grid from dt = 0.5, halving, with a
    /// round-off floor added.
    fn grid(p: f64, a: f64, floor: f64, n: usize) -> Vec<(f64, f64)> {
        (0..n)
            .map(|k| {
                let dt = 0.5 / (1u64 << k) as f64;
                (
                    dt,
                    dt.powf(p) * (1.0 + a * dt) + floor * (k as f64).sin().abs(),
                )
            })
            .collect()
    }

    #[test]
    fn the_order_is_read_where_the_slopes_settle_before_round_off() {
        let (order, used) = fit_order(&grid(4.0, 5.0, 0.0, 10)).unwrap();
        assert!((order - 4.0).abs() < 0.05 && used == 3, "{order}");
        // Round-off scatters the finest errors: the fit is made above it.
        let (order, _) = fit_order(&grid(2.0, 0.0, 1e-14, 16)).unwrap();
        assert!((order - 2.0).abs() < 0.02, "{order}");
        // Errors still drifting by more than the tolerance per halving.
        let drifting: Vec<(f64, f64)> = (0..10)
            .map(|k| {
                (
                    0.5 / (1u64 << k) as f64,
                    0.1 * 0.2f64.powi(k) * 1.3f64.powi(k * k),
                )
            })
            .collect();
        let why = fit_order(&drifting).unwrap_err();
        assert!(why.contains("pre-asymptotic"), "{why}");
        let big = fit_order(&[(0.1, 5.0), (0.05, 3.0), (0.025, 2.0)]).unwrap_err();
        assert!(big.contains("above 1"), "{big}");
        let failed = fit_order(&[(0.1, f64::INFINITY), (0.05, f64::INFINITY)]).unwrap_err();
        assert!(failed.contains("2 failed"), "{failed}");
    }
}
