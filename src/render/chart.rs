//! Draws a [`Figure`] with plotters on any backend.

use super::{Axis, Figure, Item, Panel, Rgba};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Where a panel's plotting area landed, in backend pixels, with its data
/// ranges: what a pointer handler needs to turn a click into data.
#[derive(Clone, Debug, PartialEq)]
pub struct PanelLayout {
    pub id: &'static str,
    pub px: (i32, i32),
    pub py: (i32, i32),
    pub x: (f64, f64),
    pub y: (f64, f64),
}

impl PanelLayout {
    /// The data point under pixel (px, py), if it is inside the plotting area.
    pub fn to_data(&self, px: f64, py: f64) -> Option<(f64, f64)> {
        let (x0, x1) = (self.px.0 as f64, self.px.1 as f64);
        let (y0, y1) = (self.py.0 as f64, self.py.1 as f64);
        if px < x0 || px > x1 || py < y0 || py > y1 {
            return None;
        }
        let fx = (px - x0) / (x1 - x0);
        let fy = (y1 - py) / (y1 - y0);
        Some((
            self.x.0 + fx * (self.x.1 - self.x.0),
            self.y.0 + fy * (self.y.1 - self.y.0),
        ))
    }
}

/// Draws every panel. `scale` multiplies fonts, margins and line widths
/// (the device pixel ratio in the browser).
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    scale: f64,
) -> Result<Vec<PanelLayout>, String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (w, h) = root.dim_in_pixel();
    fig.panels
        .iter()
        .map(|p| {
            let [fx0, fy0, fx1, fy1] = p.frame;
            let area = root.clone().shrink(
                ((fx0 * w as f64) as u32, (fy0 * h as f64) as u32),
                (
                    ((fx1 - fx0) * w as f64) as u32,
                    ((fy1 - fy0) * h as f64) as u32,
                ),
            );
            draw_panel(&area, p, scale).map_err(|e| format!("panel {}: {e}", p.id))
        })
        .collect()
}

struct Margins {
    caption: u32,
    left: u32,
    bottom: u32,
    outer: u32,
}

fn margins(scale: f64) -> Margins {
    let s = |v: f64| (v * scale).round() as u32;
    Margins {
        caption: s(22.0),
        left: s(54.0),
        bottom: s(38.0),
        outer: s(8.0),
    }
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &Panel,
    scale: f64,
) -> Result<PanelLayout, String> {
    let m = margins(scale);
    let (aw, ah) = area.dim_in_pixel();
    let plot_w = aw.saturating_sub(m.left + 2 * m.outer).max(1) as f64;
    let plot_h = ah.saturating_sub(m.bottom + m.caption + 2 * m.outer).max(1) as f64;
    let (x, y) = if p.equal_aspect {
        equalise(&p.x, &p.y, plot_w, plot_h)
    } else {
        ((p.x.min, p.x.max), (p.y.min, p.y.max))
    };
    let font = |size: f64| ("sans-serif", size * scale).into_font();
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, font(14.0))
        .margin(m.outer)
        .x_label_area_size(m.bottom)
        .y_label_area_size(m.left)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(|e| e.to_string())?;
    let x_fmt = tick_formatter(&Axis {
        min: x.0,
        max: x.1,
        ..p.x.clone()
    });
    let y_fmt = tick_formatter(&Axis {
        min: y.0,
        max: y.1,
        ..p.y.clone()
    });
    if p.mesh {
        chart
            .configure_mesh()
            .x_desc(p.x.label.as_str())
            .y_desc(p.y.label.as_str())
            .label_style(font(11.0))
            .axis_desc_style(font(12.0))
            .light_line_style(RGBColor(235, 235, 235))
            .bold_line_style(RGBColor(215, 215, 215))
            .x_labels(7)
            .y_labels(7)
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .draw()
            .map_err(|e| e.to_string())?;
    }

    let bounds = (x, y);
    let mut legend = Vec::new();
    for item in &p.items {
        if let Some(entry) = draw_item(&mut chart, item, bounds, scale)? {
            legend.push(entry);
        }
    }
    draw_legend(&chart.plotting_area().strip_coord_spec(), &legend, scale)
        .map_err(|e| e.to_string())?;
    let (px, py) = chart.plotting_area().get_pixel_range();
    Ok(PanelLayout {
        id: p.id,
        px: (px.start, px.end),
        py: (py.start, py.end),
        x,
        y,
    })
}

type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;
type Bounds = ((f64, f64), (f64, f64));

/// A legend line: its text and the colour of its swatch.
type Entry = (String, RGBAColor);

/// Draws one item; its legend entry if it has a label.
fn draw_item<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    item: &Item,
    bounds: Bounds,
    scale: f64,
) -> Result<Option<Entry>, String> {
    let px = |v: u32| ((v as f64 * scale).round() as u32).max(1);
    let label = match item {
        Item::Rects {
            rects,
            color,
            label,
        } => {
            let style = color_of(*color).filled();
            chart
                .draw_series(
                    rects
                        .iter()
                        .map(|r| Rectangle::new([(r[0], r[1]), (r[2], r[3])], style)),
                )
                .map_err(|e| e.to_string())?;
            label.as_ref().map(|l| (l.clone(), color_of(*color)))
        }
        Item::Line {
            points,
            color,
            width,
            label,
        } => {
            let style = color_of(*color).stroke_width(px(*width));
            let segments = clip_polyline(points, bounds);
            chart
                .draw_series(segments.into_iter().map(|s| PathElement::new(s, style)))
                .map_err(|e| e.to_string())?;
            label.as_ref().map(|l| (l.clone(), color_of(*color)))
        }
        Item::Markers {
            points,
            color,
            size,
            label,
        } => {
            let style = color_of(*color).filled();
            let r = px(*size) as i32;
            let inside = points.iter().copied().filter(|&q| contains(bounds, q));
            chart
                .draw_series(inside.map(|q| Circle::new(q, r, style)))
                .map_err(|e| e.to_string())?;
            label.as_ref().map(|l| (l.clone(), color_of(*color)))
        }
        Item::Text { at, text, color } => {
            if contains(bounds, *at) {
                let font = ("sans-serif", 12.0 * scale)
                    .into_font()
                    .color(&color_of(*color));
                chart
                    .draw_series(std::iter::once(Text::new(text.clone(), *at, font)))
                    .map_err(|e| e.to_string())?;
            }
            None
        }
    };
    Ok(label)
}

