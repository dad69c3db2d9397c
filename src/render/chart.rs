//! Draws a [`Figure`] with plotters on any backend: the panels arranged
//! for the canvas's size ([`super::layout`]), each with measured margins,
//! ticks that fit, a legend where it hides no data, and a colour bar for
//! fields. Returns where everything went: the plotting areas (for pointer
//! input) and every text box (for the layout checks).

use super::axes::{self, Frame, Reserve, Sizes};
use super::field::Raster;
use super::frame_draw;
use super::legend::{Ink, Legend, Place};
use super::text::{Painter, Rect, TextBox};
use super::{colorbar, items, layout, Figure, Panel};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;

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

/// What the drawer placed in one panel.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PanelBoxes {
    pub id: &'static str,
    pub frame: Rect,
    pub plot: Rect,
    /// Plotted points under the legend (0 unless no place was free).
    pub legend_hides: usize,
}

/// Everything a drawing placed.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Drawing {
    #[serde(skip)]
    pub layouts: Vec<PanelLayout>,
    pub panels: Vec<PanelBoxes>,
    pub texts: Vec<TextBox>,
    pub width: f64,
    pub height: f64,
}

/// Draws every panel. `dpr` is the device pixel ratio: canvas pixels per
/// CSS pixel (fonts and margins are chosen in CSS pixels). Fields are
/// drawn as rectangles here.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    dpr: f64,
) -> Result<Drawing, String> {
    draw_on(root, fig, dpr, Raster::Cells)
}

/// [`draw`], with fields drawn as `raster` says: `Raster::Bitmap` on a
/// backend that blits fast (a canvas, a PNG).
pub fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    dpr: f64,
    raster: Raster,
) -> Result<Drawing, String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (w, h) = root.dim_in_pixel();
    let (w, h) = (w as f64, h as f64);
    let arrangement = layout::arrange_fixed(fig, w / dpr, h / dpr);
    let mut painter = Painter::new(root, dpr);
    let mut drawing = Drawing {
        width: w,
        height: h,
        ..Drawing::default()
    };
    for (panel, css) in fig.panels.iter().zip(&arrangement.frames) {
        let outer = Rect::new(css.x0 * dpr, css.y0 * dpr, css.x1 * dpr, css.y1 * dpr);
        let (layout, boxes) = draw_panel(&mut painter, panel, outer, raster)
            .map_err(|e| format!("panel {}: {e}", panel.id))?;
        drawing.layouts.push(layout);
        drawing.panels.push(boxes);
    }
    drawing.texts = painter.boxes;
    Ok(drawing)
}

/// The canvas height in CSS pixels that `fig` wants at `width` CSS pixels.
pub fn height_for(fig: &Figure, width: f64) -> f64 {
    layout::arrange(fig, width).height
}

fn draw_panel<DB: DrawingBackend>(
    p: &mut Painter<DB>,
    panel: &Panel,
    outer: Rect,
    raster: Raster,
) -> Result<(PanelLayout, PanelBoxes), String> {
    let sizes = Sizes::for_panel(outer.width() / p.dpr, outer.height() / p.dpr);
    let bar = panel
        .colorbar
        .as_ref()
        .map_or(0.0, |s| colorbar::width(p, s, &sizes, 0.7 * outer.height()));
    let mut reserve = Reserve {
        right: bar,
        below: 0.0,
    };
    let mut f = axes::frame(p, panel, outer, &sizes, reserve);
    let entries = items::entries(panel);
    let mut place = None;
    let mut legend = None;
    if !entries.is_empty() {
        let max_text = (0.6 * f.to_px.plot.width()).max(p.px(120.0));
        let l = Legend::measure(p, entries, sizes.legend, max_text);
        let ink = items::ink(panel, &f.to_px, p.dpr);
        let chosen = choose_place(p, &l, &f, &ink, outer);
        match chosen {
            Place::Right(w) => reserve.right += w,
            Place::Below(h) => reserve.below += h,
            Place::Inside(_) => {}
        }
        if !matches!(chosen, Place::Inside(_)) {
            f = axes::frame(p, panel, outer, &sizes, reserve);
        }
        place = Some(chosen);
        legend = Some((l, ink));
    }
    frame_draw::draw_grid(p, &f)?;
    items::draw_shapes(p, panel, &f.to_px, raster)?;
    if panel.mesh {
        frame_draw::draw_axes(p, panel, &f, &sizes)?;
    }
    items::draw_texts(p, panel, &f.to_px, &sizes)?;
    frame_draw::draw_title(p, panel, outer, &f)?;
    if let Some(s) = &panel.colorbar {
        colorbar::draw(p, panel.id, s, f.to_px.plot, &sizes)?;
    }
    let mut hides = 0;
    if let (Some((l, ink)), Some(place)) = (&legend, place) {
        hides = draw_legend(p, panel, l, ink, place, outer, &f)?;
    }
    let plot = f.to_px.plot;
    let layout = PanelLayout {
        id: panel.id,
        px: (plot.x0.round() as i32, plot.x1.round() as i32),
        py: (plot.y0.round() as i32, plot.y1.round() as i32),
        x: f.to_px.x,
        y: f.to_px.y,
    };
    let boxes = PanelBoxes {
        id: panel.id,
        frame: outer,
        plot,
        legend_hides: hides,
    };
    Ok((layout, boxes))
}

/// Inside the plot where a corner is free; else right of the plot if the
/// panel is wide and the plot keeps 60% of its width, else in rows below.
fn choose_place<DB: DrawingBackend>(
    p: &Painter<DB>,
    l: &Legend,
    f: &Frame,
    ink: &Ink,
    outer: Rect,
) -> Place {
    let plot = f.to_px.plot;
    if let Some(r) = l.free_corner(&plot, ink, p.px(5.0)) {
        return Place::Inside(r);
    }
    let (w, h) = l.column_size();
    let room = w + p.px(8.0);
    let wide = outer.width() / p.dpr >= 560.0;
    if wide && plot.width() - room >= 0.6 * plot.width() && h <= plot.height() {
        Place::Right(room)
    } else {
        Place::Below(l.rows_height(outer.width() - p.px(12.0)) + p.px(4.0))
    }
}

/// Draws the legend where it was placed; the plotted points it hides.
fn draw_legend<DB: DrawingBackend>(
    p: &mut Painter<DB>,
    panel: &Panel,
    l: &Legend,
    ink: &Ink,
    place: Place,
    outer: Rect,
    f: &Frame,
) -> Result<usize, String> {
    let pad = p.px(6.0);
    match place {
        Place::Inside(r) => {
            l.draw_column(p, panel.id, r)?;
            Ok(ink.under(&r).0)
        }
        Place::Right(room) => {
            let (w, h) = l.column_size();
            let x0 = outer.x1 - pad - room + p.px(8.0);
            let r = Rect::new(x0, f.to_px.plot.y0, x0 + w, f.to_px.plot.y0 + h);
            l.draw_column(p, panel.id, r)?;
            Ok(0)
        }
        Place::Below(h) => {
            let y0 = f.axis_bottom + p.px(4.0);
            let r = Rect::new(outer.x0 + pad, y0, outer.x1 - pad, y0 + h - p.px(4.0));
            l.draw_rows(p, panel.id, r)?;
            Ok(0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
