//! The integrators scene's figure, one layout per view.

use super::sweeps::REVERSAL_STEPS;
use super::Integrators;
use crate::render::{finite_range, log10, Axis, Figure, Item, Panel, Rgba};

const QUADRANTS: [[f64; 4]; 4] = [
    [0.0, 0.0, 0.5, 0.5],
    [0.5, 0.0, 1.0, 0.5],
    [0.0, 0.5, 0.5, 1.0],
    [0.5, 0.5, 1.0, 1.0],
];
const HALVES: [[f64; 4]; 2] = [[0.0, 0.0, 0.5, 1.0], [0.5, 0.0, 1.0, 1.0]];

pub fn build(s: &Integrators) -> Figure {
    let panels = match s.view.as_str() {
        "convergence" => convergence(s),
        "work-precision" => work_precision(s),
        _ => vec![portrait(s), energy(s), area(s), reversal(s)],
    };
    Figure { panels }
}

/// A range holding every finite value, padded; `fallback` if there is none.
fn bounds(values: impl Iterator<Item = f64>, pad: f64, fallback: (f64, f64)) -> (f64, f64) {
    let Some((lo, hi)) = finite_range(values) else {
        return fallback;
    };
    let span = (hi - lo).max(1e-12);
    (lo - pad * span, hi + pad * span)
}

fn progress_note(s: &Integrators) -> String {
    if s.sweeps.done() {
        String::new()
    } else {
        format!(" (computing: {:.0}%)", 100.0 * s.sweeps.progress())
    }
}

fn line(points: Vec<(f64, f64)>, i: usize, label: Option<String>) -> Item {
    Item::Line {
        points,
        color: Rgba::palette(i),
        width: 2,
        label,
    }
}

fn portrait(s: &Integrators) -> Panel {
    let (xl, yl) = s.problem.portrait_axes();
    let mut items = Vec::new();
    if s.problem.exact(0.0).is_some() {
        let exact: Vec<(f64, f64)> = s
            .samples
            .rows
            .iter()
            .filter_map(|(t, _)| s.problem.exact(*t).map(|(x, v)| s.problem.portrait(&x, &v)))
            .collect();
        items.push(Item::Line {
            points: exact,
            color: Rgba(0, 0, 0, 0.35),
            width: 4,
            label: Some("exact".into()),
        });
    }
    for (i, tr) in s.tracks.iter().enumerate() {
        items.push(line(s.samples.portrait(i), i, Some(tr.info.label.into())));
        if let Some(&(x, y)) = s.samples.portrait(i).last() {
            items.push(Item::Markers {
                points: vec![(x, y)],
                color: Rgba::palette(i),
                size: 4,
                label: None,
            });
        }
    }
    let all: Vec<(f64, f64)> = (0..s.tracks.len())
        .flat_map(|i| s.samples.portrait(i))
        .collect();
    let x = bounds(all.iter().map(|p| p.0), 0.08, (-1.0, 1.0));
    let y = bounds(all.iter().map(|p| p.1), 0.08, (-1.0, 1.0));
    Panel {
        id: "portrait",
        title: format!("phase portrait, t = {:.3}", s.steps as f64 * s.dt),
        frame: QUADRANTS[0],
        x: Axis::linear(xl, x.0, x.1),
        y: Axis::linear(yl, y.0, y.1),
        equal_aspect: s.problem.portrait_axes() == ("x", "y"),
        mesh: true,
        items,
        ..Panel::default()
    }
}

fn energy(s: &Integrators) -> Panel {
    let mut items = Vec::new();
    let mut ys = Vec::new();
    for (i, tr) in s.tracks.iter().enumerate() {
        let pts: Vec<(f64, f64)> = s
            .samples
            .column(i, 0)
            .into_iter()
            .map(|(t, e)| (t, log10(e)))
            .collect();
        ys.extend(pts.iter().map(|p| p.1));
        items.push(line(pts, i, Some(tr.info.label.into())));
    }
    let y = bounds(ys.into_iter(), 0.05, (-16.0, 0.0));
    let t_max = (s.steps as f64 * s.dt).max(s.dt);
    Panel {
        id: "energy",
        title: "relative energy error |ΔE| / |E0|".into(),
        frame: QUADRANTS[1],
        x: Axis::linear("t", 0.0, t_max),
        y: Axis::log10("|ΔE|/|E0|", y.0.max(-17.0), y.1.max(y.0 + 1.0)),
        equal_aspect: false,
        mesh: true,
        items,
        ..Panel::default()
    }
}

/// |area ratio - 1| on a log axis: a symplectic scheme's stays at the
/// measurement's noise, a dissipative one's grows by decades.
fn area(s: &Integrators) -> Panel {
    let mut items = Vec::new();
    let mut ys = Vec::new();
    for (i, tr) in s.tracks.iter().enumerate() {
        let pts: Vec<(f64, f64)> = s
            .samples
            .column(i, 3)
            .into_iter()
            .map(|(t, r)| (t, log10((r - 1.0).abs())))
            .collect();
        ys.extend(pts.iter().map(|p| p.1));
        items.push(line(pts, i, Some(tr.info.label.into())));
    }
    let y = bounds(ys.into_iter(), 0.05, (-12.0, 0.0));
    let t_max = (s.steps as f64 * s.dt).max(s.dt);
    Panel {
        id: "area",
        title: "phase-space area of a loop of initial conditions: |ratio - 1|".into(),
        frame: QUADRANTS[2],
        x: Axis::linear("t", 0.0, t_max),
        y: Axis::log10("|area ratio - 1|", y.0.max(-16.0), y.1.max(y.0 + 1.0)),
        equal_aspect: false,
        mesh: true,
        items,
        ..Panel::default()
    }
}

