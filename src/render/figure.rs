//! A backend-free description of a figure.

/// A colour with opacity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rgba(pub u8, pub u8, pub u8, pub f64);

impl Rgba {
    pub const BLACK: Rgba = Rgba(0, 0, 0, 1.0);
    pub const GREY: Rgba = Rgba(120, 120, 120, 1.0);

    pub fn with_alpha(self, a: f64) -> Rgba {
        Rgba(self.0, self.1, self.2, a)
    }

    /// The i-th colour of a palette readable by colour-blind viewers
    /// (Okabe and Ito, 2008), extended by darker tones.
    pub fn palette(i: usize) -> Rgba {
        const P: [Rgba; 10] = [
            Rgba(0, 114, 178, 1.0),
            Rgba(213, 94, 0, 1.0),
            Rgba(0, 158, 115, 1.0),
            Rgba(204, 121, 167, 1.0),
            Rgba(230, 159, 0, 1.0),
            Rgba(86, 180, 233, 1.0),
            Rgba(100, 100, 100, 1.0),
            Rgba(140, 80, 20, 1.0),
            Rgba(70, 40, 140, 1.0),
            Rgba(180, 30, 60, 1.0),
        ];
        P[i % P.len()]
    }
}

/// One axis of a panel. With `log10`, the data are already log10 of the
/// quantity and the ticks are labelled as powers of ten.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    pub label: String,
    pub min: f64,
    pub max: f64,
    pub log10: bool,
}

impl Axis {
    pub fn linear(label: impl Into<String>, min: f64, max: f64) -> Self {
        Axis {
            label: label.into(),
            min,
            max,
            log10: false,
        }
    }

    pub fn log10(label: impl Into<String>, min: f64, max: f64) -> Self {
        Axis {
            label: label.into(),
            min,
            max,
            log10: true,
        }
    }
}

/// Something drawn in a panel, in data coordinates.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// A polyline; a non-finite point breaks it.
    Line {
        points: Vec<(f64, f64)>,
        color: Rgba,
        width: u32,
        label: Option<String>,
    },
    /// Filled circles of radius `size` pixels (before the scale factor).
    Markers {
        points: Vec<(f64, f64)>,
        color: Rgba,
        size: u32,
        label: Option<String>,
    },
    /// Filled rectangles [x0, y0, x1, y1].
    Rects {
        rects: Vec<[f64; 4]>,
        color: Rgba,
        label: Option<String>,
    },
    /// A text label anchored at its left baseline.
    Text {
        at: (f64, f64),
        text: String,
        color: Rgba,
    },
}

/// One chart. `frame` places it on the canvas as fractions [x0, y0, x1, y1]
/// of the width and height (y down).
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    pub id: &'static str,
    pub title: String,
    pub frame: [f64; 4],
    pub x: Axis,
    pub y: Axis,
    /// Widen one axis so that a unit is as long on both (a true complex plane).
    pub equal_aspect: bool,
    /// Draw axes and grid (false for a panel of text).
    pub mesh: bool,
    pub items: Vec<Item>,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Figure {
    pub panels: Vec<Panel>,
}

impl Figure {
    /// The first panel alone, filling the frame: a gallery thumbnail.
    pub fn thumbnail(mut self) -> Figure {
        self.panels.truncate(1);
        if let Some(p) = self.panels.first_mut() {
            p.frame = [0.0, 0.0, 1.0, 1.0];
        }
        self
    }
}
