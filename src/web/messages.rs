//! postMessage between an embedded scene and the page that embeds it: the
//! browser half. What the messages mean is parsed in
//! `crate::page::command`, natively tested; this module only sends and
//! listens.

use super::dom::window;
use super::host::Shared;
use crate::page::command;
use serde_json::{json, Value};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::MessageEvent;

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
        match command::from_message(&text) {
            None => {}
            Some(Err(why)) => error(&why),
            Some(Ok(c)) => host.borrow_mut().obey(c),
        }
    });
    let _ = window().add_event_listener_with_callback("message", handler.as_ref().unchecked_ref());
    handler.forget();
}
