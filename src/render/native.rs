//! Figures to files (native only): SVG with text as text, PNG with the
//! bundled Ubuntu font (no system fonts needed), and a backend that only
//! measures, for the layout checks.

use super::chart::{self, Drawing};
use super::field::Raster;
use super::Figure;
use plotters::prelude::*;
use plotters_backend::{BackendColor, BackendCoord, BackendStyle, DrawingErrorKind};
use std::path::Path;
use std::sync::Once;

/// Registers the bundled font as "sans-serif" (once per process).
pub fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let bytes = epaint_default_fonts::UBUNTU_LIGHT;
        if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_err() {
            eprintln!("warning: the bundled font did not load; PNG text will be missing");
        }
    });
}

/// A figure's size: CSS pixels wide, tall (None: what the layout needs),
/// and pixels per CSS pixel (PNG only; SVG is drawn at 1).
#[derive(Clone, Copy, Debug)]
pub struct Size {
    pub width: f64,
    pub height: Option<f64>,
    pub scale: f64,
}

/// Writes the figure as SVG or PNG, chosen by the file's extension.
pub fn save(fig: &Figure, path: &Path, size: Size) -> Result<(), String> {
    let height = size
        .height
        .unwrap_or_else(|| chart::height_for(fig, size.width));
    let px = |scale: f64| {
        (
            (size.width * scale).round() as u32,
            (height * scale).round() as u32,
        )
    };
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    register_font(); // SVG text is measured with the same font
    match ext.as_str() {
        "svg" => {
            let root = SVGBackend::new(path, px(1.0)).into_drawing_area();
            chart::draw(&root, fig, 1.0)?;
            root.present().map_err(|e| e.to_string())
        }
        "png" => {
            let root = BitMapBackend::new(path, px(size.scale)).into_drawing_area();
            chart::draw_on(&root, fig, size.scale, Raster::Bitmap)?;
            root.present().map_err(|e| e.to_string())
        }
        _ => Err(format!(
            "--out {}: the file must end in .svg or .png",
            path.display()
        )),
    }
}

/// Lays `fig` out on a canvas `width` CSS pixels wide at `dpr`, as the
/// page does (its height from the arrangement), measuring text with the
/// bundled font and drawing nothing: what the layout checks read.
pub fn measure(fig: &Figure, width: f64, dpr: f64) -> Result<Drawing, String> {
    register_font();
    let height = chart::height_for(fig, width);
    let size = ((width * dpr).round() as u32, (height * dpr).round() as u32);
    let root = Measuring(size).into_drawing_area();
    chart::draw(&root, fig, dpr)
}

/// A backend of a given size that draws nothing; text is measured by
/// plotters' default (the registered font).
struct Measuring((u32, u32));

impl DrawingBackend for Measuring {
    type ErrorType = std::convert::Infallible;

    fn get_size(&self) -> (u32, u32) {
        self.0
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        Ok(())
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        Ok(())
    }
    fn draw_pixel(
        &mut self,
        _: BackendCoord,
        _: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        Ok(())
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        _: BackendCoord,
        _: BackendCoord,
        _: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        Ok(())
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        _: BackendCoord,
        _: BackendCoord,
        _: &S,
        _: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        Ok(())
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        _: I,
        _: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        Ok(())
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        _: BackendCoord,
        _: u32,
        _: &S,
        _: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        Ok(())
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        _: I,
        _: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        Ok(())
    }
    fn draw_text<TStyle: plotters_backend::BackendTextStyle>(
        &mut self,
        _: &str,
        _: &TStyle,
        _: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        Ok(())
    }
}