fn reversal(s: &Integrators) -> Panel {
    let xs: Vec<f64> = REVERSAL_STEPS
        .iter()
        .map(|&n| libm::log10(n as f64))
        .collect();
    let mut items = Vec::new();
    let mut ys = Vec::new();
    for (i, tr) in s.tracks.iter().enumerate() {
        let pts: Vec<(f64, f64)> = xs
            .iter()
            .zip(&s.sweeps.reversal[i])
            .map(|(x, d)| (*x, log10(*d)))
            .collect();
        ys.extend(pts.iter().map(|p| p.1));
        items.push(Item::Markers {
            points: pts.clone(),
            color: Rgba::palette(i),
            size: 3,
            label: None,
        });
        items.push(line(pts, i, Some(tr.info.label.into())));
    }
    let y = bounds(ys.into_iter(), 0.05, (-16.0, 0.0));
    Panel {
        id: "reversibility",
        title: format!(
            "N steps forward, velocities flipped, N back: distance from start{}",
            progress_note(s)
        ),
        frame: QUADRANTS[3],
        x: Axis::log10("N", 0.8, 4.2),
        y: Axis::log10("distance", y.0, y.1.max(y.0 + 1.0)),
        equal_aspect: false,
        mesh: true,
        items,
        ..Panel::default()
    }
}

/// Where a sweep panel goes and what it says.
struct Place {
    id: &'static str,
    frame: [f64; 4],
    title: String,
}

/// Log-log panel of `cell(track, k)` against `x(k)`, one curve per track.
fn sweep_panel(
    s: &Integrators,
    place: Place,
    x: (&str, Vec<Option<f64>>),
    ylabel: &str,
    cell: &dyn Fn(usize, usize) -> (Option<f64>, f64),
    label: &dyn Fn(usize) -> String,
) -> Panel {
    let Place { id, frame, title } = place;
    let mut items = Vec::new();
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for i in 0..s.tracks.len() {
        let pts: Vec<(f64, f64)> = (0..x.1.len())
            .map(|k| {
                let (cx, y) = cell(i, k);
                (log10(cx.or(x.1[k]).unwrap_or(f64::NAN)), log10(y))
            })
            .collect();
        xs.extend(pts.iter().map(|p| p.0));
        ys.extend(pts.iter().filter(|p| p.0.is_finite()).map(|p| p.1));
        items.push(Item::Markers {
            points: pts.clone(),
            color: Rgba::palette(i),
            size: 3,
            label: None,
        });
        items.push(line(pts, i, Some(label(i))));
    }
    let xb = bounds(xs.into_iter(), 0.05, (-4.0, 0.0));
    let yb = bounds(ys.into_iter(), 0.05, (-16.0, 0.0));
    Panel {
        id,
        title,
        frame,
        x: Axis::log10(x.0, xb.0, xb.1.max(xb.0 + 1.0)),
        y: Axis::log10(ylabel, yb.0.max(-17.0), yb.1.max(yb.0 + 1.0)),
        equal_aspect: false,
        mesh: true,
        items,
        ..Panel::default()
    }
}

fn convergence(s: &Integrators) -> Vec<Panel> {
    let dts: Vec<Option<f64>> = s.sweeps.dts().into_iter().map(Some).collect();
    let note = progress_note(s);
    let global = Place {
        id: "convergence",
        frame: HALVES[0],
        title: format!(
            "global error at t = {} against dt{note}",
            s.sweeps.t_final()
        ),
    };
    let global = sweep_panel(
        s,
        global,
        ("dt", dts.clone()),
        "error",
        &|i, k| (None, s.sweeps.global[i][k]),
        &|i| {
            let info = s.tracks[i].info;
            format!(
                "{}: slope {:.2} (order {})",
                info.label,
                s.sweeps.fitted(&s.sweeps.global[i]),
                info.order
            )
        },
    );
    let local = Place {
        id: "local",
        frame: HALVES[1],
        title: format!("local error of one step (Stormer: position form){note}"),
    };
    let local = sweep_panel(
        s,
        local,
        ("dt", dts),
        "error",
        &|i, k| (None, s.sweeps.local[i][k]),
        &|i| {
            format!(
                "{}: slope {:.2}",
                s.tracks[i].info.label,
                s.sweeps.fitted(&s.sweeps.local[i])
            )
        },
    );
    vec![global, local]
}

fn work_precision(s: &Integrators) -> Vec<Panel> {
    let none: Vec<Option<f64>> = vec![None; s.sweeps.steps.len()];
    let note = progress_note(s);
    let label = |i: usize| s.tracks[i].info.label.to_string();
    let forces = Place {
        id: "work-forces",
        frame: HALVES[0],
        title: format!(
            "error at t = {} against force evaluations{note}",
            s.sweeps.t_final()
        ),
    };
    let by_forces = sweep_panel(
        s,
        forces,
        ("force evaluations", none.clone()),
        "error",
        &|i, k| s.sweeps.work[i][k].map_or((None, f64::NAN), |w| (Some(w.forces as f64), w.error)),
        &label,
    );
    let time = Place {
        id: "work-time",
        frame: HALVES[1],
        title: format!("error against wall time{note}"),
    };
    let by_time = sweep_panel(
        s,
        time,
        ("milliseconds", none),
        "error",
        &|i, k| {
            s.sweeps.work[i][k].map_or((None, f64::NAN), |w| (Some(w.millis.max(1e-4)), w.error))
        },
        &label,
    );
    vec![by_forces, by_time]
}
