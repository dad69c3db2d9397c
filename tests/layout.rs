#![cfg(not(target_arch = "wasm32"))]

//! Every scene's figure, in every view, at load and after playing, laid
//! out at a phone's, an embed's and a desktop's canvas width: no text over
//! other text, none cut by its panel or the canvas, no legend over data.
//! Text is measured with the bundled font; the Playwright tests run the
//! same checks on what Chromium drew.

use particle_lab::render::{boxes, native};
use particle_lab::scenes::{registry, Kind, Params, Run, SceneSpec};

/// Canvas widths in CSS pixels and device pixel ratios: a 390 px phone at
/// 3, the 960 x 640 embed (beside the parameter column) at 1, a 1920 px
/// desktop at 1 and 2.
const WIDTHS: [(f64, f64); 4] = [(362.0, 3.0), (610.0, 1.0), (1060.0, 1.0), (1060.0, 2.0)];

/// Parameter sets to look at: the defaults, then each option of each
/// choice on its own.
fn variants(spec: &SceneSpec) -> Vec<Vec<(&'static str, &'static str)>> {
    let mut out = vec![Vec::new()];
    for p in spec.params {
        if let Kind::Choice { options } = &p.kind {
            for (name, _) in options.iter().filter(|(n, _)| *n != p.default) {
                out.push(vec![(p.name, *name)]);
            }
        }
    }
    out
}

fn problems_of(run: &Run, what: &str) -> Vec<String> {
    let fig = run.figure();
    WIDTHS
        .iter()
        .flat_map(|&(w, dpr)| {
            let d = native::measure(&fig, w, dpr).expect("the figure draws");
            boxes::check(&d)
                .into_iter()
                .map(move |p| format!("{what} at {w} px x {dpr}: {p}"))
        })
        .collect()
}

#[test]
fn every_scene_is_readable_at_every_width() {
    let mut problems = Vec::new();
    for spec in registry() {
        for set in variants(spec) {
            let mut params = Params::defaults(spec.params);
            for (k, v) in &set {
                params.set_raw(k, v).expect("a declared option");
            }
            let what = format!("{} {:?}", spec.name, set);
            let mut run = Run::new(spec, params);
            problems.extend(problems_of(&run, &format!("{what} at load")));
            run.advance(spec.speed * 30);
            // A clock that moves 10 ms a reading: timing batches end at once.
            let t = std::cell::Cell::new(0.0);
            run.finish_work(&|| {
                t.set(t.get() + 10.0);
                t.get()
            });
            problems.extend(problems_of(&run, &format!("{what} after play")));
        }
    }
    let shown: Vec<&String> = problems.iter().take(60).collect();
    assert!(
        problems.is_empty(),
        "{} layout problems, first ones:\n{}",
        problems.len(),
        shown
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
}
