//! Drawing that needs no browser. A scene describes what to draw as a
//! [`Figure`] (panels of lines, markers, filled rectangles and text in data
//! coordinates); [`chart::draw`] draws it with plotters on any
//! `DrawingBackend`: the canvas in the browser, SVG and PNG on the CLI.

pub mod chart;
pub mod figure;
#[cfg(not(target_arch = "wasm32"))]
pub mod native;
pub mod range;

pub use figure::{
    field_cells, finite_range, log10, Axis, ColorMap, ColorScale, Figure, Item, Panel, Rgba,
};
