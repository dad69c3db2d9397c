//! The state a URL reproduces, Share/Embed links, and the PNG/CSV exports.

use super::Host;
use crate::scenes::query;
use crate::scenes::run::series_csv;
use crate::web::dom::{download, window};
use wasm_bindgen::prelude::*;

impl Host {
    /// The query that reproduces this state: every parameter, the step count
    /// and the speed.
    pub(super) fn state_query(&self, embed: bool) -> String {
        let values: Vec<(&str, String)> = self
            .run
            .params
            .iter()
            .map(|(k, v)| (k, v.to_string()))
            .collect();
        let mut pairs: Vec<(&str, &str)> = vec![("scene", self.spec.name)];
        pairs.extend(values.iter().map(|(k, v)| (*k, v.as_str())));
        let steps = self.run.steps().to_string();
        let speed = self.speed.to_string();
        pairs.push(("steps", &steps));
        pairs.push(("speed", &speed));
        if embed {
            pairs.push(("embed", "1"));
        }
        query::build(pairs)
    }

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
        let embed = window()
            .location()
            .search()
            .unwrap_or_default()
            .contains("embed=1");
        let q = self.state_query(embed);
        if let Ok(h) = window().history() {
            let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(&q));
        }
    }

    pub(super) fn share(&self, embed: bool) {
        let url = self.page_url(&self.state_query(embed));
        let text = if embed {
            format!("<iframe src=\"{url}\" width=\"960\" height=\"640\" style=\"border:0\" title=\"{}\"></iframe>", self.spec.title)
        } else {
            url
        };
        let target = if embed { &self.embed_code } else { &self.share };
        target.set_value(&text);
        target.select();
        // The clipboard may be refused (no permission, no focus): the text
        // stays selected in the box either way.
        let _ = window().navigator().clipboard().write_text(&text);
    }

    pub(super) fn export_csv(&self) {
        let csv: String = self.run.series().iter().map(series_csv).collect();
        let href = format!(
            "data:text/csv;charset=utf-8,{}",
            js_sys::encode_uri_component(&csv)
        );
        download(&href, &format!("{}.csv", self.spec.name));
    }

    pub(super) fn export_png(&self) {
        if let Ok(href) = self.canvas.to_data_url() {
            download(&href, &format!("{}.png", self.spec.name));
        }
    }
}
