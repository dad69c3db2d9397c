//! The error of the smoothed particle approximation (notes eq. 45) against
//! the core size eps at fixed ratios h / eps, as resumable work: eq. 46's
//! bound C1 eps^r + C2 (h/eps)^m eps shows as slope r while the particles
//! overlap (h/eps small) and a breakdown once h/eps passes 1.

use super::approximation::{l2_error_1d, l2_from_squares_2d, squared_error_rows_2d, Smoothing};
use crate::numerics::fit::log_log_slope;
use crate::work::Sliced;

crate::choice_enum! {
    /// The fields the particles carry, u(x) in 1-D and u(|x|) in 2-D.
    pub enum TestFunction {
        Bump = ("bump", "Gaussian bump e^(-4|x|^2)"),
        Sine = ("sine", "sine sin(pi x)"),
        Kink = ("kink", "kink max(0, 1 - |x|)"),
    }
}

impl TestFunction {
    pub fn at(self, x: f64) -> f64 {
        match self {
            TestFunction::Bump => libm::exp(-4.0 * x * x),
            TestFunction::Sine => libm::sin(std::f64::consts::PI * x),
            TestFunction::Kink => (1.0 - x.abs()).max(0.0),
        }
    }

    /// u(|x|) in 2-D.
    pub fn radial(self, x: f64, y: f64) -> f64 {
        self.at(libm::hypot(x, y))
    }
}

/// h/eps ratios of the sweep, and its core sizes.
pub const RATIOS: [f64; 4] = [0.25, 0.5, 1.0, 2.0];
pub const SWEEP_EPS: [f64; 9] = [0.5, 0.35, 0.25, 0.18, 0.125, 0.09, 0.0625, 0.045, 0.03];
/// The error is measured over [-WINDOW, WINDOW]^d.
pub const WINDOW: f64 = 1.5;
/// Probes of the error integral: along the line, and per side in 2-D.
pub const PROBES_1D: usize = 300;
pub const PROBES_2D: usize = 24;
/// The order is fitted to the overlapping curve (h/eps = RATIOS[0]) at the
/// smallest core sizes, from this index of SWEEP_EPS on (the smoothing
/// term of eq. 46 dominates there).
const FIT_FROM: usize = 3;

pub struct ErrorSweep {
    u: TestFunction,
    /// The mollifier and convention; eps is set per point.
    smoothing: Smoothing,
    dimension: u32,
    /// L2 errors, [ratio][eps], NaN until computed.
    pub errors: Vec<Vec<f64>>,
    next: usize,
    /// In 2-D: the probe rows summed so far of the point under way, and
    /// their squared error.
    rows: (usize, f64),
}

impl ErrorSweep {
    pub fn new(u: TestFunction, smoothing: Smoothing, dimension: u32) -> Self {
        ErrorSweep {
            u,
            smoothing,
            dimension,
            errors: vec![vec![f64::NAN; SWEEP_EPS.len()]; RATIOS.len()],
            next: 0,
            rows: (0, 0.0),
        }
    }

    fn total() -> usize {
        RATIOS.len() * SWEEP_EPS.len()
    }

    pub fn done(&self) -> bool {
        self.next >= Self::total()
    }

    pub fn dimension(&self) -> u32 {
        self.dimension
    }

    /// The L2 error at spacing h and core eps, in the sweep's dimension.
    pub fn error_at(&self, h: f64, eps: f64) -> f64 {
        let s = Smoothing {
            eps,
            ..self.smoothing
        };
        let u = self.u;
        if self.dimension == 2 {
            let all = 0..PROBES_2D;
            let sum = squared_error_rows_2d(&|x, y| u.radial(x, y), s, h, (WINDOW, PROBES_2D), all);
            l2_from_squares_2d(sum, WINDOW, PROBES_2D)
        } else {
            l2_error_1d(&|x| u.at(x), s, h, WINDOW, PROBES_1D)
        }
    }

    /// The slope of the error against eps at h/eps = RATIOS[0], once done.
    pub fn fitted_order(&self) -> Option<f64> {
        let pts: Vec<(f64, f64)> = SWEEP_EPS
            .iter()
            .copied()
            .zip(self.errors[0].iter().copied())
            .skip(FIT_FROM)
            .collect();
        self.done()
            .then(|| log_log_slope(&pts))
            .filter(|s| s.is_finite())
    }
}

impl Sliced for ErrorSweep {
    fn piece(&mut self, _clock: &dyn Fn() -> f64) -> bool {
        if self.done() {
            return false;
        }
        let (r, e) = (self.next / SWEEP_EPS.len(), self.next % SWEEP_EPS.len());
        let eps = SWEEP_EPS[e];
        let h = RATIOS[r] * eps;
        if self.dimension != 2 {
            self.errors[r][e] = self.error_at(h, eps);
            self.next += 1;
            return true;
        }
        // 2-D: one probe row per piece (a point at h/eps = 0.25 sums ~25,000
        // particles per probe for the algebraic kernel).
        let s = Smoothing {
            eps,
            ..self.smoothing
        };
        let u = self.u;
        let (row, sum) = self.rows;
        let add = squared_error_rows_2d(
            &|x, y| u.radial(x, y),
            s,
            h,
            (WINDOW, PROBES_2D),
            row..row + 1,
        );
        self.rows = (row + 1, sum + add);
        if row + 1 == PROBES_2D {
            self.errors[r][e] = l2_from_squares_2d(self.rows.1, WINDOW, PROBES_2D);
            self.rows = (0, 0.0);
            self.next += 1;
        }
        true
    }

    fn progress(&self) -> f64 {
        self.next as f64 / Self::total() as f64
    }
}
