//! Clipping in data coordinates, so nothing is drawn outside a plot.

/// x range and y range.
pub type Bounds = ((f64, f64), (f64, f64));

/// Splits a polyline at non-finite points and clips each piece to the
/// bounds (Liang-Barsky).
pub fn clip_polyline(points: &[(f64, f64)], bounds: Bounds) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let clipped = if finite(&a) && finite(&b) {
            clip_segment(a, b, bounds)
        } else {
            None
        };
        match clipped {
            Some((ca, cb)) => {
                if current.last() != Some(&ca) {
                    if current.len() > 1 {
                        out.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(ca);
                }
                current.push(cb);
            }
            None => {
                if current.len() > 1 {
                    out.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() > 1 {
        out.push(current);
    }
    out
}

fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    ((x0, x1), (y0, y1)): Bounds,
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-dx, a.0 - x0),
        (dx, x1 - a.0),
        (-dy, a.1 - y0),
        (dy, y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then_some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

/// A rectangle [x0, y0, x1, y1] cut to the bounds; None if nothing is left
/// or it is not finite.
pub fn clip_rect(r: [f64; 4], ((x0, x1), (y0, y1)): Bounds) -> Option<[f64; 4]> {
    let (a0, a1) = (r[0].min(r[2]).max(x0), r[0].max(r[2]).min(x1));
    let (b0, b1) = (r[1].min(r[3]).max(y0), r[1].max(r[3]).min(y1));
    (r.iter().all(|v| v.is_finite()) && a0 < a1 && b0 < b1).then_some([a0, b0, a1, b1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_cuts_at_the_bounds_and_breaks_at_nan() {
        let b = ((0.0, 1.0), (0.0, 1.0));
        let pts = [
            (-1.0, 0.5),
            (0.5, 0.5),
            (f64::NAN, 0.0),
            (0.2, 0.2),
            (0.4, 0.4),
            (2.0, 2.0),
        ];
        let segs = clip_polyline(&pts, b);
        assert_eq!(segs.len(), 2);
        assert_eq!(segs[0], vec![(0.0, 0.5), (0.5, 0.5)]);
        assert_eq!(segs[1], vec![(0.2, 0.2), (0.4, 0.4), (1.0, 1.0)]);
    }

    #[test]
    fn rectangles_are_cut_and_empty_ones_dropped() {
        let b = ((0.0, 1.0), (0.0, 1.0));
        assert_eq!(
            clip_rect([-1.0, 0.5, 0.5, 2.0], b),
            Some([0.0, 0.5, 0.5, 1.0])
        );
        assert_eq!(clip_rect([2.0, 0.0, 3.0, 1.0], b), None);
        assert_eq!(clip_rect([0.0, f64::NAN, 1.0, 1.0], b), None);
    }
}
