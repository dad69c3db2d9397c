//! The U-curve sweep of the round-off scene: for every curve (scheme, and
//! with or without compensation) and every dt, the RMS error over a few
//! jittered dt, run in resumable chunks so a page stays responsive.

use crate::roundoff::oscillator::{global_error, Scheme, Stepper};
use crate::roundoff::ucurve::{analyse, dts, Analysis, JITTER};
use crate::roundoff::Precision;
use crate::scenes::Series;
use std::collections::VecDeque;

/// Steps a run takes between looks at the clock.
const CHUNK: u64 = 20_000;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Curve {
    pub scheme: Scheme,
    pub kahan: bool,
}

impl Curve {
    pub fn name(&self) -> String {
        format!(
            "{}{}",
            self.scheme.name(),
            if self.kahan { "_kahan" } else { "" }
        )
    }

    pub fn label(&self) -> String {
        format!(
            "{}{}",
            self.scheme.label(),
            if self.kahan { ", Kahan" } else { "" }
        )
    }
}

pub struct Sweep {
    precision: Precision,
    pub t_final: f64,
    pub curves: Vec<Curve>,
    pub dts: Vec<f64>,
    /// Sum of squared errors and count, per curve and dt.
    sums: Vec<Vec<(f64, u32)>>,
    jobs: VecDeque<(usize, usize, usize)>,
    active: Option<(usize, usize, Box<dyn Stepper>)>,
    total: usize,
}

impl Sweep {
    pub fn plan(precision: Precision, schemes: &[Scheme], kahan: bool, t_final: f64) -> Self {
        let mut curves = Vec::new();
        for &scheme in schemes {
            curves.push(Curve {
                scheme,
                kahan: false,
            });
            // Kahan applies to the x + dt u and u - dt x updates, which the
            // position form does not have.
            if kahan && scheme != Scheme::PositionVerlet {
                curves.push(Curve {
                    scheme,
                    kahan: true,
                });
            }
        }
        let dts = dts();
        let mut jobs = VecDeque::new();
        for k in 0..dts.len() {
            for c in 0..curves.len() {
                for j in 0..JITTER.len() {
                    jobs.push_back((c, k, j));
                }
            }
        }
        Sweep {
            precision,
            t_final,
            sums: vec![vec![(0.0, 0); dts.len()]; curves.len()],
            curves,
            dts,
            total: jobs.len(),
            jobs,
            active: None,
        }
    }

    pub fn done(&self) -> bool {
        self.jobs.is_empty() && self.active.is_none()
    }

    pub fn progress(&self) -> f64 {
        if self.total == 0 {
            1.0
        } else {
            1.0 - (self.jobs.len() + self.active.is_some() as usize) as f64 / self.total as f64
        }
    }

    pub fn work(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> Option<f64> {
        if self.done() {
            return None;
        }
        let begin = clock();
        while !self.done() && clock() - begin < budget_ms {
            match self.active.take() {
                Some((c, k, mut run)) => {
                    if run.advance(CHUNK) {
                        let e = global_error(run.as_ref());
                        let s = &mut self.sums[c][k];
                        *s = (s.0 + e * e, s.1 + 1);
                    } else {
                        self.active = Some((c, k, run));
                    }
                }
                None => {
                    if let Some((c, k, j)) = self.jobs.pop_front() {
                        let dt = self.dts[k] * JITTER[j];
                        let steps = (self.t_final / dt).round().max(1.0) as u64;
                        let curve = self.curves[c];
                        let run = self.precision.run(
                            curve.scheme,
                            curve.kahan,
                            self.t_final / steps as f64,
                            steps,
                        );
                        self.active = Some((c, k, run));
                    }
                }
            }
        }
        (!self.done()).then(|| self.progress())
    }

    /// (dt, RMS error) of curve c, where measured.
    pub fn points(&self, c: usize) -> Vec<(f64, f64)> {
        self.dts
            .iter()
            .zip(&self.sums[c])
            .filter(|(_, (_, n))| *n == JITTER.len() as u32)
            .map(|(d, (s, n))| (*d, libm::sqrt(s / *n as f64)))
            .collect()
    }

    pub fn analysis(&self, c: usize) -> Analysis {
        analyse(
            &self.points(c),
            self.curves[c].scheme.order(),
            self.precision,
            self.t_final,
        )
    }

    /// Error without compensation over error with it, at the smallest dt.
    pub fn kahan_gain(&self, scheme: Scheme) -> Option<f64> {
        let find = |kahan: bool| {
            self.curves
                .iter()
                .position(|c| c.scheme == scheme && c.kahan == kahan)
        };
        let (plain, comp) = (self.points(find(false)?), self.points(find(true)?));
        let (a, b) = (plain.last()?, comp.last()?);
        (a.0 == b.0).then(|| a.1 / b.1)
    }

    pub fn observables(&self) -> Vec<(String, String, f64)> {
        let mut out = vec![(
            "sweep_progress".into(),
            "U-curve sweep progress".into(),
            self.progress(),
        )];
        if !self.done() {
            return out;
        }
        for (c, curve) in self.curves.iter().enumerate() {
            let a = self.analysis(c);
            let (n, l) = (curve.name(), curve.label());
            out.push((
                format!("best_dt_{n}"),
                format!("{l}: best dt (measured)"),
                a.best_dt,
            ));
            out.push((
                format!("best_error_{n}"),
                format!("{l}: smallest error"),
                a.best_error,
            ));
            out.push((
                format!("predicted_best_dt_{n}"),
                format!("{l}: best dt (worst-case estimate)"),
                a.predicted_best_dt,
            ));
            out.push((
                format!("truncation_slope_{n}"),
                format!("{l}: truncation slope"),
                a.truncation_slope,
            ));
            out.push((
                format!("roundoff_slope_{n}"),
                format!("{l}: round-off slope"),
                a.roundoff_slope,
            ));
        }
        for s in [Scheme::Euler, Scheme::Leapfrog] {
            if let Some(g) = self.kahan_gain(s) {
                out.push((
                    format!("kahan_gain_{}", s.name()),
                    format!("{}: Kahan gain at the smallest dt", s.label()),
                    g,
                ));
            }
        }
        out
    }

    pub fn series(&self) -> Vec<Series> {
        let mut columns = vec!["dt".to_string()];
        columns.extend(self.curves.iter().map(|c| format!("{}_error", c.name())));
        let rows = (0..self.dts.len())
            .map(|k| {
                let mut row = vec![self.dts[k]];
                for c in 0..self.curves.len() {
                    let (s, n) = self.sums[c][k];
                    row.push(if n == JITTER.len() as u32 {
                        libm::sqrt(s / n as f64)
                    } else {
                        f64::NAN
                    });
                }
                row
            })
            .collect();
        vec![Series {
            name: "ucurve".into(),
            columns,
            rows,
        }]
    }
}
