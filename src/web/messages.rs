//! postMessage between an embedded scene and the page that embeds it
//! (DESIGN.md: share/embed, postMessage; `www/embed.js` is the host side).
//!
//! Out, to `window.parent` when the scene runs in a frame, after a drawing
//! at most every 250 ms (and at once when paused):
//! `{"source": "particle-lab", "type": "state", "scene", "steps", "playing",
//!   "status": "ok" | "diverged", "diverged": message | null,
//!   "params": {NAME: VALUE}, "observables": {NAME: NUMBER | null}}`.
//! In: `{"target": "particle-lab", "type": "set", "params": {NAME: VALUE}}`,
//! `{"target": "particle-lab", "type": "play" | "pause" | "reset"}`,
//! `{"target": "particle-lab", "type": "step", "n": N}`. A message it cannot
//! take is answered with `{"source": "particle-lab", "type": "error",
//! "message": "..."}`; clamped or ignored values with `"type": "notes"`.

use super::dom::window;
use super::host::Shared;
use serde_json::{json, Value};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::MessageEvent;

/// What a host page may ask.
pub enum Command {
    Set(Vec<(String, String)>),
    Play(bool),
    Reset,
    Step(u64),
}

/// At most this many steps per "step" message.
const MAX_STEPS: u64 = 100_000;

/// The command in a message, None if the message is not for us, or why it
/// cannot be taken.
pub fn parse(text: &str) -> Option<Result<Command, String>> {
    let v: Value = serde_json::from_str(text).ok()?;
    if v.get("target")?.as_str()? != "particle-lab" {
        return None;
    }
    let kind = v.get("type").and_then(Value::as_str).unwrap_or("");
    Some(match kind {
        "set" => match v.get("params").and_then(Value::as_object) {
            Some(map) => Ok(Command::Set(
                map.iter()
                    .map(|(k, v)| {
                        let raw = match v {
                            Value::String(s) => s.clone(),
                            Value::Array(items) => items
                                .iter()
                                .map(|i| i.as_str().map_or_else(|| i.to_string(), str::to_string))
                                .collect::<Vec<_>>()
                                .join(","),
                            other => other.to_string(),
                        };
                        (k.clone(), raw)
                    })
                    .collect(),
            )),
            None => Err("a 'set' message needs \"params\": {NAME: VALUE}".into()),
        },
        "play" => Ok(Command::Play(true)),
        "pause" => Ok(Command::Play(false)),
        "reset" => Ok(Command::Reset),
        "step" => match v.get("n").map_or(Some(1), Value::as_u64) {
            Some(n) if (1..=MAX_STEPS).contains(&n) => Ok(Command::Step(n)),
            _ => Err(format!(
                "'step' takes \"n\": an integer in [1, {MAX_STEPS}]"
            )),
        },
        other => Err(format!(
            "unknown message type '{other}'; known: set, play, pause, reset, step"
        )),
    })
}

/// True when the page is inside a frame (an embed).
pub fn framed() -> bool {
    window()
        .parent()
        .ok()
        .flatten()
        .is_some_and(|p| p != window())
}

/// Posts a JSON value to the embedding page.
pub fn post(message: &Value) {
    let Ok(Some(parent)) = window().parent() else {
        return;
    };
    if let Ok(js) = js_sys::JSON::parse(&message.to_string()) {
        let _ = parent.post_message(&js, "*");
    }
}

pub fn error(message: &str) {
    post(&json!({ "source": "particle-lab", "type": "error", "message": message }));
}

/// Listens for commands from the embedding page.
pub fn listen(host: &Shared) {
    let host = host.clone();
    let handler = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
        let text = js_sys::JSON::stringify(&e.data())
            .ok()
            .and_then(|s| s.as_string())
            .unwrap_or_default();
        match parse(&text) {
            None => {}
            Some(Err(why)) => error(&why),
            Some(Ok(command)) => host.borrow_mut().obey(command),
        }
    });
    let _ = window().add_event_listener_with_callback("message", handler.as_ref().unchecked_ref());
    handler.forget();
}
