//! Axis ticks that fit: the finest "nice" step whose labels do not collide
//! at the axis's length in pixels, labels written with the decimals that
//! step needs, and ticks at exact multiples of the step (so 0 is 0, not
//! 2.12e-22).

/// A tick: its data value and its label.
#[derive(Clone, Debug, PartialEq)]
pub struct Tick {
    pub value: f64,
    pub label: String,
}

/// Ticks for [lo, hi] on an axis `length` pixels long. `extent(label)` is
/// the label's size along the axis in pixels; `gap` the least space
/// between neighbouring labels. `log10`: the data are log10 of the
/// quantity and labels are powers of ten.
pub fn ticks(
    lo: f64,
    hi: f64,
    length: f64,
    log10: bool,
    gap: f64,
    extent: &dyn Fn(&str) -> f64,
) -> Vec<Tick> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo || length <= 0.0 {
        return Vec::new();
    }
    let candidates = if log10 {
        log_candidates(lo, hi)
    } else {
        linear_candidates(lo, hi)
    };
    let per_px = length / (hi - lo);
    let fits = |t: &[Tick]| {
        t.windows(2).all(|w| {
            let d = (w[1].value - w[0].value) * per_px;
            d >= 0.5 * (extent(&w[0].label) + extent(&w[1].label)) + gap
        })
    };
    let mut fallback = Vec::new();
    for set in candidates {
        if set.len() < 2 {
            if fallback.is_empty() {
                fallback = set;
            }
            continue;
        }
        if fits(&set) {
            return set;
        }
        fallback = set;
    }
    // Nothing fits with two or more ticks: keep the coarsest set's first tick.
    fallback.truncate(1);
    fallback
}

/// Steps 1, 2, 5 x 10^k from fine to coarse, each with its ticks.
fn linear_candidates(lo: f64, hi: f64) -> Vec<Vec<Tick>> {
    let span = hi - lo;
    let top = libm::floor(libm::log10(span)) as i32 + 1;
    let mut out = Vec::new();
    for k in (top - 3)..=(top + 1) {
        for m in [1.0, 2.0, 5.0] {
            let step = m * libm::pow(10.0, k as f64);
            let set = linear_ticks(lo, hi, step);
            if set.len() <= 12 {
                out.push(set);
            }
        }
    }
    out
}

fn linear_ticks(lo: f64, hi: f64, step: f64) -> Vec<Tick> {
    let first = libm::ceil(lo / step - 1e-9) as i64;
    let last = libm::floor(hi / step + 1e-9) as i64;
    if last < first || last - first > 40 {
        return Vec::new();
    }
    let format = LinearFormat::new(lo, hi, step);
    (first..=last)
        .map(|k| {
            let value = k as f64 * step;
            Tick {
                value,
                label: format.label(value),
            }
        })
        .collect()
}

/// How a linear axis writes its numbers: fixed decimals, or a mantissa and
/// exponent when the values are very large or the step very small.
struct LinearFormat {
    decimals: usize,
    scientific: Option<usize>,
}

impl LinearFormat {
    fn new(lo: f64, hi: f64, step: f64) -> Self {
        let big = lo.abs().max(hi.abs());
        let step_exp = libm::floor(libm::log10(step) + 1e-9) as i32;
        // Exact multiples of 2 and 5 need no more digits than the step's exponent.
        let decimals = (-step_exp).max(0) as usize;
        let scientific = (big >= 1e5 || step_exp < -4).then(|| {
            let big_exp = libm::floor(libm::log10(big.max(step))) as i32;
            (big_exp - step_exp).clamp(0, 8) as usize
        });
        LinearFormat {
            decimals,
            scientific,
        }
    }

    fn label(&self, v: f64) -> String {
        if v == 0.0 {
            return "0".into();
        }
        let s = match self.scientific {
            Some(digits) => {
                let s = format!("{v:.digits$e}");
                return tidy_exponent(&s);
            }
            None => format!("{v:.*}", self.decimals),
        };
        if s == "-0" {
            "0".into()
        } else {
            s
        }
    }
}

/// "1.50e-5" -> "1.5e-5"; "2.00e0" -> "2".
fn tidy_exponent(s: &str) -> String {
    let Some((mantissa, exp)) = s.split_once('e') else {
        return s.to_string();
    };
    let m = if mantissa.contains('.') {
        mantissa.trim_end_matches('0').trim_end_matches('.')
    } else {
        mantissa
    };
    if exp == "0" {
        m.to_string()
    } else {
        format!("{m}e{exp}")
    }
}

