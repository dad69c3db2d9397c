//! The scene host: one scene on a page, its controls and the animation
//! loop. The URL state and exports (`state`), the readouts (`readouts`),
//! the event wiring (`wiring`) and embedding (`embedding`) are its parts.

mod embedding;
mod readouts;
mod state;
mod wiring;

use wiring::{wire_keys, wire_pointer, wire_toolbar};

use super::canvas::{MeasuredCanvas, TextSizes};
use super::controls::{self, Control};
use super::dom::{append, attr, el, on, show, typed, window};
use super::messages;
use crate::render::chart::{self, PanelLayout};
use crate::scenes::{query, Params, Run, SceneSpec};
use plotters::prelude::IntoDrawingArea;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Element, HtmlCanvasElement, HtmlInputElement};

/// A URL may ask for this many steps at the most (replayed on load).
const MAX_REPLAY: u64 = 1_000_000;
const MAX_SPEED: u64 = 1000;
/// Milliseconds of background work per animation frame.
const SLICE_MS: f64 = 12.0;
/// At most one state message to an embedding page per this many ms.
const POST_EVERY_MS: f64 = 250.0;

pub struct Host {
    spec: &'static SceneSpec,
    run: Run,
    playing: bool,
    speed: u64,
    canvas: HtmlCanvasElement,
    layouts: Vec<PanelLayout>,
    /// Text sizes measured so far (labels repeat from frame to frame).
    text_sizes: TextSizes,
    /// The readout rows shown: observable name, its output element, its text.
    readout_cells: RefCell<Vec<(String, web_sys::Element, String)>>,
    /// Running means of the milliseconds a frame spends stepping and drawing.
    costs: (f64, f64),
    /// Inside a frame: the state is posted to the embedding page.
    framed: bool,
    last_post: f64,
    controls: Vec<(&'static str, Control)>,
    readouts: Element,
    status: Element,
    notices: Element,
    progress: Element,
    play: Element,
    speed_input: HtmlInputElement,
    share: HtmlInputElement,
    embed_code: HtmlInputElement,
    dirty: bool,
}

pub type Shared = Rc<RefCell<Host>>;

/// Mounts `spec` into `root`, with the state read from URL pairs. Bad
/// pairs are named in a notice and ignored; clamped values are noted.
pub fn mount(
    root: &Element,
    spec: &'static SceneSpec,
    pairs: &[(String, String)],
    embed: bool,
) -> Shared {
    let mut params = Params::defaults(spec.params);
    let scene_pairs = pairs
        .iter()
        .filter(|(k, _)| !query::HOST_KEYS.contains(&k.as_str()));
    let parsed = params.apply(scene_pairs.map(|(k, v)| (k.as_str(), v.as_str())));
    let mut messages: Vec<String> = parsed.notes;
    messages.extend(
        parsed
            .errors
            .into_iter()
            .map(|e| format!("ignored: {}", e.message)),
    );
    let steps = host_number(pairs, "steps", (0, 0, MAX_REPLAY), &mut messages);
    let speed = host_number(pairs, "speed", (spec.speed, 1, MAX_SPEED), &mut messages);

    let page = el("div", if embed { "scene embed" } else { "scene" }, "");
    if !embed {
        let head = el("header", "scene-head", "");
        let back = el("a", "back", "← all scenes");
        attr(&back, "href", "./");
        append(&head, &back);
        append(&head, &el("h1", "", spec.title));
        append(
            &head,
            &el(
                "p",
                "lesson",
                &format!("{} (notes {})", spec.lesson, spec.notes),
            ),
        );
        append(&page, &head);
    }
    let notices = el("div", "notices", "");
    attr(&notices, "role", "status");
    attr(&notices, "id", "notices");
    append(&page, &notices);
    let status = el("div", "banner diverged", "");
    attr(&status, "id", "status");
    attr(&status, "role", "alert");
    show(&status, false);
    append(&page, &status);
    let progress = el("div", "progress", "");
    attr(&progress, "id", "progress");
    attr(&progress, "role", "progressbar");
    attr(&progress, "aria-valuemin", "0");
    attr(&progress, "aria-valuemax", "100");
    append(&progress, &el("div", "bar", ""));
    append(&progress, &el("span", "label", ""));
    show(&progress, false);

    let canvas: HtmlCanvasElement = typed("canvas", "figure");
    canvas.set_id("figure");
    attr(&canvas, "role", "img");
    attr(&canvas, "aria-label", &format!("{} figure", spec.title));
    let stage = el("div", "stage", "");
    append(&stage, &canvas);
    let body = el("div", "scene-body", "");
    let main_col = el("div", "main-col", "");
    append(&body, &main_col);
    append(&main_col, &progress);
    append(&main_col, &stage);

    let toolbar = el("div", "toolbar", "");
    attr(&toolbar, "role", "toolbar");
    let play = button(&toolbar, "play", "Play");
    let step = button(&toolbar, "step", "Step");
    let reset = button(&toolbar, "reset", "Reset");
    let speed_label = el("label", "", "steps per frame ");
    let speed_input: HtmlInputElement = typed("input", "number");
    speed_input.set_id("speed");
    speed_input.set_type("number");
    speed_input.set_min("1");
    speed_input.set_max(&MAX_SPEED.to_string());
    speed_input.set_value(&speed.to_string());
    append(&speed_label, &speed_input);
    append(&toolbar, &speed_label);
    let share_btn = button(&toolbar, "share", "Share");
    let embed_btn = button(&toolbar, "embed", "Embed");
    let png = button(&toolbar, "png", "PNG");
    let csv = button(&toolbar, "csv", "CSV");
    append(&main_col, &toolbar);

    let links = el("div", "links", "");
    let share: HtmlInputElement = labelled_output(&links, "share-link", "link to this state");
    let embed_code: HtmlInputElement = labelled_output(&links, "embed-code", "iframe snippet");
    append(&main_col, &links);

    let panel = el("section", "controls", "");
    attr(&panel, "aria-label", "parameters");
    let readouts = el("section", "readouts", "");
    attr(&readouts, "aria-live", "polite");
    attr(&readouts, "aria-label", "observables");
    attr(&readouts, "id", "readouts");
    append(&main_col, &readouts);
    append(&body, &panel);
    append(&page, &body);
    append(root, &page);

    let mut run = Run::new(spec, params);
    run.advance(steps);
    let host = Rc::new(RefCell::new(Host {
        spec,
        run,
        playing: false,
        speed,
        canvas,
        layouts: Vec::new(),
        text_sizes: TextSizes::default(),
        readout_cells: RefCell::new(Vec::new()),
        costs: (0.0, 0.0),
        framed: messages::framed(),
        last_post: f64::NEG_INFINITY,
        controls: Vec::new(),
        readouts,
        status,
        notices,
        progress,
        play: play.clone(),
        speed_input,
        share,
        embed_code,
        dirty: true,
    }));

    let weak = Rc::downgrade(&host);
    let changed = move |name: &str, raw: String| {
        if let Some(h) = weak.upgrade() {
            h.borrow_mut().set_params(&[(name, raw)]);
        }
    };
    let built: Vec<(&'static str, Control)> = spec
        .params
        .iter()
        .map(|p| (p.name, controls::build(&panel, p, changed.clone())))
        .collect();
    host.borrow_mut().controls = built;

    wire_toolbar(
        &host,
        [&play, &step, &reset, &share_btn, &embed_btn, &png, &csv],
    );
    wire_pointer(&host);
    wire_keys(&host);
    messages::listen(&host);
    {
        let h = host.borrow();
        h.show_messages(&messages);
        h.sync_controls();
        h.update_url();
    }
    start_loop(&host);
    let h = host.clone();
    on(&window(), "resize", move |_| h.borrow_mut().dirty = true);
    host
}

fn button(parent: &Element, id: &str, text: &str) -> Element {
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

/// An integer host setting from the URL (steps, speed), clamped with a note.
fn host_number(
    pairs: &[(String, String)],
    key: &str,
    (default, lo, hi): (u64, u64, u64),
    messages: &mut Vec<String>,
) -> u64 {
    let Some((_, raw)) = pairs.iter().rev().find(|(k, _)| k == key) else {
        return default;
    };
    match raw.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => {
            let v = x.round().clamp(lo as f64, hi as f64) as u64;
            if v as f64 != x {
                messages.push(format!("{key} = {raw} is outside [{lo}, {hi}]; set to {v}"));
            }
            v
        }
        _ => {
            messages.push(format!(
                "ignored: {key}: '{raw}' is not a number; expected an integer in [{lo}, {hi}]"
            ));
            lo
        }
    }
}

impl Host {
    /// Applies raw parameter values (the scene starts over unless only live
    /// ones changed) and shows what was clamped or refused.
    fn set_params(&mut self, changes: &[(&str, String)]) -> Vec<String> {
        let mut params = self.run.params.clone();
        let parsed = params.apply(changes.iter().map(|(k, v)| (*k, v.as_str())));
        let mut messages = parsed.notes;
        messages.extend(
            parsed
                .errors
                .into_iter()
                .map(|e| format!("ignored: {}", e.message)),
        );
        self.show_messages(&messages);
        self.run.reconfigure(params);
        self.sync_controls();
        self.update_url();
        self.dirty = true;
        messages
    }

    /// Sets one parameter from raw text, as a control would.
    pub fn set_param(&mut self, name: &str, raw: &str) {
        let _ = self.set_params(&[(name, raw.to_string())]);
    }

    /// Draws now instead of at the next animation frame.
    pub fn render_now(&mut self) {
        self.dirty = false;
        self.render();
    }

    pub fn canvas(&self) -> &HtmlCanvasElement {
        &self.canvas
    }

    pub fn run(&self) -> &Run {
        &self.run
    }

    fn reset(&mut self) {
        self.run = Run::new(self.spec, self.run.params.clone());
        self.playing = false;
        self.update_play();
        self.update_url();
        self.dirty = true;
    }

    fn sync_controls(&self) {
        for (name, c) in &self.controls {
            if let Some(v) = self.run.params.get(name) {
                c.show(v);
            }
        }
    }

    fn show_messages(&self, messages: &[String]) {
        self.notices.set_inner_html("");
        for m in messages {
            let n = el("p", "notice", m);
            append(&self.notices, &n);
        }
    }

    fn update_play(&self) {
        self.play
            .set_text_content(Some(if self.playing { "Pause" } else { "Play" }));
        attr(
            &self.play,
            "aria-pressed",
            if self.playing { "true" } else { "false" },
        );
    }

    /// One animation frame: advance if playing, draw if anything changed.
    fn frame(&mut self) {
        let perf = window().performance();
        let now = || perf.as_ref().map_or(0.0, |p| p.now());
        if self.playing {
            let begin = now();
            self.run.advance(self.speed);
            self.costs.0 = 0.9 * self.costs.0 + 0.1 * (now() - begin);
            self.dirty = true;
            if self.run.divergence_message().is_some() {
                self.playing = false;
                self.update_play();
                self.update_url();
            }
        }
        self.background_work();
        if self.dirty {
            self.dirty = false;
            let begin = now();
            self.render();
            self.costs.1 = 0.9 * self.costs.1 + 0.1 * (now() - begin);
            // What a frame costs, for scripts/bench-frames.mjs.
            attr(
                &self.canvas,
                "data-step-ms",
                &format!("{:.2}", self.costs.0),
            );
            attr(
                &self.canvas,
                "data-render-ms",
                &format!("{:.2}", self.costs.1),
            );
            self.post_state(now());
        }
    }

    /// A slice of the scene's background sweeps (about 12 ms, so the page
    /// keeps its frame rate), with the progress shown.
    fn background_work(&mut self) {
        let perf = window().performance();
        let clock = || perf.as_ref().map_or(0.0, |p| p.now());
        match self.run.work(&clock, SLICE_MS) {
            Some(done) => {
                let pct = format!("{:.0}", 100.0 * done);
                attr(&self.progress, "aria-valuenow", &pct);
                if let Some(bar) = self.progress.first_element_child() {
                    attr(&bar, "style", &format!("width: {pct}%"));
                }
                if let Some(label) = self.progress.last_element_child() {
                    let what = self.run.work_label();
                    label.set_text_content(Some(&format!("{what}: {pct}%")));
                }
                show(&self.progress, true);
                self.dirty = true;
            }
            None if !self.progress.has_attribute("hidden") => {
                show(&self.progress, false);
                self.dirty = true;
            }
            None => {}
        }
    }

    fn render(&mut self) {
        let dpr = window().device_pixel_ratio().max(1.0);
        let css_w = self
            .canvas
            .parent_element()
            .map_or(900, |p| p.client_width())
            .clamp(320, 1400) as f64;
        let css_h = (css_w * 0.6).round();
        let (w, h) = ((css_w * dpr).round() as u32, (css_h * dpr).round() as u32);
        if self.canvas.width() != w || self.canvas.height() != h {
            self.canvas.set_width(w);
            self.canvas.set_height(h);
            let style = self.canvas.style();
            let _ = style.set_property("width", &format!("{css_w}px"));
            let _ = style.set_property("height", &format!("{css_h}px"));
        }
        if let Some(backend) = MeasuredCanvas::new(&self.canvas, &self.text_sizes) {
            let root = backend.into_drawing_area();
            match chart::draw(&root, &self.run.figure(), dpr) {
                Ok(layouts) => self.layouts = layouts,
                Err(e) => self.show_messages(&[format!("drawing failed: {e}")]),
            }
            let _ = root.present();
        }
        self.render_readouts();
        match self.run.divergence_message() {
            Some(msg) => {
                self.status.set_text_content(Some(&msg));
                show(&self.status, true);
            }
            None => show(&self.status, false),
        }
        attr(&self.canvas, "data-steps", &self.run.steps().to_string());
    }
}

fn start_loop(host: &Shared) {
    // The frame closure re-schedules itself, so it must be reachable from itself.
    type Frame = Rc<RefCell<Option<Closure<dyn FnMut()>>>>;
    let cell: Frame = Rc::new(RefCell::new(None));
    let again = cell.clone();
    let h = host.clone();
    *cell.borrow_mut() = Some(Closure::new(move || {
        h.borrow_mut().frame();
        if let Some(f) = again.borrow().as_ref() {
            let _ = window().request_animation_frame(f.as_ref().unchecked_ref());
        }
    }));
    let first = cell.borrow();
    if let Some(f) = first.as_ref() {
        let _ = window().request_animation_frame(f.as_ref().unchecked_ref());
    }
}
