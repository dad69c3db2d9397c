//! The U-curve: global error at a fixed final time against dt, where the
//! truncation branch (slope = order) meets the round-off branch (error
//! growing like 1/dt). Each point is the RMS error over a few dt a few
//! percent apart: rounding errors are deterministic in dt's digits, and a
//! single dt gives a jagged curve.

use super::oscillator::global_error;
use super::Precision;
use crate::integrators::Scheme;
use crate::numerics::fit::log_log_slope;

/// dt = 10^(-k/4) for k in this range: 1e-1 down to 1e-6.
pub const QUARTER_DECADES: std::ops::RangeInclusive<u32> = 4..=24;
/// Relative offsets of the dt values averaged at each point.
pub const JITTER: [f64; 4] = [1.0, 1.07, 1.15, 1.23];

/// The dt values of the curve.
pub fn dts() -> Vec<f64> {
    QUARTER_DECADES
        .map(|k| libm::pow(10.0, -(k as f64) / 4.0))
        .collect()
}

/// The steps of jittered run j at dt: the run is t_final / steps long.
pub fn jittered_steps(dt: f64, j: usize, t_final: f64) -> u64 {
    (t_final / (dt * JITTER[j])).round().max(1.0) as u64
}

/// One point: RMS over JITTER of the error at t_final (steps = t_final/dt);
/// None for a scheme the round-off library does not write.
pub fn point(
    precision: Precision,
    scheme: Scheme,
    kahan: bool,
    dt: f64,
    t_final: f64,
) -> Option<f64> {
    let mut sq = 0.0;
    for j in 0..JITTER.len() {
        let steps = jittered_steps(dt, j, t_final);
        let mut r = precision.run(scheme, kahan, t_final / steps as f64, steps)?;
        r.advance(u64::MAX);
        sq += global_error(r.as_ref()).powi(2);
    }
    Some(libm::sqrt(sq / JITTER.len() as f64))
}

/// What a measured curve says (None: too few points for it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Analysis {
    /// The dt of the smallest error.
    pub best_dt: f64,
    pub best_error: f64,
    /// Slope of the truncation branch: dt > best_dt, error at least 10x the
    /// round-off floor (the best error) and below 0.1; points used.
    pub truncation_slope: Option<f64>,
    pub truncation_points: usize,
    /// Slope of the points between 4 x the stagnation step and best_dt.
    pub roundoff_slope: Option<f64>,
    pub roundoff_points: usize,
    /// The best dt predicted by the worst-case model E = C dt^p + N u with
    /// N = t_final / dt steps each losing u, C from the truncation branch:
    /// dt* = (t_final u / (p C))^(1 / (p + 1)). A bound: rounding errors
    /// partly cancel, so the measured best dt is smaller.
    pub predicted_best_dt: Option<f64>,
}

/// Below this dt an increment dt u (|u| <= 1) is under half an ulp of an
/// O(1) x and is lost whole: the curve leaves the 1/dt model (stagnation).
pub fn stagnation_dt(precision: Precision) -> f64 {
    precision.unit_roundoff()
}

pub fn analyse(points: &[(f64, f64)], order: u32, precision: Precision, t_final: f64) -> Analysis {
    let finite: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(_, e)| e.is_finite() && *e > 0.0)
        .collect();
    let (best_dt, best_error) =
        finite.iter().copied().fold(
            (f64::NAN, f64::INFINITY),
            |b, p| if p.1 < b.1 { p } else { b },
        );
    let truncation: Vec<(f64, f64)> = finite
        .iter()
        .copied()
        .filter(|(d, e)| *d > best_dt && *e > 10.0 * best_error && *e < 0.1)
        .collect();
    let stag = stagnation_dt(precision);
    let roundoff: Vec<(f64, f64)> = finite
        .iter()
        .copied()
        .filter(|(d, _)| *d > 4.0 * stag && *d < best_dt)
        .collect();
    let slope = |pts: &[(f64, f64)]| (pts.len() >= 2).then(|| log_log_slope(pts));
    // C from the truncation branch: the mean of e / dt^p over it.
    let c = truncation
        .iter()
        .map(|(d, e)| e / libm::pow(*d, order as f64))
        .sum::<f64>()
        / truncation.len().max(1) as f64;
    let u = precision.unit_roundoff();
    let predicted = libm::pow(t_final * u / (order as f64 * c), 1.0 / (order as f64 + 1.0));
    Analysis {
        best_dt,
        best_error,
        truncation_slope: slope(&truncation),
        truncation_points: truncation.len(),
        roundoff_slope: slope(&roundoff),
        roundoff_points: roundoff.len(),
        predicted_best_dt: (!truncation.is_empty() && predicted.is_finite()).then_some(predicted),
    }
}
