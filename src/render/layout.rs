//! Where the panels of a figure go on a canvas of a given width.
//!
//! A scene declares each panel's frame for a wide canvas (fractions of the
//! width and height). Those frames are kept while every panel gets at
//! least [`MIN_PANEL`] CSS pixels; the canvas may grow taller (up to
//! [`MAX_ASPECT`] of its width) to make room. Below that, the panels stack
//! in one column, each the canvas's full width, in the order the scene
//! lists them: a phone shows every panel at a readable size, one under
//! another.

use super::text::Rect;
use super::{Figure, Panel};

/// The least size of a chart, in CSS pixels: below it, tick labels and
/// titles no longer fit at a readable font size.
pub const MIN_PANEL: (f64, f64) = (250.0, 175.0);
/// The height of a wide canvas as a fraction of its width.
pub const WIDE_ASPECT: f64 = 0.6;
/// The most a wide canvas may grow (height / width) to keep its frames.
pub const MAX_ASPECT: f64 = 0.9;
/// Canvas heights never exceed this many CSS pixels per stacked panel.
const MAX_STACKED_PANEL: f64 = 560.0;

/// The panels' rectangles in CSS pixels and the canvas height they need.
#[derive(Clone, Debug, PartialEq)]
pub struct Arrangement {
    pub height: f64,
    pub frames: Vec<Rect>,
    pub stacked: bool,
}

/// The arrangement of `fig` on a canvas `width` CSS pixels wide.
pub fn arrange(fig: &Figure, width: f64) -> Arrangement {
    if fig.panels.len() <= 1 {
        let height = width * WIDE_ASPECT;
        let frames = fig
            .panels
            .iter()
            .map(|_| Rect::new(0.0, 0.0, width, height))
            .collect();
        return Arrangement {
            height,
            frames,
            stacked: false,
        };
    }
    match wide_height(fig, width) {
        Some(height) => Arrangement {
            height,
            frames: fig
                .panels
                .iter()
                .map(|p| scaled(p.frame, width, height))
                .collect(),
            stacked: false,
        },
        None => stacked(fig, width),
    }
}

/// The arrangement for a canvas of a fixed size (a PNG, a thumbnail): the
/// frames as declared, or stacked if the panels would be too small; a
/// stacked figure is scaled to the height given.
pub fn arrange_fixed(fig: &Figure, width: f64, height: f64) -> Arrangement {
    let a = arrange(fig, width);
    let k = height / a.height;
    let frames = a
        .frames
        .iter()
        .map(|r| Rect::new(r.x0, r.y0 * k, r.x1, r.y1 * k))
        .collect();
    Arrangement {
        height,
        frames,
        stacked: a.stacked,
    }
}

fn scaled([x0, y0, x1, y1]: [f64; 4], w: f64, h: f64) -> Rect {
    Rect::new(x0 * w, y0 * h, x1 * w, y1 * h)
}

/// The height at which every declared frame is at least MIN_PANEL, if
/// there is one within MAX_ASPECT.
fn wide_height(fig: &Figure, width: f64) -> Option<f64> {
    let narrowest = fig
        .panels
        .iter()
        .map(|p| p.frame[2] - p.frame[0])
        .fold(f64::INFINITY, f64::min);
    if narrowest * width < MIN_PANEL.0 {
        return None;
    }
    let shortest = fig
        .panels
        .iter()
        .map(|p| p.frame[3] - p.frame[1])
        .fold(f64::INFINITY, f64::min);
    let height = (width * WIDE_ASPECT).max(MIN_PANEL.1 / shortest);
    (height <= width * MAX_ASPECT).then_some(height)
}

/// One column: each panel full width, as tall as its kind wants.
fn stacked(fig: &Figure, width: f64) -> Arrangement {
    let mut y = 0.0;
    let frames = fig
        .panels
        .iter()
        .map(|p| {
            let h = stacked_height(p, width);
            let r = Rect::new(0.0, y, width, y + h);
            y += h;
            r
        })
        .collect();
    Arrangement {
        height: y,
        frames,
        stacked: true,
    }
}

/// A stacked panel's height: square-ish for a plane drawn to scale,
/// shorter for a chart, and for a panel of text as tall as its lines.
fn stacked_height(p: &Panel, width: f64) -> f64 {
    let ratio = if p.equal_aspect {
        let (dx, dy) = (p.x.max - p.x.min, p.y.max - p.y.min);
        if dx > 0.0 && dy > 0.0 {
            (dy / dx).clamp(0.6, 1.0)
        } else {
            0.9
        }
    } else if p.mesh {
        0.68
    } else {
        0.6
    };
    (width * ratio).clamp(MIN_PANEL.1 + 40.0, MAX_STACKED_PANEL)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad() -> Figure {
        let frames = [
            [0.0, 0.0, 0.5, 0.5],
            [0.5, 0.0, 1.0, 0.5],
            [0.0, 0.5, 0.5, 1.0],
            [0.5, 0.5, 1.0, 1.0],
        ];
        Figure {
            panels: frames
                .iter()
                .map(|&frame| Panel {
                    frame,
                    mesh: true,
                    ..Panel::default()
                })
                .collect(),
        }
    }

    #[test]
    fn wide_canvases_keep_the_frames_and_narrow_ones_stack() {
        let wide = arrange(&quad(), 1200.0);
        assert!(!wide.stacked);
        assert_eq!(wide.height, 720.0);
        assert_eq!(wide.frames[3], Rect::new(600.0, 360.0, 1200.0, 720.0));

        // 2 x 175 px of height needs a canvas of 350 px: taller than 0.6 w.
        let mid = arrange(&quad(), 540.0);
        assert!(!mid.stacked);
        assert!(mid.height >= 350.0 && mid.height <= 0.9 * 540.0);

        let phone = arrange(&quad(), 360.0);
        assert!(phone.stacked);
        assert_eq!(phone.frames.len(), 4);
        for w in phone.frames.windows(2) {
            assert_eq!(w[0].y1, w[1].y0);
            assert!(w[0].height() >= MIN_PANEL.1);
        }
    }

    #[test]
    fn every_panel_gets_the_minimum_size() {
        for width in [320.0, 390.0, 500.0, 620.0, 800.0, 1100.0, 1400.0] {
            let a = arrange(&quad(), width);
            for r in &a.frames {
                assert!(r.width() >= MIN_PANEL.0.min(width) - 1e-9, "{width}: {r:?}");
                assert!(r.height() >= MIN_PANEL.1 - 1e-9, "{width}: {r:?}");
            }
        }
    }
}
