//! Thin helpers over web-sys, so the rest of `web` reads as what it builds.

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, Event, HtmlElement, Window};

pub fn window() -> Window {
    web_sys::window().expect("a browser window")
}

pub fn document() -> Document {
    window().document().expect("a document")
}

/// A new element with a class (empty for none) and text (empty for none).
pub fn el(tag: &str, class: &str, text: &str) -> Element {
    let e = document().create_element(tag).expect("create_element");
    if !class.is_empty() {
        e.set_class_name(class);
    }
    if !text.is_empty() {
        e.set_text_content(Some(text));
    }
    e
}

/// A new element of a concrete type.
pub fn typed<T: JsCast>(tag: &str, class: &str) -> T {
    el(tag, class, "")
        .dyn_into::<T>()
        .expect("element of the requested type")
}

pub fn attr(e: &Element, name: &str, value: &str) {
    e.set_attribute(name, value).expect("set_attribute");
}

pub fn append(parent: &Element, child: &Element) {
    parent.append_child(child).expect("append_child");
}

/// Adds an event listener that lives as long as the page.
pub fn on(target: &web_sys::EventTarget, event: &str, handler: impl FnMut(Event) + 'static) {
    let closure = Closure::<dyn FnMut(Event)>::new(handler);
    target
        .add_event_listener_with_callback(event, closure.as_ref().unchecked_ref())
        .expect("add_event_listener");
    closure.forget();
}

pub fn show(e: &Element, visible: bool) {
    if let Some(h) = e.dyn_ref::<HtmlElement>() {
        h.set_hidden(!visible);
    }
}

/// Downloads `href` (a data: URL) as `name`.
pub fn download(href: &str, name: &str) {
    let a: web_sys::HtmlAnchorElement = typed("a", "");
    a.set_href(href);
    a.set_download(name);
    a.click();
}

/// Disables (or enables) a button, saying why in its tooltip.
pub fn set_disabled(e: &Element, disabled: bool, why: &str) {
    if disabled {
        attr(e, "disabled", "");
        attr(e, "title", why);
    } else {
        let _ = e.remove_attribute("disabled");
        let _ = e.remove_attribute("title");
    }
}

/// Element ids of one scene on a page: bare for the app's single scene,
/// prefixed for each scene a course page mounts (several may share a page).
#[derive(Clone, Debug, Default)]
pub struct Ids(pub String);

impl Ids {
    pub fn of(&self, base: &str) -> String {
        format!("{}{}", self.0, base)
    }
}
