//! wasm-bindgen tests in headless Chromium: the core computes the same bits
//! in wasm as natively, and the web layer mounts, draws and reacts.
#![cfg(target_arch = "wasm32")]

mod common;

use particle_lab::web;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

#[wasm_bindgen_test]
fn stability_core_gives_the_native_digest() {
    assert_eq!(common::digest(), include_str!("fixtures/parity.txt"));
}

#[wasm_bindgen_test]
fn in_lj_md_positions_match_native_bit_for_bit() {
    assert_eq!(common::md_digest(), include_str!("fixtures/parity_md.txt"));
}

fn pixels(c: &HtmlCanvasElement) -> Vec<u8> {
    let ctx: CanvasRenderingContext2d = c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    ctx.get_image_data(0.0, 0.0, c.width() as f64, c.height() as f64)
        .unwrap()
        .data()
        .to_vec()
}

fn coloured(px: &[u8]) -> usize {
    px.chunks(4)
        .filter(|p| p[0] < 200 || p[1] < 200 || p[2] < 200)
        .count()
}

#[wasm_bindgen_test]
fn stability_scene_mounts_draws_and_reacts() {
    let doc = web::dom::document();
    let root = doc.create_element("div").unwrap();
    doc.body().unwrap().append_child(&root).unwrap();
    let host = web::mount_from_query(&root, "?scene=stability&dt=0.5").expect("a scene host");
    host.borrow_mut().render_now();
    let canvas = host.borrow().canvas().clone();
    assert!(canvas.width() >= 320 && canvas.height() >= 192);
    let before = pixels(&canvas);
    let drawn = coloured(&before);
    assert!(
        drawn > before.len() / 4 / 50,
        "the figure should cover the canvas: {drawn} coloured pixels"
    );

    host.borrow_mut().set_param("dt", "2");
    host.borrow_mut().render_now();
    let after = pixels(&canvas);
    let changed = before
        .chunks(4)
        .zip(after.chunks(4))
        .filter(|(a, b)| a != b)
        .count();
    assert!(
        changed > 100,
        "changing dt should change the picture ({changed} pixels changed)"
    );
    assert_eq!(host.borrow().run().params.number("dt"), 2.0);

    // Out of range: clamped, with a notice naming the parameter.
    host.borrow_mut().set_param("dt", "1e9");
    assert_eq!(host.borrow().run().params.number("dt"), 10.0);
    let notice = doc
        .get_element_by_id("notices")
        .unwrap()
        .text_content()
        .unwrap();
    assert!(notice.contains("dt = 1e9 is outside"), "{notice}");
    root.remove();
}

#[wasm_bindgen_test]
fn an_unknown_scene_shows_the_gallery_with_a_message() {
    let doc = web::dom::document();
    let root = doc.create_element("div").unwrap();
    doc.body().unwrap().append_child(&root).unwrap();
    assert!(web::mount_from_query(&root, "?scene=nope").is_none());
    let text = root.text_content().unwrap();
    assert!(text.contains("unknown scene 'nope'"), "{text}");
    assert!(root
        .query_selector("a.card[data-scene=stability]")
        .unwrap()
        .is_some());
    root.remove();
}
