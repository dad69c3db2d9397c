//! The md scene's figure: the atoms seen along z (darker is deeper), the
//! energies per atom and the temperature and pressure against time.

use super::Md;
use crate::integrators::Integrator;
use crate::render::{finite_range, Axis, Figure, Item, Panel, Rgba};

/// Depth bands of the projection.
const BANDS: usize = 6;

pub fn build(s: &Md) -> Figure {
    Figure {
        panels: vec![atoms(s), energies(s), state(s)],
    }
}

fn atoms(s: &Md) -> Panel {
    let (_, x, _) = s.integrator.state();
    let l = s.system.edge;
    let mut bands: Vec<Vec<(f64, f64)>> = vec![Vec::new(); BANDS];
    for p in x.chunks(3) {
        let z = p[2].rem_euclid(l[2]) / l[2];
        bands[((z * BANDS as f64) as usize).min(BANDS - 1)]
            .push((p[0].rem_euclid(l[0]), p[1].rem_euclid(l[1])));
    }
    let size = if x.len() > 30_000 { 1 } else { 2 };
    let items = bands
        .into_iter()
        .enumerate()
        .map(|(b, points)| {
            let shade = (200.0 - 150.0 * b as f64 / (BANDS - 1) as f64) as u8;
            Item::Markers {
                points,
                color: Rgba(shade / 3, shade / 2, shade, 1.0),
                size,
                label: None,
            }
        })
        .collect();
    Panel {
        id: "atoms",
        title: format!(
            "{} atoms seen along z (darker: larger z), step {}",
            s.system.atoms(),
            s.steps
        ),
        frame: [0.0, 0.0, 0.45, 1.0],
        x: Axis::linear("x", 0.0, l[0]),
        y: Axis::linear("y", 0.0, l[1]),
        equal_aspect: true,
        mesh: false,
        items,
        ..Panel::default()
    }
}

fn series(s: &Md, f: &dyn Fn(&crate::md::thermo::Thermo) -> f64) -> Vec<(f64, f64)> {
    s.history
        .iter()
        .map(|(k, t)| (*k as f64 * s.dt, f(t)))
        .collect()
}

fn bounds(points: &[Vec<(f64, f64)>]) -> (f64, f64) {
    finite_range(points.iter().flatten().map(|p| p.1)).map_or((0.0, 1.0), |(lo, hi)| {
        let pad = 0.05 * (hi - lo).max(1e-6);
        (lo - pad, hi + pad)
    })
}

fn energies(s: &Md) -> Panel {
    let lines = [
        series(s, &|t| t.total_per_atom),
        series(s, &|t| t.potential_per_atom),
    ];
    let (lo, hi) = bounds(&lines);
    let t_max = (s.steps as f64 * s.dt).max(s.dt);
    let [total, pe] = lines;
    Panel {
        id: "energies",
        title: "energy per atom".into(),
        frame: [0.45, 0.0, 1.0, 0.5],
        x: Axis::linear("t", 0.0, t_max),
        y: Axis::linear("E / N", lo, hi),
        equal_aspect: false,
        mesh: true,
        items: vec![
            Item::Line {
                points: total,
                color: Rgba::palette(0),
                width: 2,
                label: Some("total".into()),
            },
            Item::Line {
                points: pe,
                color: Rgba::palette(1),
                width: 2,
                label: Some("potential".into()),
            },
        ],
        ..Panel::default()
    }
}

fn state(s: &Md) -> Panel {
    let lines = [series(s, &|t| t.temperature), series(s, &|t| t.pressure)];
    let (lo, hi) = bounds(&lines);
    let t_max = (s.steps as f64 * s.dt).max(s.dt);
    let [temp, press] = lines;
    Panel {
        id: "state",
        title: "temperature and pressure".into(),
        frame: [0.45, 0.5, 1.0, 1.0],
        x: Axis::linear("t", 0.0, t_max),
        y: Axis::linear("", lo, hi),
        equal_aspect: false,
        mesh: true,
        items: vec![
            Item::Line {
                points: temp,
                color: Rgba::palette(2),
                width: 2,
                label: Some("T".into()),
            },
            Item::Line {
                points: press,
                color: Rgba::palette(3),
                width: 2,
                label: Some("P".into()),
            },
        ],
        ..Panel::default()
    }
}
