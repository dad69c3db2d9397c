//! Issue 14's particle race: the Barnes-Hut treecode (theta 0.5, p 4,
//! leaves of 16) against the direct sum for 10^3 to 10^5 mixed-sign
//! charges in the unit square, the field at every particle. Above 10^4
//! the direct sum is timed on the first `DIRECT_TARGETS` targets and
//! scaled by N / DIRECT_TARGETS (its cost is exactly linear in targets);
//! the treecode's and the FMM's errors are measured on those same targets.

use super::{time_per_run, Table};
use crate::fast_summation::choices::{particles, Distribution};
use crate::fast_summation::{direct_sum, Fmm, Params, Smoothing, Treecode};

const SIZES: [usize; 6] = [300, 1_000, 3_000, 10_000, 30_000, 100_000];
const DIRECT_TARGETS: usize = 2_000;
const BATCH_MS: f64 = 5.0;
/// The FMM's order: at theta 0.5 its error is below the treecode's at p 4.
const FMM_ORDER: usize = 6;
const BATCHES: u32 = 3;

fn mixed(n: usize) -> (Vec<[f64; 2]>, Vec<f64>) {
    particles(Distribution::Uniform, n, 2026)
}

pub fn fast_summation(clock: &dyn Fn() -> f64) -> Table {
    let mut rows = Vec::new();
    let mut total_ms = 0.0;
    let kernel = Smoothing::Point;
    for n in SIZES {
        let (pts, qs) = mixed(n);
        let targets = n.min(if n > 10_000 { DIRECT_TARGETS } else { n });
        let sub = &pts[..targets];
        let reference = direct_sum(&pts, &qs, sub, &kernel, false);
        let scale = n as f64 / targets as f64;
        let direct_ms = scale
            * time_per_run(clock, BATCH_MS, BATCHES, || {
                std::hint::black_box(direct_sum(&pts, &qs, sub, &kernel, false));
            });
        let params = Params::default();
        let tree = Treecode::new(&pts, &qs, params).expect("finite charges");
        let on_sub = tree.evaluate(sub, &kernel, false);
        let counters = tree.evaluate(&pts, &kernel, false).counters;
        let tree_ms = time_per_run(clock, BATCH_MS, BATCHES, || {
            let t = Treecode::new(&pts, &qs, params).expect("finite charges");
            std::hint::black_box(t.evaluate(&pts, &kernel, false));
        });
        let fmm_params = Params {
            order: FMM_ORDER,
            ..params
        };
        let fmm = Fmm::new(&pts, &qs, fmm_params)
            .expect("finite charges")
            .evaluate(&kernel, false);
        let fmm_ms = time_per_run(clock, BATCH_MS, BATCHES, || {
            let f = Fmm::new(&pts, &qs, fmm_params).expect("finite charges");
            std::hint::black_box(f.evaluate(&kernel, false));
        });
        let fmm_error = {
            let sub_eval = crate::fast_summation::Evaluation {
                field: fmm.field[..targets].to_vec(),
                ..fmm.clone()
            };
            sub_eval.relative_error(&reference)
        };
        total_ms += direct_ms + tree_ms + fmm_ms;
        let measured = if targets < n {
            format!("direct on {targets} targets, x{scale:.0}")
        } else {
            "all targets".into()
        };
        rows.push(vec![
            n.to_string(),
            "direct".into(),
            ((n * n) as u64).to_string(),
            "0".into(),
            measured,
            format!("{direct_ms:.3}"),
        ]);
        rows.push(vec![
            n.to_string(),
            format!(
                "tree (pp {}, pc {})",
                counters.particle_particle, counters.particle_cell
            ),
            counters.interactions().to_string(),
            format!("{:.2e}", on_sub.relative_error(&reference)),
            format!("direct / tree {:.1}", direct_ms / tree_ms),
            format!("{tree_ms:.3}"),
        ]);
        let c = fmm.counters;
        rows.push(vec![
            n.to_string(),
            format!(
                "fmm p {FMM_ORDER} (pp {}, m2l {})",
                c.particle_particle, c.cell_cell
            ),
            c.interactions().to_string(),
            format!("{fmm_error:.2e}"),
            format!(
                "direct / fmm {:.1}, tree / fmm {:.1}",
                direct_ms / fmm_ms,
                tree_ms / fmm_ms
            ),
            format!("{fmm_ms:.3}"),
        ]);
    }
    Table {
        title: "fast_summation: treecode (theta 0.5, p 4, leaf 16) and FMM (theta 0.5, p 6) against the direct sum, mixed-sign charges".into(),
        columns: vec!["N", "method", "interactions", "field error", "note", "ms/run"],
        rows,
        total_ms,
    }
}
