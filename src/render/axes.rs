//! A panel's frame: its title, the plotting area left after the tick
//! labels, axis labels, legend and colour bar have taken what they need
//! (measured, not guessed). `frame_draw` draws it.

use super::text::{Painter, Rect};
use super::ticks::{ticks, Tick};
use super::{Axis, Panel};
use plotters::prelude::*;

/// Font sizes in CSS pixels, chosen from the panel's size.
#[derive(Clone, Copy, Debug)]
pub struct Sizes {
    pub title: f64,
    pub tick: f64,
    pub label: f64,
    pub legend: f64,
    pub note: f64,
    /// The smallest any text may get.
    pub min: f64,
}

impl Sizes {
    /// Fonts for a panel `w` x `h` CSS pixels: 10 to 13.5 px for the body.
    pub fn for_panel(w: f64, h: f64) -> Sizes {
        let base = (w / 34.0).min(h / 17.0).clamp(10.0, 13.5);
        Sizes {
            title: base + 1.0,
            tick: (base - 1.0).max(9.5),
            label: base,
            legend: (base - 1.0).max(9.5),
            note: base - 0.5,
            min: 9.0,
        }
    }
}

/// Room kept free beside the plot, in canvas pixels.
#[derive(Clone, Copy, Debug, Default)]
pub struct Reserve {
    pub right: f64,
    pub below: f64,
}

/// Maps data to canvas pixels inside a plotting area.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    pub plot: Rect,
    pub x: (f64, f64),
    pub y: (f64, f64),
}

impl Transform {
    pub fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let fx = (x - self.x.0) / (self.x.1 - self.x.0);
        let fy = (y - self.y.0) / (self.y.1 - self.y.0);
        (
            self.plot.x0 + fx * self.plot.width(),
            self.plot.y1 - fy * self.plot.height(),
        )
    }
}

/// Everything placed around a plot.
pub struct Frame {
    pub to_px: Transform,
    pub title: (f64, Vec<String>),
    pub x_ticks: Vec<Tick>,
    pub y_ticks: Vec<Tick>,
    /// Where the x-axis label's line ends (the bottom of the axis block).
    pub axis_bottom: f64,
}

/// Pixel sizes of the pieces, for one panel.
struct Metrics {
    pad: f64,
    tick_len: f64,
    tick_line: f64,
    label_line: f64,
}

/// A range that is finite and not empty: a constant or broken axis still
/// gets a span to draw.
pub fn sane(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (hi, lo) };
    let scale = lo.abs().max(hi.abs());
    if hi - lo > 1e-12 * scale.max(1e-300) {
        (lo, hi)
    } else if scale == 0.0 {
        (-1.0, 1.0)
    } else {
        (lo - 0.1 * scale, hi + 0.1 * scale)
    }
}

/// Lays out the title, the axes and the plotting area of `panel` in `outer`.
pub fn frame<DB: DrawingBackend>(
    p: &Painter<DB>,
    panel: &Panel,
    outer: Rect,
    sizes: &Sizes,
    reserve: Reserve,
) -> Frame {
    let m = Metrics {
        pad: p.px(6.0),
        tick_len: p.px(4.0),
        tick_line: p.line_height(sizes.tick),
        label_line: p.line_height(sizes.label),
    };
    let title = p.fit(
        &panel.title,
        sizes.title,
        sizes.min,
        outer.width() - 2.0 * m.pad,
        2,
    );
    let title_h = if panel.title.is_empty() {
        0.0
    } else {
        title.1.len() as f64 * p.line_height(title.0) + p.px(4.0)
    };
    let top = outer.y0 + m.pad + title_h;
    if panel.mesh {
        meshed_frame(p, panel, (outer, top), sizes, reserve, &m, title)
    } else {
        bare_frame(panel, (outer, top), reserve, &m, title)
    }
}

/// A panel without axes (a colour bar beside a field, a text panel).
fn bare_frame(
    panel: &Panel,
    (outer, top): (Rect, f64),
    reserve: Reserve,
    m: &Metrics,
    title: (f64, Vec<String>),
) -> Frame {
    let (mut x, mut y) = (
        sane(panel.x.min, panel.x.max),
        sane(panel.y.min, panel.y.max),
    );
    // A colour bar's end labels are centred on the plot's top and bottom.
    let inset = if panel.colorbar.is_some() {
        0.5 * m.tick_line
    } else {
        0.0
    };
    let plot = Rect::new(
        outer.x0 + m.pad,
        top + inset,
        outer.x1 - m.pad - reserve.right,
        outer.y1 - m.pad - reserve.below - inset,
    );
    if panel.equal_aspect {
        (x, y) = equalise(x, y, plot.width(), plot.height());
    }
    Frame {
        to_px: Transform { plot, x, y },
        title,
        x_ticks: Vec::new(),
        y_ticks: Vec::new(),
        axis_bottom: plot.y1 + inset,
    }
}

