//! The remeshing scene's figure: the kernels and moment sums, or the flow
//! experiment (field and particles, error, moments).

use super::readings::moment_series;
use super::{beale_figure, Remeshing, View};
use crate::kernels::Kernel;
use crate::remeshing::experiment::{FlowExperiment, Record, HALF};
use crate::render::{field_cells, log10, Axis, ColorScale, Figure, Item, Panel, Rgba};

pub fn build(s: &Remeshing) -> Figure {
    let panels = match (&s.beale, s.view) {
        (Some(b), _) => beale_figure::panels(b),
        (None, View::Kernels) => kernel_panels(s.kernel),
        (None, View::Flow | View::Beale) => flow_panels(s),
    };
    Figure { panels }
}

fn kernel_panels(selected: Kernel) -> Vec<Panel> {
    let us: Vec<f64> = (0..=700).map(|i| -3.5 + i as f64 * 0.01).collect();
    let items = Kernel::ALL
        .iter()
        .enumerate()
        .map(|(i, k)| Item::Line {
            points: us.iter().map(|&u| (u, k.weight(u))).collect(),
            color: Rgba::palette(i).with_alpha(if *k == selected { 1.0 } else { 0.35 }),
            width: if *k == selected { 3 } else { 1 },
            label: Some(format!("{} ({})", k.label(), k.continuity())),
        })
        .collect();
    let kernels = Panel {
        id: "kernels",
        title: "interpolation kernels W(u)".into(),
        frame: [0.0, 0.0, 0.5, 1.0],
        x: Axis::linear("u = (x - x_j) / h", -3.5, 3.5),
        y: Axis::linear("W", -0.2, 1.1),
        equal_aspect: false,
        mesh: true,
        items,
        ..Panel::default()
    };
    let m = moment_series(selected);
    let moments = Panel {
        id: "moments",
        title: format!(
            "{}: S_k(x) = Σ_j (x - j)^k W(x - j); exact for k < {}",
            selected.label(),
            selected.moments()
        ),
        frame: [0.5, 0.0, 1.0, 1.0],
        x: Axis::linear("x", 0.0, 1.0),
        y: Axis::linear("S_k", -0.4, 1.2),
        equal_aspect: false,
        mesh: true,
        items: (1..=5)
            .map(|k| Item::Line {
                points: m.rows.iter().map(|r| (r[0], r[k])).collect(),
                color: Rgba::palette(k - 1),
                width: 2,
                label: Some(format!(
                    "S{}{}",
                    k - 1,
                    if (k - 1) < selected.moments() as usize {
                        " (conserved)"
                    } else {
                        ""
                    }
                )),
            })
            .collect(),
        ..Panel::default()
    };
    vec![kernels, moments]
}

/// A square panel of a field on the mesh, with its colour scale ±max.
fn square(
    id: &'static str,
    title: String,
    frame: [f64; 4],
    items: Vec<Item>,
    (label, max): (&str, f64),
) -> Panel {
    Panel {
        id,
        title,
        frame,
        x: Axis::linear("x", -HALF, HALF),
        y: Axis::linear("y", -HALF, HALF),
        equal_aspect: true,
        mesh: true,
        items,
        colorbar: Some(ColorScale::symmetric(label, max)),
    }
}

fn flow_panels(s: &Remeshing) -> Vec<Panel> {
    let kernel = s.kernel;
    let s = &s.flow;
    let (n, h, origin) = (s.grid.n, s.grid.h, s.grid.origin);
    let field = s.mesh_field();
    let exact = s.exact_field();
    let errors: Vec<f64> = field.iter().zip(&exact).map(|(a, b)| a - b).collect();
    let emax = errors.iter().fold(1e-300_f64, |m, e| m.max(e.abs()));
    let mut items = field_cells(&field, (n, n), (origin, origin, h, h), 1.0);
    items.push(Item::Markers {
        points: s
            .particles
            .iter()
            .filter(|p| p.2.abs() > 1e-6 * h * h)
            .map(|p| (p.0, p.1))
            .collect(),
        color: Rgba(40, 40, 40, 0.55),
        size: 1,
        label: Some("particles".into()),
    });
    let every = if s.every == 0 {
        "never remeshed".to_string()
    } else {
        format!("remeshed every {} steps", s.every)
    };
    let title = format!(
        "field on the mesh, t = {:.2}, {} ({every})",
        s.t(),
        kernel.label()
    );
    vec![
        square("field", title, [0.0, 0.0, 0.36, 1.0], items, ("field", 1.0)),
        square(
            "error",
            format!("error, max {emax:.1e}"),
            [0.36, 0.0, 0.68, 1.0],
            field_cells(&errors, (n, n), (origin, origin, h, h), emax),
            ("error", emax),
        ),
        history(s),
    ]
}

/// The L2 error and the moments remeshing changed, against t.
fn history(s: &FlowExperiment) -> Panel {
    let series = |f: &dyn Fn(&Record) -> f64| {
        s.history
            .iter()
            .map(|r| (r.0, log10(f(r).abs())))
            .collect::<Vec<_>>()
    };
    let line = |points, colour, label: &str| Item::line(points, colour, Some(label.into()));
    Panel {
        id: "history",
        title: "L2 error; moments remeshing changed".into(),
        frame: [0.68, 0.0, 1.0, 1.0],
        x: Axis::linear("t", 0.0, s.t().max(s.dt)),
        y: Axis::log10("", -16.5, 0.5),
        mesh: true,
        items: vec![
            line(series(&|r| r.1), 0, "L2 error"),
            line(series(&|r| r.2[0]), 1, "|Δ mass| / mass"),
            line(series(&|r| r.2[1]), 2, "|Δ Σ Γx| / mass"),
            line(series(&|r| r.2[3]), 3, "|Δ Σ Γ|x|²| / initial"),
        ],
        ..Panel::default()
    }
}
