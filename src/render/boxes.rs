//! Layout checks over what a drawing placed: no text over other text, no
//! text outside its panel or the canvas, no legend over plotted data. The
//! native tests run them on every scene at phone, embed and desktop
//! widths; the browser tests run them on what Chromium drew.

use super::chart::Drawing;
use super::text::{Role, TextBox};

/// Pixels two boxes may share before they count as overlapping (glyph
/// boxes include the line gap, so touching lines share a little).
const TOLERANCE: f64 = 1.0;

/// Every problem found, in words naming the panel and the texts.
pub fn check(d: &Drawing) -> Vec<String> {
    let mut problems = Vec::new();
    let canvas = super::text::Rect::new(0.0, 0.0, d.width, d.height);
    let texts: Vec<&TextBox> = d
        .texts
        .iter()
        .filter(|t| !t.text.is_empty() || t.role == Role::Legend)
        .collect();
    for t in &texts {
        if !t.rect.inside(&canvas, TOLERANCE) {
            problems.push(format!(
                "{}: {:?} '{}' leaves the canvas at {:?}",
                t.panel, t.role, t.text, t.rect
            ));
            continue;
        }
        let frame = d.panels.iter().find(|p| p.id == t.panel).map(|p| p.frame);
        if let Some(f) = frame.filter(|f| !t.rect.inside(f, TOLERANCE)) {
            problems.push(format!(
                "{}: {:?} '{}' is cut by its panel's edge ({:?} in {:?})",
                t.panel, t.role, t.text, t.rect, f
            ));
        }
    }
    for (i, a) in texts.iter().enumerate() {
        for b in &texts[i + 1..] {
            if exempt(a, b) || !a.rect.overlaps(&b.rect, TOLERANCE) {
                continue;
            }
            problems.push(format!(
                "{}/{}: {:?} '{}' overlaps {:?} '{}'",
                a.panel, b.panel, a.role, a.text, b.role, b.text
            ));
        }
    }
    for p in d.panels.iter().filter(|p| p.legend_hides > 0) {
        problems.push(format!(
            "{}: the legend hides {} plotted points",
            p.id, p.legend_hides
        ));
    }
    problems
}

/// A legend's own texts lie on its frame.
fn exempt(a: &TextBox, b: &TextBox) -> bool {
    let own = |frame: &TextBox, text: &TextBox| {
        frame.role == Role::Legend
            && text.role == Role::LegendText
            && text.rect.inside(&frame.rect, TOLERANCE)
    };
    own(a, b) || own(b, a)
}
