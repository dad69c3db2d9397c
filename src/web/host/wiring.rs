//! The host's event wiring: toolbar buttons, dragging on the canvas, and
//! the keyboard.

use super::{host_number, Shared, MAX_SPEED};
use crate::web::controls;
use crate::web::dom::{document, on, window};
use wasm_bindgen::JsCast;
use web_sys::{Element, MouseEvent};

pub(super) fn wire_toolbar(
    host: &Shared,
    [play, step, reset, share, embed, png, csv]: [&Element; 7],
) {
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
pub(super) fn wire_pointer(host: &Shared) {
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
pub(super) fn wire_keys(host: &Shared) {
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
