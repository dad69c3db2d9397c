//! Text that is measured, placed, drawn and recorded.
//!
//! Every string the drawer puts on a figure goes through [`Painter::text`],
//! which measures it with the backend's own font, draws it and records its
//! box. The boxes are what the layout checks ([`super::boxes`]) read: a test
//! asks the drawer where it put things instead of guessing from pixels.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Serialize;

/// An axis-aligned box in canvas pixels, y down.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Rect {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Rect {
    pub fn new(x0: f64, y0: f64, x1: f64, y1: f64) -> Self {
        Rect { x0, y0, x1, y1 }
    }

    pub fn width(&self) -> f64 {
        self.x1 - self.x0
    }

    pub fn height(&self) -> f64 {
        self.y1 - self.y0
    }

    /// True if the two boxes share more than `tol` pixels in both directions.
    pub fn overlaps(&self, o: &Rect, tol: f64) -> bool {
        self.x0 + tol < o.x1 && o.x0 + tol < self.x1 && self.y0 + tol < o.y1 && o.y0 + tol < self.y1
    }

    /// True if `self` lies inside `o`, up to `tol` pixels.
    pub fn inside(&self, o: &Rect, tol: f64) -> bool {
        self.x0 + tol >= o.x0
            && self.y0 + tol >= o.y0
            && self.x1 <= o.x1 + tol
            && self.y1 <= o.y1 + tol
    }

    pub fn contains(&self, (x, y): (f64, f64)) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }

    /// The box grown by `d` on every side.
    pub fn grow(&self, d: f64) -> Rect {
        Rect::new(self.x0 - d, self.y0 - d, self.x1 + d, self.y1 + d)
    }
}

/// What a piece of text is, for the layout checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    Title,
    Tick,
    AxisLabel,
    /// A legend's frame (its entries are `LegendText` inside it).
    Legend,
    LegendText,
    /// An `Item::Text` of the scene.
    Annotation,
    ColorbarTick,
    ColorbarLabel,
}

/// A placed text (or legend frame): where it is, what it says, whose it is.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TextBox {
    pub panel: &'static str,
    pub role: Role,
    pub text: String,
    pub rect: Rect,
}

/// How text is anchored at its point.
#[derive(Clone, Copy)]
pub struct Anchor(pub HPos, pub VPos);

impl Anchor {
    pub const LEFT_TOP: Anchor = Anchor(HPos::Left, VPos::Top);
    pub const LEFT_MIDDLE: Anchor = Anchor(HPos::Left, VPos::Center);
    pub const CENTRE_TOP: Anchor = Anchor(HPos::Center, VPos::Top);
    pub const CENTRE: Anchor = Anchor(HPos::Center, VPos::Center);
    pub const RIGHT_MIDDLE: Anchor = Anchor(HPos::Right, VPos::Center);

    /// The box of a `w` x `h` text anchored at (x, y).
    pub fn place(self, (x, y): (f64, f64), (w, h): (f64, f64)) -> Rect {
        let x0 = match self.0 {
            HPos::Left => x,
            HPos::Center => x - w / 2.0,
            HPos::Right => x - w,
        };
        let y0 = match self.1 {
            VPos::Top => y,
            VPos::Center => y - h / 2.0,
            VPos::Bottom => y - h,
        };
        Rect::new(x0, y0, x0 + w, y0 + h)
    }
}

/// Draws on one drawing area in canvas pixels and records every text box.
pub struct Painter<'a, DB: DrawingBackend> {
    pub area: &'a DrawingArea<DB, Shift>,
    /// Device pixels per CSS pixel.
    pub dpr: f64,
    pub boxes: Vec<TextBox>,
}

/// A line of text is this many font sizes tall.
const LINE_BOX: f64 = 1.2;

/// A drawing error, as text.
pub type Drawn<T = ()> = Result<T, String>;

fn font(size_px: f64) -> FontDesc<'static> {
    ("sans-serif", size_px).into_font()
}

