//! The remeshing scene's figure: the kernels and moment sums, or the flow
//! experiment (field and particles, error, moments).

use super::beale_view::BealeView;
use super::{Record, Remeshing};
use crate::kernels::interpolation::moment_sum;
use crate::kernels::Kernel;
use crate::render::{field_cells, finite_range, log10, Axis, Figure, Item, Panel, Rgba};
use crate::scenes::Series;

pub fn build(s: &Remeshing) -> Figure {
    let panels = match (&s.beale, s.view.as_str()) {
        (Some(b), _) => beale_panels(b),
        (None, "kernels") => kernel_panels(s.kernel),
        _ => flow_panels(s),
    };
    Figure { panels }
}

/// S_k(x) for k = 0..4 over x in [0, 1].
pub fn moment_series(kernel: Kernel) -> Series {
    let rows = (0..=200)
        .map(|i| {
            let x = i as f64 / 200.0;
            std::iter::once(x)
                .chain((0..5).map(|k| moment_sum(kernel, x, k)))
                .collect()
        })
        .collect();
    Series {
        name: "moments".into(),
        columns: ["x", "S0", "S1", "S2", "S3", "S4"]
            .map(String::from)
            .to_vec(),
        rows,
    }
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

fn flow_panels(s: &Remeshing) -> Vec<Panel> {
    let n = s.grid.n;
    let h = s.grid.h;
    let field = s.mesh_field();
    let exact = s.exact_field();
    let errors: Vec<f64> = field.iter().zip(&exact).map(|(a, b)| a - b).collect();
    let emax = errors.iter().fold(1e-300_f64, |m, e| m.max(e.abs()));
    let origin = s.grid.origin;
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
    let square = |id, title: String, frame, items| Panel {
        id,
        title,
        frame,
        x: Axis::linear("x", -super::HALF, super::HALF),
        y: Axis::linear("y", -super::HALF, super::HALF),
        equal_aspect: true,
        mesh: true,
        items,
        ..Panel::default()
    };
    let every = if s.every == 0 {
        "never remeshed".to_string()
    } else {
        format!("remeshed every {} steps", s.every)
    };
    let hist = &s.history;
    let series = |f: &dyn Fn(&Record) -> f64| {
        hist.iter()
            .map(|r| (r.0, log10(f(r).abs())))
            .collect::<Vec<_>>()
    };
    let t_max = s.t().max(s.dt);
    vec![
        square(
            "field",
            format!(
                "field on the mesh, t = {:.2}, {} ({})",
                s.t(),
                s.kernel.label(),
                every
            ),
            [0.0, 0.0, 0.36, 1.0],
            items,
        ),
        square(
            "error",
            format!("error, max {emax:.1e}"),
            [0.36, 0.0, 0.68, 1.0],
            field_cells(&errors, (n, n), (origin, origin, h, h), emax),
        ),
        Panel {
            id: "history",
            title: "L2 error; moments remeshing changed".into(),
            frame: [0.68, 0.0, 1.0, 1.0],
            x: Axis::linear("t", 0.0, t_max),
            y: Axis::log10("", -16.5, 0.5),
            equal_aspect: false,
            mesh: true,
            items: vec![
                Item::Line {
                    points: series(&|r| r.1),
                    color: Rgba::palette(0),
                    width: 2,
                    label: Some("L2 error".into()),
                },
                Item::Line {
                    points: series(&|r| r.2[0]),
                    color: Rgba::palette(1),
                    width: 2,
                    label: Some("|Δ mass| / mass".into()),
                },
                Item::Line {
                    points: series(&|r| r.2[1]),
                    color: Rgba::palette(2),
                    width: 2,
                    label: Some("|Δ Σ Γx| / mass".into()),
                },
                Item::Line {
                    points: series(&|r| r.2[3]),
                    color: Rgba::palette(3),
                    width: 2,
                    label: Some("|Δ Σ Γ|x|²| / initial".into()),
                },
            ],
            ..Panel::default()
        },
    ]
}

/// The beale view: the residual against iterations, the strengths of both
/// methods, and how well each reproduces the smoothed field.
fn beale_panels(b: &BealeView) -> Vec<Panel> {
    let history: Vec<(f64, f64)> = b
        .beale
        .history
        .iter()
        .enumerate()
        .map(|(k, r)| (k as f64, log10(*r)))
        .collect();
    let (lo, hi) = log_range(history.iter().map(|p| p.1));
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
    let (lo, hi) = log_range(beale_error.iter().chain(&remesh_error).map(|p| p.1));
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

/// Whole decades around the finite values (a default when there are none).
fn log_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    finite_range(values).map_or((-16.0, 0.0), |(lo, hi)| {
        (lo.floor(), hi.ceil().max(lo.floor() + 1.0))
    })
}
