//! The elements of a scene page, built in one place and returned, so the
//! host holds them by name instead of looking them up.

use crate::scenes::SceneSpec;
use crate::web::dom::{append, attr, el, show, typed};
use web_sys::{Element, HtmlCanvasElement, HtmlInputElement};

pub struct Elements {
    pub notices: Element,
    /// The divergence banner: its text and its Reset button.
    pub status: Element,
    pub status_text: Element,
    pub status_reset: Element,
    pub progress: Element,
    pub canvas: HtmlCanvasElement,
    pub toolbar: Toolbar,
    pub share: HtmlInputElement,
    pub embed_code: HtmlInputElement,
    pub panel: Element,
    pub readouts: Element,
}

pub struct Toolbar {
    pub play: Element,
    pub step: Element,
    pub reset: Element,
    pub speed: HtmlInputElement,
    pub share: Element,
    pub embed: Element,
    pub png: Element,
    pub csv: Element,
}

/// Builds the page of `spec` into `root`: header (unless embedded), the
/// notices and banners, the figure, the toolbar, links, readouts and the
/// parameter panel.
pub fn build(root: &Element, spec: &SceneSpec, embed: bool, speed: u64) -> Elements {
    let page = el("div", if embed { "scene embed" } else { "scene" }, "");
    if !embed {
        append(&page, &header(spec));
    }
    let notices = el("div", "notices", "");
    attr(&notices, "role", "status");
    attr(&notices, "id", "notices");
    append(&page, &notices);
    let (status, status_text, status_reset) = banner();

    let body = el("div", "scene-body", "");
    let main_col = el("div", "main-col", "");
    let progress = progress_bar();
    append(&main_col, &progress);
    let canvas: HtmlCanvasElement = typed("canvas", "figure");
    canvas.set_id("figure");
    attr(&canvas, "role", "img");
    attr(&canvas, "aria-label", &format!("{} figure", spec.title));
    let stage = el("div", "stage", "");
    // The banner lies over the figure, so its appearance moves nothing.
    append(&stage, &status);
    append(&stage, &canvas);
    append(&main_col, &stage);
    let toolbar = toolbar(speed);
    append(&main_col, &toolbar.0);
    let links = el("div", "links", "");
    let share = labelled_output(&links, "share-link", "link to this state");
    let embed_code = labelled_output(&links, "embed-code", "iframe snippet");
    append(&main_col, &links);
    let readouts = el("section", "readouts", "");
    attr(&readouts, "aria-live", "polite");
    attr(&readouts, "aria-label", "observables");
    attr(&readouts, "id", "readouts");
    append(&main_col, &readouts);
    append(&body, &main_col);
    let panel = el("section", "controls", "");
    attr(&panel, "aria-label", "parameters");
    attr(&panel, "id", "parameters");
    append(&body, &panel);
    append(&page, &body);
    append(root, &page);
    Elements {
        notices,
        status,
        status_text,
        status_reset,
        progress,
        canvas,
        toolbar: toolbar.1,
        share,
        embed_code,
        panel,
        readouts,
    }
}

fn header(spec: &SceneSpec) -> Element {
    let head = el("header", "scene-head", "");
    let back = el("a", "back", "← all scenes");
    attr(&back, "href", "./");
    append(&head, &back);
    append(&head, &el("h1", "", spec.title));
    let lesson = format!("{} (notes {})", spec.lesson, spec.notes);
    append(&head, &el("p", "lesson", &lesson));
    head
}

fn banner() -> (Element, Element, Element) {
    let status = el("div", "banner diverged", "");
    attr(&status, "id", "status");
    attr(&status, "role", "alert");
    let text = el("span", "", "");
    attr(&text, "id", "status-text");
    append(&status, &text);
    let reset = button(&status, "status-reset", "Reset");
    show(&status, false);
    (status, text, reset)
}

fn progress_bar() -> Element {
    let progress = el("div", "progress", "");
    attr(&progress, "id", "progress");
    attr(&progress, "role", "progressbar");
    attr(&progress, "aria-label", "background work");
    attr(&progress, "aria-valuemin", "0");
    attr(&progress, "aria-valuemax", "100");
    append(&progress, &el("div", "bar", ""));
    append(&progress, &el("span", "label", ""));
    attr(&progress, "data-idle", "");
    progress
}

fn toolbar(speed: u64) -> (Element, Toolbar) {
    let bar = el("div", "toolbar", "");
    attr(&bar, "role", "toolbar");
    attr(&bar, "aria-label", "run");
    let play = button(&bar, "play", "Play");
    let step = button(&bar, "step", "Step");
    let reset = button(&bar, "reset", "Reset");
    let label = el("label", "speed", "steps per frame ");
    let input: HtmlInputElement = typed("input", "number");
    input.set_id("speed");
    input.set_type("number");
    input.set_min("1");
    input.set_max(&crate::page::request::MAX_SPEED.to_string());
    input.set_value(&speed.to_string());
    append(&label, &input);
    append(&bar, &label);
    let more = el("span", "more", "");
    let share = button(&more, "share", "Share");
    let embed = button(&more, "embed", "Embed");
    let png = button(&more, "png", "PNG");
    let csv = button(&more, "csv", "CSV");
    append(&bar, &more);
    let jump = el("a", "to-parameters", "Parameters ↓");
    attr(&jump, "href", "#parameters");
    append(&bar, &jump);
    let t = Toolbar {
        play,
        step,
        reset,
        speed: input,
        share,
        embed,
        png,
        csv,
    };
    (bar, t)
}

pub fn button(parent: &Element, id: &str, text: &str) -> Element {
    let b = el("button", "", text);
    attr(&b, "id", id);
    attr(&b, "type", "button");
    append(parent, &b);
    b
}

fn labelled_output(parent: &Element, id: &str, text: &str) -> HtmlInputElement {
    let label = el("label", "", text);
    let input: HtmlInputElement = typed("input", "output");
    input.set_id(id);
    input.set_read_only(true);
    append(&label, &input);
    append(parent, &label);
    input
}
