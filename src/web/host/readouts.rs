//! The readout panel: the step count and the scene's observables, built
//! once and then only their changed texts set.

use super::Host;
use crate::web::dom::{append, attr, el};

impl Host {
    /// The step count and the observables. The rows are built once and
    /// then only their changed texts are set, so a frame does not rebuild
    /// (and re-lay out) the readout panel.
    pub(super) fn render_readouts(&self) {
        let mut values = vec![(
            "steps".to_string(),
            "step".to_string(),
            self.run.steps().to_string(),
        )];
        values.extend(
            self.run
                .observables()
                .into_iter()
                .map(|o| (o.name, o.label, o.reading.text())),
        );
        let mut shown = self.readout_cells.borrow_mut();
        let same_rows = shown.len() == values.len()
            && shown
                .iter()
                .zip(&values)
                .all(|((name, _, _), v)| *name == v.0);
        if !same_rows {
            self.readouts.set_inner_html("");
            shown.clear();
            for (name, label, text) in values {
                let row = el("div", "readout", "");
                append(&row, &el("span", "name", &label));
                let out = el("output", "", &text);
                attr(&out, "id", &format!("obs-{name}"));
                append(&row, &out);
                append(&self.readouts, &row);
                shown.push((name, out, text));
            }
            return;
        }
        for ((_, out, last), (_, _, text)) in shown.iter_mut().zip(values) {
            if *last != text {
                out.set_text_content(Some(&text));
                *last = text;
            }
        }
    }
}
