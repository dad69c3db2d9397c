//! Legends that cover no data: inside the plot in the corner where the
//! fewest plotted points fall, or outside it (right of the plot, or below
//! it on a narrow panel) when every corner would hide something.

use super::text::{Anchor, Drawn, Painter, Rect, Role};
use plotters::prelude::*;

/// How an entry's swatch is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Swatch {
    Line,
    Marker,
    Area,
}

/// One legend line: its text, colour and swatch.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub text: String,
    pub color: RGBAColor,
    pub swatch: Swatch,
}

/// Where the plotted data lie in canvas pixels, for choosing a corner:
/// points (line samples, marker centres with their radius) and filled
/// rectangles.
#[derive(Default)]
pub struct Ink {
    pub points: Vec<(f64, f64, f64)>,
    pub areas: Vec<Rect>,
}

impl Ink {
    /// How much of the data a box at `r` would hide: points under it, and
    /// the fraction of its area that filled rectangles cover.
    pub fn under(&self, r: &Rect) -> (usize, f64) {
        let points = self
            .points
            .iter()
            .filter(|(x, y, rad)| r.grow(*rad).contains((*x, *y)))
            .count();
        let area: f64 = self
            .areas
            .iter()
            .map(|a| {
                let w = (a.x1.min(r.x1) - a.x0.max(r.x0)).max(0.0);
                let h = (a.y1.min(r.y1) - a.y0.max(r.y0)).max(0.0);
                w * h
            })
            .sum();
        (points, (area / (r.width() * r.height()).max(1.0)).min(1.0))
    }
}

/// A measured legend: its entries as wrapped lines (for a column) and
/// their one-line widths (for rows).
pub struct Legend {
    pub entries: Vec<(Entry, Vec<String>)>,
    pub size: f64,
    one_line: Vec<f64>,
    line: f64,
    pad: f64,
    swatch: f64,
    text_w: f64,
}

/// Where a legend went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Place {
    /// Inside the plot, at this box.
    Inside(Rect),
    /// In a column right of the plot, this wide.
    Right(f64),
    /// In rows below the plot, this tall.
    Below(f64),
}

impl Legend {
    /// Measures `entries` at `size` CSS pixels, wrapping texts wider than
    /// `max_text` pixels.
    pub fn measure<DB: DrawingBackend>(
        p: &Painter<DB>,
        entries: Vec<Entry>,
        size: f64,
        max_text: f64,
    ) -> Legend {
        let one_line = entries.iter().map(|e| p.measure(&e.text, size).0).collect();
        let entries: Vec<(Entry, Vec<String>)> = entries
            .into_iter()
            .map(|e| {
                let lines = p.wrap(&e.text, size, max_text);
                (e, lines)
            })
            .collect();
        let text_w = entries
            .iter()
            .flat_map(|(_, ls)| ls.iter())
            .map(|l| p.measure(l, size).0)
            .fold(0.0, f64::max);
        Legend {
            entries,
            size,
            one_line,
            line: p.line_height(size) + p.px(1.0),
            pad: p.px(5.0),
            swatch: p.px(16.0),
            text_w,
        }
    }

    fn lines(&self) -> usize {
        self.entries.iter().map(|(_, l)| l.len()).sum()
    }

    /// The box of the legend as one column.
    pub fn column_size(&self) -> (f64, f64) {
        (
            3.0 * self.pad + self.swatch + self.text_w,
            2.0 * self.pad + self.line * self.lines() as f64,
        )
    }

    /// The first corner of `plot` (top left, top right, bottom left,
    /// bottom right) that hides no data, if there is one.
    pub fn free_corner(&self, plot: &Rect, ink: &Ink, inset: f64) -> Option<Rect> {
        let (w, h) = self.column_size();
        if w > plot.width() - 2.0 * inset || h > plot.height() - 2.0 * inset {
            return None;
        }
        let (l, r) = (plot.x0 + inset, plot.x1 - inset - w);
        let (t, b) = (plot.y0 + inset, plot.y1 - inset - h);
        [(l, t), (r, t), (l, b), (r, b)]
            .into_iter()
            .map(|(x, y)| Rect::new(x, y, x + w, y + h))
            .find(|c| {
                let (points, area) = ink.under(c);
                points == 0 && area < 0.02
            })
    }

