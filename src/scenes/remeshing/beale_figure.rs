//! The remeshing scene's beale view: Beale's iteration against remeshing.

use crate::remeshing::comparison::Comparison;
use crate::render::range::decades;
use crate::render::{log10, Axis, Item, Panel, Rgba};

/// The beale view: the residual against iterations, the strengths of both
/// methods, and how well each reproduces the smoothed field.
pub fn panels(b: &Comparison) -> Vec<Panel> {
    let history: Vec<(f64, f64)> = b
        .beale
        .history
        .iter()
        .enumerate()
        .map(|(k, r)| (k as f64, log10(*r)))
        .collect();
    let (lo, hi) = decades(history.iter().map(|p| p.1), f64::NEG_INFINITY, (-16.0, 0.0));
    let residual = Panel {
        id: "residual",
        title: format!(
            "Beale's iteration at eps = {:.3}: max_p |u~(x_p) - u(x_p)|",
            b.eps
        ),
        frame: [0.0, 0.0, 0.48, 0.5],
        x: Axis::linear("iteration", 0.0, (history.len() as f64).max(1.0)),
        y: Axis::log10("residual", lo, hi),
        equal_aspect: false,
        mesh: true,
        items: vec![Item::Line {
            points: history,
            color: Rgba::palette(1),
            width: 2,
            label: Some(format!("{} iterations", b.beale.iterations)),
        }],
        ..Panel::default()
    };
    let per_volume = |x: f64, g: f64| (x, g / (b.new_x[1] - b.new_x[0]));
    // The old particles' own volumes differ; their value is u(x) itself.
    let old_values: Vec<(f64, f64)> = b.old.iter().map(|&(x, _)| (x, libm::exp(-x * x))).collect();
    let line = |strengths: &[f64], color: usize, label: &str| Item::Line {
        points: b
            .new_x
            .iter()
            .zip(strengths)
            .map(|(&x, &g)| per_volume(x, g))
            .collect(),
        color: Rgba::palette(color),
        width: 2,
        label: Some(label.into()),
    };
    let strengths = Panel {
        id: "strengths",
        title: "strengths per volume Γ/h at the new points".into(),
        frame: [0.52, 0.0, 1.0, 0.5],
        x: Axis::linear("x", -4.0, 4.0),
        y: Axis::linear("Γ/h", -0.2, 1.2),
        equal_aspect: false,
        mesh: true,
        items: vec![
            Item::Markers {
                points: old_values,
                color: Rgba::GREY,
                size: 2,
                label: Some("distorted particles: u(x_q)".into()),
            },
            line(&b.beale.strengths, 1, "Beale"),
            line(&b.remeshed, 0, "remeshed"),
        ],
        ..Panel::default()
    };
    let error = |field: &[f64]| -> Vec<(f64, f64)> {
        b.new_x
            .iter()
            .zip(field.iter().zip(&b.target))
            .map(|(&x, (f, t))| (x, log10((f - t).abs())))
            .collect()
    };
    let (beale_error, remesh_error) = (error(&b.beale_field), error(&b.remesh_field));
    let (lo, hi) = decades(
        beale_error.iter().chain(&remesh_error).map(|p| p.1),
        f64::NEG_INFINITY,
        (-16.0, 0.0),
    );
    let field = Panel {
        id: "field",
        title: "what the new particles miss of the smoothed field u~".into(),
        frame: [0.0, 0.55, 1.0, 1.0],
        x: Axis::linear("x", -4.0, 4.0),
        y: Axis::log10("|u~_new - u~_old|", lo, hi),
        equal_aspect: false,
        mesh: true,
        items: vec![
            Item::Line {
                points: beale_error,
                color: Rgba::palette(1),
                width: 2,
                label: Some("Beale".into()),
            },
            Item::Line {
                points: remesh_error,
                color: Rgba::palette(0),
                width: 2,
                label: Some("remeshed".into()),
            },
        ],
        ..Panel::default()
    };
    vec![residual, strengths, field]
}
