//! The solvers view: the direct sum, the treecode and VIC on subsets of the
//! current particles (`vortex::compare`), time per velocity evaluation and
//! error against the direct sum against N, with the crossover N marked.

use crate::render::{finite_range, log10, Axis, Item, Panel, Rgba};
use crate::scenes::Series;
use crate::vortex::compare::Comparison;
use crate::vortex::{Simulation, SolverKind};

/// The ladder of N (each capped at the particle count).
const SIZES: [usize; 7] = [100, 250, 500, 1000, 2000, 5000, 10_000];

/// The three solvers on this run's particles: the treecode with the run's
/// theta and p if it uses the treecode (else 0.5 and 4), VIC on the
/// particles' lattice.
pub fn comparison(sim: &Simulation) -> Result<Comparison, String> {
    let tree = match sim.solver_kind() {
        t @ SolverKind::Treecode { .. } => t,
        _ => SolverKind::Treecode {
            theta: 0.5,
            order: 4,
        },
    };
    let h = sim
        .particles
        .spacing
        .ok_or("a sheet has no lattice for VIC's mesh")?;
    let mut sizes = SIZES.to_vec();
    sizes.push(sim.particles.len());
    Comparison::new(
        sim,
        &[SolverKind::Direct, tree, SolverKind::Vic { mesh_h: h }],
        &sizes,
    )
}

pub fn series(c: &Comparison) -> Series {
    let code = |k: &SolverKind| match k {
        SolverKind::Direct => 0.0,
        SolverKind::Treecode { .. } => 1.0,
        SolverKind::Vic { .. } => 2.0,
    };
    Series::new(
        "solvers",
        &["solver", "n", "error", "ms", "work"],
        c.rows
            .iter()
            .map(|r| vec![code(&r.solver), r.n as f64, r.error, r.ms, r.work as f64])
            .collect(),
    )
}

/// Time and error against N, one line per solver, the crossovers marked.
pub fn panels(c: &Comparison) -> Vec<Panel> {
    let kinds: Vec<SolverKind> = {
        let mut k: Vec<SolverKind> = Vec::new();
        for r in &c.rows {
            if !k.contains(&r.solver) {
                k.push(r.solver);
            }
        }
        k
    };
    let line = |kind: &SolverKind, f: &dyn Fn(&crate::vortex::compare::Row) -> f64| {
        c.rows
            .iter()
            .filter(|r| r.solver == *kind)
            .map(|r| (log10(r.n as f64), log10(f(r))))
            .collect::<Vec<_>>()
    };
    let xs = finite_range(c.rows.iter().map(|r| log10(r.n as f64))).unwrap_or((2.0, 4.0));
    let x = Axis::log10("particles N", xs.0 - 0.1, xs.1 + 0.1);
    let mut time_items = Vec::new();
    let mut error_items = Vec::new();
    for (i, k) in kinds.iter().enumerate() {
        time_items.extend(Item::marked_line(
            line(k, &|r| r.ms),
            i,
            Some(k.label().into()),
        ));
        if *k != SolverKind::Direct {
            error_items.extend(Item::marked_line(
                line(k, &|r| r.error),
                i,
                Some(k.name().into()),
            ));
        }
    }
    let ts = finite_range(c.rows.iter().map(|r| log10(r.ms))).unwrap_or((-3.0, 1.0));
    let mut crossings = Vec::new();
    for k in kinds.iter().filter(|k| **k != SolverKind::Direct) {
        if let Some(n) = c.crossover(k) {
            let at = log10(n);
            time_items.push(Item::Line {
                points: vec![(at, ts.0 - 0.2), (at, ts.1 + 0.2)],
                color: Rgba::GREY,
                width: 1,
                label: None,
            });
            crossings.push(format!("{} from N ≈ {n:.0}", k.name()));
        }
    }
    let title = if crossings.is_empty() {
        "ms per velocity evaluation (no crossover measured)".to_string()
    } else {
        format!(
            "ms per evaluation; faster than direct: {}",
            crossings.join(", ")
        )
    };
    let es = finite_range(
        c.rows
            .iter()
            .filter(|r| r.solver != SolverKind::Direct)
            .map(|r| log10(r.error)),
    )
    .unwrap_or((-6.0, 0.0));
    vec![
        Panel {
            id: "solver_time",
            title,
            frame: [0.0, 0.0, 0.5, 1.0],
            x: x.clone(),
            y: Axis::log10("ms", ts.0 - 0.2, ts.1 + 0.2),
            mesh: true,
            items: time_items,
            ..Panel::default()
        },
        Panel {
            id: "solver_error",
            title: "velocity error against the direct sum".into(),
            frame: [0.5, 0.0, 1.0, 1.0],
            x,
            y: Axis::log10("relative error", es.0 - 0.3, es.1 + 0.3),
            mesh: true,
            items: error_items,
            ..Panel::default()
        },
    ]
}