/// A panel with axes: its margins from the measured tick labels.
fn meshed_frame<DB: DrawingBackend>(
    p: &Painter<DB>,
    panel: &Panel,
    (outer, top): (Rect, f64),
    sizes: &Sizes,
    reserve: Reserve,
    m: &Metrics,
    title: (f64, Vec<String>),
) -> Frame {
    let (mut x, mut y) = (
        sane(panel.x.min, panel.x.max),
        sane(panel.y.min, panel.y.max),
    );
    // The top y label is centred on the plot's top edge: half of it sits above.
    let top = top + 0.5 * m.tick_line;
    let x_block = m.tick_len + m.tick_line + label_h(&panel.x, m.label_line, p.px(3.0));
    let bottom = outer.y1 - m.pad - reserve.below - x_block;
    let y_label_w = label_h(&panel.y, m.label_line, p.px(3.0));
    let tick_extent_y = |l: &str| p.measure(l, sizes.tick).1;
    let tick_extent_x = |l: &str| p.measure(l, sizes.tick).0;
    let gap = p.px(6.0);
    let mut left = outer.x0 + m.pad + y_label_w + m.tick_len + p.px(30.0);
    let mut right = outer.x1 - m.pad - reserve.right;
    let mut y_ticks = Vec::new();
    let mut x_ticks = Vec::new();
    // A few rounds: the y labels' width sets the plot's width, which (with
    // an equal aspect) sets the y range, which sets the y labels.
    for _ in 0..4 {
        if panel.equal_aspect {
            (x, y) = equalise(
                sane(panel.x.min, panel.x.max),
                sane(panel.y.min, panel.y.max),
                right - left,
                bottom - top,
            );
        }
        y_ticks = ticks(
            y.0,
            y.1,
            bottom - top,
            panel.y.log10,
            gap * 0.5,
            &tick_extent_y,
        );
        let widest = y_ticks
            .iter()
            .map(|t| p.measure(&t.label, sizes.tick).0)
            .fold(0.0, f64::max);
        x_ticks = ticks(x.0, x.1, right - left, panel.x.log10, gap, &tick_extent_x);
        // The last x label is centred on its tick: keep it inside the panel.
        let overhang = x_ticks.last().map_or(0.0, |t| {
            let at = left + (t.value - x.0) / (x.1 - x.0) * (right - left);
            let limit = outer.x1 - 0.5 * m.pad - reserve.right;
            (at + 0.5 * p.measure(&t.label, sizes.tick).0 - limit).max(0.0)
        });
        let new_left = outer.x0 + m.pad + y_label_w + m.tick_len + p.px(3.0) + widest;
        let new_right = right - overhang;
        if (new_left - left).abs() < 0.5 && (new_right - right).abs() < 0.5 {
            break;
        }
        left = new_left;
        right = new_right;
    }
    let plot = Rect::new(left, top, right.max(left + 1.0), bottom.max(top + 1.0));
    Frame {
        to_px: Transform { plot, x, y },
        title,
        x_ticks,
        y_ticks,
        axis_bottom: outer.y1 - m.pad - reserve.below,
    }
}

/// The room an axis label takes: its line and a gap of `gap` pixels.
fn label_h(axis: &Axis, line: f64, gap: f64) -> f64 {
    if axis.label.is_empty() {
        0.0
    } else {
        line + gap
    }
}

/// Widens one range so a data unit spans the same pixels on both axes.
fn equalise(x: (f64, f64), y: (f64, f64), w: f64, h: f64) -> ((f64, f64), (f64, f64)) {
    let (xr, yr) = (x.1 - x.0, y.1 - y.0);
    let per_unit = (w / xr).min(h / yr);
    let (nx, ny) = (w / per_unit, h / per_unit);
    let (cx, cy) = (0.5 * (x.0 + x.1), 0.5 * (y.0 + y.1));
    (
        (cx - nx / 2.0, cx + nx / 2.0),
        (cy - ny / 2.0, cy + ny / 2.0),
    )
}
