//! The URL that reproduces the state, Share/Embed links, and the PNG/CSV
//! exports.

use super::Host;
use crate::scenes::run::series_csv;
use crate::web::dom::{download, window};
use wasm_bindgen::prelude::*;

impl Host {
    pub(super) fn page_url(&self, q: &str) -> String {
        let loc = window().location();
        let base = format!(
            "{}{}",
            loc.origin().unwrap_or_default(),
            loc.pathname().unwrap_or_default()
        );
        format!("{base}{q}")
    }

    pub(super) fn update_url(&self) {
        let q = self.session.query(self.session.embed);
        if let Ok(h) = window().history() {
            let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(&q));
        }
    }

    pub(super) fn share(&self, embed: bool) {
        let url = self.page_url(&self.session.query(embed));
        let text = if embed {
            format!(
                "<iframe src=\"{url}\" width=\"960\" height=\"640\" style=\"border:0\" allowfullscreen title=\"{}\"></iframe>",
                self.session.spec().title
            )
        } else {
            url
        };
        let target = if embed {
            &self.els.embed_code
        } else {
            &self.els.share
        };
        target.set_value(&text);
        target.select();
        // The clipboard may be refused (no permission, a frame's policy):
        // the text stays selected in the box, and the refusal is caught.
        let promise = window().navigator().clipboard().write_text(&text);
        let ignore = Closure::<dyn FnMut(JsValue)>::new(|_: JsValue| {});
        let _ = promise.catch(&ignore);
        ignore.forget(); // a few bytes per click, for a rejection nobody must see
    }

    pub(super) fn export_csv(&self) {
        let csv: String = self.session.run.series().iter().map(series_csv).collect();
        let href = format!(
            "data:text/csv;charset=utf-8,{}",
            js_sys::encode_uri_component(&csv)
        );
        download(&href, &format!("{}.csv", self.session.spec().name));
    }

    pub(super) fn export_png(&self) {
        if let Ok(href) = self.els.canvas.to_data_url() {
            download(&href, &format!("{}.png", self.session.spec().name));
        }
    }
}
