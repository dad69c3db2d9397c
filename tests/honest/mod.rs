//! What "reads honestly" means, shared by the scene and fuzz tests:
//! nothing a reader sees says "undefined", "NaN", "Infinity" or
//! "unbounded", and every number readout is finite.

use particle_lab::render::{Figure, Item};
use particle_lab::scenes::{Reading, Run};

pub const BANNED: [&str; 4] = ["undefined", "NaN", "Infinity", "unbounded"];

/// Every text the page or the CLI shows of a run.
pub fn texts(run: &Run) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for o in run.observables() {
        out.extend([o.label, o.reading.text()]);
    }
    for s in run.series() {
        out.push(s.name);
        out.extend(s.columns);
    }
    out.extend(figure_texts(&run.figure()));
    out.extend(run.divergence_message());
    out.extend(run.notes().iter().cloned());
    out.extend(run.inactive().iter().map(|(_, why)| why.to_string()));
    out.extend(run.still().map(String::from));
    out.push(run.describe());
    out
}

pub fn figure_texts(f: &Figure) -> Vec<String> {
    let mut out = Vec::new();
    for p in &f.panels {
        out.extend([p.title.clone(), p.x.label.clone(), p.y.label.clone()]);
        out.extend(p.colorbar.iter().map(|c| c.label.clone()));
        for item in &p.items {
            match item {
                Item::Line { label, .. }
                | Item::Markers { label, .. }
                | Item::Rects { label, .. } => out.extend(label.clone()),
                Item::Text { text, .. } => out.push(text.clone()),
                Item::Field { scale, .. } => out.push(scale.label.clone()),
            }
        }
    }
    out
}

/// What a reader would find wrong: a non-finite number readout, or a
/// shown text with a banned word.
pub fn problems(run: &Run) -> Vec<String> {
    let mut out = Vec::new();
    for o in run.observables() {
        if let Reading::Number { value, .. } = o.reading {
            if !value.is_finite() {
                out.push(format!("readout {} = {value}", o.name));
            }
        }
    }
    for t in texts(run) {
        for word in BANNED {
            if t.contains(word) {
                out.push(format!("'{t}' says {word}"));
            }
        }
    }
    out
}

#[allow(dead_code)] // the fuzz test collects problems instead
pub fn assert_honest(run: &Run, when: &str) {
    let found = problems(run);
    assert!(
        found.is_empty(),
        "{} ({when}, {:?}): {found:?}",
        run.spec.name,
        run.params.changed_pairs()
    );
}