impl<'a, DB: DrawingBackend> Painter<'a, DB> {
    pub fn new(area: &'a DrawingArea<DB, Shift>, dpr: f64) -> Self {
        Painter {
            area,
            dpr,
            boxes: Vec::new(),
        }
    }

    /// Canvas pixels of `css` CSS pixels.
    pub fn px(&self, css: f64) -> f64 {
        css * self.dpr
    }

    /// The size in canvas pixels of `text` at `size` CSS pixels: the
    /// backend's width, and the height of a line box (1.2 font sizes, as a
    /// browser lays text out), the same on every backend.
    pub fn measure(&self, text: &str, size: f64) -> (f64, f64) {
        let line = LINE_BOX * self.px(size);
        if text.is_empty() {
            return (0.0, line);
        }
        let f = TextStyle::from(font(self.px(size)));
        let w = self
            .area
            .estimate_text_size(text, &f)
            .map_or(0.6 * line * text.len() as f64, |(w, _)| w as f64);
        (w, line)
    }

    /// The height of a line of text at `size` CSS pixels.
    pub fn line_height(&self, size: f64) -> f64 {
        LINE_BOX * self.px(size)
    }

    /// Draws `text` anchored at `at` and records its box; `upright` turns
    /// it to read bottom to top (a y-axis label), centred on `at`.
    #[allow(clippy::too_many_arguments)]
    pub fn text(
        &mut self,
        panel: &'static str,
        role: Role,
        text: &str,
        at: (f64, f64),
        anchor: Anchor,
        size: f64,
        color: RGBAColor,
        upright: bool,
    ) -> Drawn<Rect> {
        let (w, h) = self.measure(text, size);
        let (rect, style) = if upright {
            let r = Anchor::CENTRE.place(at, (h, w));
            let s = font(self.px(size))
                .transform(FontTransform::Rotate270)
                .color(&color)
                .pos(Pos::new(HPos::Center, VPos::Center));
            (r, s)
        } else {
            let s = font(self.px(size))
                .color(&color)
                .pos(Pos::new(anchor.0, anchor.1));
            (anchor.place(at, (w, h)), s)
        };
        if !text.is_empty() {
            let p = (at.0.round() as i32, at.1.round() as i32);
            self.area
                .draw(&Text::new(text.to_string(), p, style))
                .map_err(|e| e.to_string())?;
        }
        self.boxes.push(TextBox {
            panel,
            role,
            text: text.to_string(),
            rect,
        });
        Ok(rect)
    }

    /// Records a box that is not text (a legend's frame).
    pub fn record(&mut self, panel: &'static str, role: Role, rect: Rect) {
        self.boxes.push(TextBox {
            panel,
            role,
            text: String::new(),
            rect,
        });
    }

    /// Breaks `text` at spaces into lines no wider than `width` pixels at
    /// `size`; a word wider than that stays whole on its own line.
    pub fn wrap(&self, text: &str, size: f64, width: f64) -> Vec<String> {
        let mut lines: Vec<String> = Vec::new();
        let mut line = String::new();
        for word in text.split(' ') {
            let candidate = if line.is_empty() {
                word.to_string()
            } else {
                format!("{line} {word}")
            };
            if line.is_empty() || self.measure(&candidate, size).0 <= width {
                line = candidate;
            } else {
                lines.push(std::mem::take(&mut line));
                line = word.to_string();
            }
        }
        lines.push(line);
        lines
    }

    /// The largest size in [min, size] at which every line of `text`
    /// (wrapped to at most `max_lines` lines) fits `width`, and those lines;
    /// at `min` the lines may still be too wide (the checks report it).
    pub fn fit(
        &self,
        text: &str,
        size: f64,
        min: f64,
        width: f64,
        max_lines: usize,
    ) -> (f64, Vec<String>) {
        let mut s = size;
        loop {
            let lines = self.wrap(text, s, width);
            let fits =
                lines.len() <= max_lines && lines.iter().all(|l| self.measure(l, s).0 <= width);
            if fits || s <= min {
                return (s, lines);
            }
            s = (s - 0.5).max(min);
        }
    }
}
