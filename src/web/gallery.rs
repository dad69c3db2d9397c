//! The gallery: a card per scene with its lesson and a live thumbnail (the
//! scene's default figure, drawn by the same code as the scene page).

use super::canvas::{MeasuredCanvas, TextSizes};
use super::dom::{append, attr, el, typed};
use crate::render::chart;
use crate::scenes::{registry, Params, Run};
use plotters::prelude::IntoDrawingArea;
use web_sys::{Element, HtmlCanvasElement};

pub fn mount(root: &Element, message: Option<String>) {
    let page = el("div", "gallery", "");
    let head = el("header", "gallery-head", "");
    append(&head, &el("h1", "", "particle-lab"));
    append(
        &head,
        &el("p", "lesson", "The ETH notes \"Simulations using particles\" as scenes you can run: every parameter is a slider."),
    );
    append(&page, &head);
    if let Some(m) = message {
        let n = el("p", "notice", &m);
        attr(&n, "role", "status");
        attr(&n, "id", "notices");
        append(&page, &n);
    }
    let cards = el("div", "cards", "");
    let sizes = TextSizes::default();
    for spec in registry() {
        let card = el("a", "card", "");
        attr(&card, "href", &format!("?scene={}", spec.name));
        attr(&card, "data-scene", spec.name);
        let thumb: HtmlCanvasElement = typed("canvas", "thumb");
        thumb.set_width(640);
        thumb.set_height(384);
        attr(&thumb, "aria-hidden", "true");
        append(&card, &thumb);
        append(&card, &el("h2", "", spec.title));
        append(&card, &el("p", "", spec.lesson));
        append(&card, &el("p", "notes", &format!("notes {}", spec.notes)));
        append(&cards, &card);
        let mut run = Run::new(spec, Params::defaults(spec.params));
        let (steps, panel) = spec.thumbnail;
        run.advance(steps);
        if let Some(backend) = MeasuredCanvas::new(&thumb, &sizes) {
            let area = backend.into_drawing_area();
            let _ = chart::draw(&area, &run.figure().thumbnail(panel), 1.2);
            let _ = area.present();
        }
    }
    append(&page, &cards);
    append(root, &page);
}