/// Decades every 1, 2, 5, 10... then, for short spans, 1-2-5 and 1..9 per
/// decade, from fine to coarse.
fn log_candidates(lo: f64, hi: f64) -> Vec<Vec<Tick>> {
    let mut out = Vec::new();
    for mantissas in [
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0][..],
        &[1.0, 2.0, 5.0],
    ] {
        let set = sub_decade_ticks(lo, hi, mantissas);
        if set.len() <= 12 {
            out.push(set);
        }
    }
    for every in [1, 2, 5, 10, 20, 50, 100] {
        let first = libm::ceil(lo / every as f64 - 1e-9) as i64 * every;
        let last = libm::floor(hi + 1e-9) as i64;
        let set: Vec<Tick> = (first..=last)
            .step_by(every as usize)
            .map(|k| Tick {
                value: k as f64,
                label: format!("1e{k}"),
            })
            .collect();
        if set.len() <= 12 {
            out.push(set);
        }
    }
    out
}

fn sub_decade_ticks(lo: f64, hi: f64, mantissas: &[f64]) -> Vec<Tick> {
    let (k0, k1) = (libm::floor(lo) as i64, libm::ceil(hi) as i64);
    if k1 - k0 > 3 {
        return Vec::new();
    }
    let mut out = Vec::new();
    for k in k0..=k1 {
        for &m in mantissas {
            let value = libm::log10(m) + k as f64;
            if value >= lo - 1e-9 && value <= hi + 1e-9 {
                let label = if m == 1.0 {
                    format!("1e{k}")
                } else {
                    format!("{m}e{k}")
                };
                out.push(Tick { value, label });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(t: &[Tick]) -> Vec<&str> {
        t.iter().map(|t| t.label.as_str()).collect()
    }

    /// Labels 7 pixels per character.
    fn chars(s: &str) -> f64 {
        7.0 * s.len() as f64
    }

    #[test]
    fn zero_is_exactly_zero_and_steps_are_nice() {
        let t = ticks(-0.3, 0.7, 400.0, false, 8.0, &chars);
        assert!(t.iter().any(|t| t.value == 0.0 && t.label == "0"));
        assert_eq!(
            labels(&t),
            ["-0.3", "-0.2", "-0.1", "0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7"]
        );
    }

    #[test]
    fn labels_never_collide_on_a_short_axis() {
        for len in [40.0, 80.0, 150.0, 300.0, 900.0] {
            for (lo, hi) in [(0.0, 1.0), (-2.5e-5, 3.1e-5), (1e5, 3e6), (0.123, 0.124)] {
                let t = ticks(lo, hi, len, false, 6.0, &chars);
                let per_px = len / (hi - lo);
                for w in t.windows(2) {
                    let d = (w[1].value - w[0].value) * per_px;
                    assert!(
                        d >= 0.5 * (chars(&w[0].label) + chars(&w[1].label)),
                        "{len} {lo} {hi} {:?}",
                        labels(&t)
                    );
                }
                let distinct: std::collections::BTreeSet<&str> = labels(&t).into_iter().collect();
                assert_eq!(distinct.len(), t.len(), "repeated label: {:?}", labels(&t));
            }
        }
    }

    #[test]
    fn small_steps_use_exponents() {
        let t = ticks(-2.5e-5, 3.1e-5, 600.0, false, 6.0, &chars);
        assert!(labels(&t).contains(&"2e-5"), "{:?}", labels(&t));
        let t = ticks(1e5, 3e6, 600.0, false, 6.0, &chars);
        assert!(labels(&t).contains(&"1e6"), "{:?}", labels(&t));
    }

    #[test]
    fn log_axes_label_decades_and_thin_them() {
        let t = ticks(-12.0, 0.0, 600.0, true, 6.0, &chars);
        assert_eq!(t.first().map(|t| t.label.as_str()), Some("1e-12"));
        let short = ticks(-12.0, 0.0, 120.0, true, 6.0, &chars);
        assert!(
            short.len() < t.len() && short.len() >= 2,
            "{:?}",
            labels(&short)
        );
        let narrow = ticks(-3.4, -3.1, 300.0, true, 6.0, &chars);
        assert!(narrow.len() >= 2, "{:?}", labels(&narrow));
    }
}
