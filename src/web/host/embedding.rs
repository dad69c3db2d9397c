//! The host's side of embedding: commands from the embedding page and the
//! state posted back to it (the protocol is in `web::messages`).

use super::{Host, POST_EVERY_MS};
use crate::web::messages;

impl Host {
    /// A command from the embedding page (see `messages`).
    pub(crate) fn obey(&mut self, command: messages::Command) {
        match command {
            messages::Command::Set(pairs) => {
                let changes: Vec<(&str, String)> =
                    pairs.iter().map(|(k, v)| (k.as_str(), v.clone())).collect();
                let notes = self.set_params(&changes);
                if !notes.is_empty() {
                    messages::post(&serde_json::json!({
                        "source": "particle-lab", "type": "notes", "notes": notes
                    }));
                }
            }
            messages::Command::Play(on) => {
                self.playing = on && self.run.divergence_message().is_none();
                self.update_play();
            }
            messages::Command::Reset => self.reset(),
            messages::Command::Step(n) => {
                self.run.advance(n);
                self.update_url();
            }
        }
        self.dirty = true;
        self.last_post = f64::NEG_INFINITY;
    }

    /// The state message for the embedding page.
    pub(super) fn post_state(&mut self, now: f64) {
        if !self.framed || (self.playing && now - self.last_post < POST_EVERY_MS) {
            return;
        }
        self.last_post = now;
        let observables: serde_json::Map<String, serde_json::Value> = self
            .run
            .observables()
            .into_iter()
            .map(|o| (o.name, o.reading.json()))
            .collect();
        let params: serde_json::Map<String, serde_json::Value> = self
            .run
            .params
            .iter()
            .map(|(k, v)| (k.to_string(), serde_json::to_value(v).unwrap_or_default()))
            .collect();
        let diverged = self.run.divergence_message();
        messages::post(&serde_json::json!({
            "source": "particle-lab",
            "type": "state",
            "scene": self.spec.name,
            "steps": self.run.steps(),
            "playing": self.playing,
            "status": if diverged.is_some() { "diverged" } else { "ok" },
            "diverged": diverged,
            "params": params,
            "observables": observables,
        }));
    }
}