    /// The height of the legend laid out in rows across `width` pixels.
    pub fn rows_height(&self, width: f64) -> f64 {
        2.0 * self.pad + self.line * self.rows(width).len() as f64
    }

    /// Entry indices grouped into rows no wider than `width`.
    fn rows(&self, width: f64) -> Vec<Vec<usize>> {
        let mut rows: Vec<Vec<usize>> = vec![Vec::new()];
        let mut x = self.pad;
        for (i, text) in self.one_line.iter().enumerate() {
            let w = self.swatch + self.pad + text + 2.0 * self.pad;
            let row = rows.last_mut().expect("rows start with one row");
            if !row.is_empty() && x + w > width - self.pad {
                rows.push(vec![i]);
                x = self.pad + w;
            } else {
                row.push(i);
                x += w;
            }
        }
        rows
    }

    /// Draws the legend as a column in `frame`.
    pub fn draw_column<DB: DrawingBackend>(
        &self,
        p: &mut Painter<DB>,
        panel: &'static str,
        frame: Rect,
    ) -> Drawn {
        self.frame(p, panel, frame)?;
        let mut y = frame.y0 + self.pad;
        for (e, lines) in &self.entries {
            let x = frame.x0 + self.pad;
            self.swatch_at(p, e, x, y + self.line / 2.0)?;
            for l in lines {
                let at = (x + self.swatch + self.pad, y + self.line / 2.0);
                p.text(
                    panel,
                    Role::LegendText,
                    l,
                    at,
                    Anchor::LEFT_MIDDLE,
                    self.size,
                    BLACK.to_rgba(),
                    false,
                )?;
                y += self.line;
            }
        }
        Ok(())
    }

    /// Draws the legend in rows filling `frame`'s width.
    pub fn draw_rows<DB: DrawingBackend>(
        &self,
        p: &mut Painter<DB>,
        panel: &'static str,
        frame: Rect,
    ) -> Drawn {
        self.frame(p, panel, frame)?;
        let mut y = frame.y0 + self.pad;
        for row in self.rows(frame.width()) {
            let mut x = frame.x0 + self.pad;
            for i in row {
                let (e, _) = &self.entries[i];
                self.swatch_at(p, e, x, y + self.line / 2.0)?;
                let at = (x + self.swatch + self.pad, y + self.line / 2.0);
                p.text(
                    panel,
                    Role::LegendText,
                    &e.text,
                    at,
                    Anchor::LEFT_MIDDLE,
                    self.size,
                    BLACK.to_rgba(),
                    false,
                )?;
                x += self.swatch + 3.0 * self.pad + self.one_line[i];
            }
            y += self.line;
        }
        Ok(())
    }

    fn frame<DB: DrawingBackend>(
        &self,
        p: &mut Painter<DB>,
        panel: &'static str,
        r: Rect,
    ) -> Drawn {
        let corners = [(r.x0 as i32, r.y0 as i32), (r.x1 as i32, r.y1 as i32)];
        p.area
            .draw(&Rectangle::new(corners, WHITE.mix(0.9).filled()))
            .and_then(|_| {
                p.area
                    .draw(&Rectangle::new(corners, RGBColor(190, 190, 190)))
            })
            .map_err(|e| e.to_string())?;
        p.record(panel, Role::Legend, r);
        Ok(())
    }

    fn swatch_at<DB: DrawingBackend>(
        &self,
        p: &mut Painter<DB>,
        e: &Entry,
        x: f64,
        y: f64,
    ) -> Drawn {
        let (x0, x1, yc) = (x as i32, (x + self.swatch) as i32, y as i32);
        let half = p.px(4.0) as i32;
        let drawn = match e.swatch {
            Swatch::Line => p.area.draw(&PathElement::new(
                vec![(x0, yc), (x1, yc)],
                e.color.stroke_width(p.px(2.5).round().max(1.0) as u32),
            )),
            Swatch::Marker => {
                p.area
                    .draw(&Circle::new(((x0 + x1) / 2, yc), half, e.color.filled()))
            }
            Swatch::Area => p.area.draw(&Rectangle::new(
                [(x0, yc - half), (x1, yc + half)],
                e.color.filled(),
            )),
        };
        drawn.map_err(|e| e.to_string())
    }
}