/// The legend in the upper left corner of the plotting area: a swatch and
/// a line of text per entry on a translucent box. Drawn here rather than
/// by plotters' series labels, whose text measurement in a browser forces
/// a page layout per line; the backend's `estimate_text_size` is used.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
    scale: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    if entries.is_empty() {
        return Ok(());
    }
    let s = |v: f64| (v * scale).round() as i32;
    let font = TextStyle::from(("sans-serif", 11.0 * scale).into_font());
    let mut widest = 0;
    let mut line = 0;
    for (text, _) in entries {
        let (w, h) = area.estimate_text_size(text, &font)?;
        widest = widest.max(w as i32);
        line = line.max(h as i32);
    }
    let (pad, swatch) = (s(5.0), s(16.0));
    let line = line.max(s(12.0)) + s(2.0);
    let (x0, y0) = (s(6.0), s(6.0));
    let x1 = x0 + 2 * pad + swatch + s(6.0) + widest;
    let y1 = y0 + 2 * pad + line * entries.len() as i32;
    area.draw(&Rectangle::new(
        [(x0, y0), (x1, y1)],
        WHITE.mix(0.85).filled(),
    ))?;
    area.draw(&Rectangle::new(
        [(x0, y0), (x1, y1)],
        RGBColor(180, 180, 180),
    ))?;
    for (k, (text, color)) in entries.iter().enumerate() {
        let y = y0 + pad + k as i32 * line;
        let middle = y + line / 2;
        area.draw(&Rectangle::new(
            [
                (x0 + pad, middle - s(4.0)),
                (x0 + pad + swatch, middle + s(4.0)),
            ],
            color.filled(),
        ))?;
        let style = font.clone().pos(Pos::new(HPos::Left, VPos::Center));
        area.draw(&Text::new(
            text.clone(),
            (x0 + pad + swatch + s(6.0), middle),
            style,
        ))?;
    }
    Ok(())
}

fn color_of(c: Rgba) -> RGBAColor {
    RGBAColor(c.0, c.1, c.2, c.3)
}

fn contains(((x0, x1), (y0, y1)): Bounds, (x, y): (f64, f64)) -> bool {
    x >= x0 && x <= x1 && y >= y0 && y <= y1
}

/// Widens one range so a data unit spans the same pixels on both axes.
fn equalise(x: &Axis, y: &Axis, w: f64, h: f64) -> ((f64, f64), (f64, f64)) {
    let (xr, yr) = (x.max - x.min, y.max - y.min);
    let per_unit = (w / xr).min(h / yr);
    let (nx, ny) = (w / per_unit, h / per_unit);
    let (cx, cy) = (0.5 * (x.min + x.max), 0.5 * (y.min + y.max));
    (
        (cx - nx / 2.0, cx + nx / 2.0),
        (cy - ny / 2.0, cy + ny / 2.0),
    )
}

/// Tick labels: powers of ten on a log axis; otherwise as many decimals as
/// the axis span needs (three significant figures of it), or an exponent
/// for spans below 1e-3 and values above 1e5.
fn tick_formatter(axis: &Axis) -> impl Fn(&f64) -> String {
    let log10 = axis.log10;
    let span = (axis.max - axis.min).abs();
    let big = axis.max.abs().max(axis.min.abs());
    let scientific = span > 0.0 && (span < 1e-3 || big >= 1e5);
    let decimals = if span > 0.0 {
        (2.0 - libm::floor(libm::log10(span))).clamp(0.0, 8.0) as usize
    } else {
        3
    };
    move |v: &f64| {
        if log10 {
            let k = v.round();
            return if (v - k).abs() < 1e-9 {
                format!("1e{k}")
            } else {
                String::new()
            };
        }
        if scientific {
            return format!("{v:.2e}");
        }
        let s = format!("{v:.decimals$}");
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.')
        } else {
            &s
        };
        if s == "-0" {
            "0".into()
        } else {
            s.into()
        }
    }
}

/// Splits a polyline at non-finite points and clips each piece to the
/// bounds (Liang-Barsky), so nothing is drawn outside the plotting area.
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
    fn layout_maps_pixels_back_to_data() {
        let l = PanelLayout {
            id: "p",
            px: (100, 300),
            py: (50, 150),
            x: (-2.0, 2.0),
            y: (0.0, 1.0),
        };
        assert_eq!(l.to_data(200.0, 100.0), Some((0.0, 0.5)));
        assert_eq!(l.to_data(100.0, 150.0), Some((-2.0, 0.0)));
        assert_eq!(l.to_data(99.0, 100.0), None);
    }
}
