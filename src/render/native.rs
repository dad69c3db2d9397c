//! Figures to files (native only): SVG with text as text, PNG with the
//! bundled Ubuntu font (no system fonts needed).

use super::{chart, Figure};
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let bytes = epaint_default_fonts::UBUNTU_LIGHT;
        if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_err() {
            eprintln!("warning: the bundled font did not load; PNG text will be missing");
        }
    });
}

/// Writes the figure as SVG or PNG, chosen by the file's extension.
pub fn save(fig: &Figure, path: &Path, size: (u32, u32)) -> Result<(), String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    match ext.as_str() {
        "svg" => {
            register_font(); // plotters measures SVG text with the same font
            let root = SVGBackend::new(path, size).into_drawing_area();
            chart::draw(&root, fig, 1.0)?;
            root.present().map_err(|e| e.to_string())
        }
        "png" => {
            register_font();
            let root = BitMapBackend::new(path, size).into_drawing_area();
            chart::draw(&root, fig, 1.0)?;
            root.present().map_err(|e| e.to_string())
        }
        _ => Err(format!(
            "--out {}: the file must end in .svg or .png",
            path.display()
        )),
    }
}
