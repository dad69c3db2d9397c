//! The scene host: one scene on a page, its controls, the animation loop,
//! the URL state, Share/Embed, and the PNG/CSV exports.

use super::canvas::{MeasuredCanvas, TextSizes};
use super::controls::{self, Control};
use super::dom::{append, attr, document, download, el, on, show, typed, window};
use super::messages;
use crate::render::chart::{self, PanelLayout};
use crate::scenes::run::series_csv;
use crate::scenes::{query, Params, Run, SceneSpec};
use plotters::prelude::IntoDrawingArea;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Element, HtmlCanvasElement, HtmlInputElement, MouseEvent};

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

    /// A command from the embedding page (see `messages`).
    pub(super) fn obey(&mut self, command: messages::Command) {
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
    fn post_state(&mut self, now: f64) {
        if !self.framed || (self.playing && now - self.last_post < POST_EVERY_MS) {
            return;
        }
        self.last_post = now;
        let number =
            |x: f64| serde_json::Number::from_f64(x).map_or(serde_json::Value::Null, Into::into);
        let observables: serde_json::Map<String, serde_json::Value> = self
            .run
            .observables()
            .into_iter()
            .map(|o| (o.name, number(o.value)))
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

    /// The query that reproduces this state: every parameter, the step count
    /// and the speed.
    fn state_query(&self, embed: bool) -> String {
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

    fn page_url(&self, q: &str) -> String {
        let loc = window().location();
        let base = format!(
            "{}{}",
            loc.origin().unwrap_or_default(),
            loc.pathname().unwrap_or_default()
        );
        format!("{base}{q}")
    }

    fn update_url(&self) {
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

    /// The step count and the observables. The rows are built once and
    /// then only their changed texts are set, so a frame does not rebuild
    /// (and re-lay out) the readout panel.
    fn render_readouts(&self) {
        let mut values = vec![(
            "steps".to_string(),
            "step".to_string(),
            self.run.steps().to_string(),
        )];
        values.extend(
            self.run
                .observables()
                .into_iter()
                .map(|o| (o.name, o.label, format_readout(o.value))),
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

    fn export_csv(&self) {
        let csv: String = self.run.series().iter().map(series_csv).collect();
        let href = format!(
            "data:text/csv;charset=utf-8,{}",
            js_sys::encode_uri_component(&csv)
        );
        download(&href, &format!("{}.csv", self.spec.name));
    }

    fn export_png(&self) {
        if let Ok(href) = self.canvas.to_data_url() {
            download(&href, &format!("{}.png", self.spec.name));
        }
    }

    fn share(&self, embed: bool) {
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
}

fn format_readout(x: f64) -> String {
    if x.is_nan() {
        "undefined".into()
    } else if x.is_infinite() {
        if x > 0.0 {
            "unbounded".into()
        } else {
            "-unbounded".into()
        }
    } else if x != 0.0 && (x.abs() < 1e-3 || x.abs() >= 1e6) {
        format!("{x:.6e}")
    } else {
        format!("{:.6}", x)
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    }
}

fn wire_toolbar(host: &Shared, [play, step, reset, share, embed, png, csv]: [&Element; 7]) {
    let h = host.clone();
    on(play, "click", move |_| {
        let mut h = h.borrow_mut();
        h.playing = !h.playing && h.run.divergence_message().is_none();
        h.update_play();
        if !h.playing {
            h.update_url();
        }
    });
    let h = host.clone();
    on(step, "click", move |_| {
        let mut h = h.borrow_mut();
        h.run.step();
        h.update_url();
        h.dirty = true;
    });
    let h = host.clone();
    on(reset, "click", move |_| h.borrow_mut().reset());
    let h = host.clone();
    on(share, "click", move |_| h.borrow().share(false));
    let h = host.clone();
    on(embed, "click", move |_| h.borrow().share(true));
    let h = host.clone();
    on(png, "click", move |_| h.borrow().export_png());
    let h = host.clone();
    on(csv, "click", move |_| h.borrow().export_csv());
    let h = host.clone();
    let input = host.borrow().speed_input.clone();
    on(&input.clone(), "change", move |_| {
        let mut h = h.borrow_mut();
        let mut messages = Vec::new();
        let pairs = [("speed".to_string(), input.value())];
        h.speed = host_number(&pairs, "speed", (h.spec.speed, 1, MAX_SPEED), &mut messages);
        input.set_value(&h.speed.to_string());
        h.show_messages(&messages);
        h.update_url();
    });
}

/// Dragging on a panel asks the scene which parameters that point sets.
fn wire_pointer(host: &Shared) {
    let canvas = host.borrow().canvas.clone();
    let drag = {
        let host = host.clone();
        move |e: web_sys::Event, always: bool| {
            let Some(m) = e.dyn_ref::<MouseEvent>() else {
                return;
            };
            if !always && m.buttons() & 1 == 0 {
                return;
            }
            let mut h = host.borrow_mut();
            let dpr = window().device_pixel_ratio().max(1.0);
            let (px, py) = (m.offset_x() as f64 * dpr, m.offset_y() as f64 * dpr);
            let hit = h
                .layouts
                .iter()
                .find_map(|l| l.to_data(px, py).map(|(x, y)| (l.id, x, y)));
            if let Some((panel, x, y)) = hit {
                let changes = h.run.drag(panel, x, y);
                if !changes.is_empty() {
                    e.prevent_default();
                    let _ = h.set_params(&changes);
                }
            }
        }
    };
    let d = drag.clone();
    on(&canvas, "pointerdown", move |e| d(e, true));
    on(&canvas, "pointermove", move |e| drag(e, false));
}

/// Space plays or pauses, "s" steps, "r" resets (not while typing).
fn wire_keys(host: &Shared) {
    let h = host.clone();
    on(&document(), "keydown", move |e| {
        if controls::is_text_entry(e.target()) {
            return;
        }
        let Some(k) = e.dyn_ref::<web_sys::KeyboardEvent>() else {
            return;
        };
        let mut h = h.borrow_mut();
        match k.key().as_str() {
            " " => {
                e.prevent_default();
                h.playing = !h.playing && h.run.divergence_message().is_none();
                h.update_play();
            }
            "s" => {
                h.run.step();
                h.dirty = true;
            }
            "r" => h.reset(),
            _ => {}
        }
    });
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
