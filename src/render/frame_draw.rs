//! Drawing a laid-out panel's frame: its title, grid, ticks and axis
//! labels (the layout itself is `axes::frame`).

use super::axes::{Frame, Sizes};
use super::text::{Anchor, Drawn, Painter, Rect, Role};
use super::Panel;
use plotters::prelude::*;

/// The title, centred over the panel.
pub fn draw_title<DB: DrawingBackend>(
    p: &mut Painter<DB>,
    panel: &Panel,
    outer: Rect,
    f: &Frame,
) -> Drawn {
    let (size, lines) = &f.title;
    let line = p.line_height(*size);
    let mut y = outer.y0 + p.px(6.0);
    for l in lines.iter().filter(|l| !l.is_empty()) {
        let at = ((outer.x0 + outer.x1) / 2.0, y);
        p.text(
            panel.id,
            Role::Title,
            l,
            at,
            Anchor::CENTRE_TOP,
            *size,
            BLACK.to_rgba(),
            false,
        )?;
        y += line;
    }
    Ok(())
}

/// Grid lines at the ticks, drawn under the data.
pub fn draw_grid<DB: DrawingBackend>(p: &mut Painter<DB>, f: &Frame) -> Drawn {
    let r = f.to_px.plot;
    let style = RGBColor(232, 232, 232).stroke_width(p.px(1.0).round().max(1.0) as u32);
    for t in &f.x_ticks {
        let (x, _) = f.to_px.map((t.value, f.to_px.y.0));
        p.area
            .draw(&PathElement::new(
                vec![(x as i32, r.y0 as i32), (x as i32, r.y1 as i32)],
                style,
            ))
            .map_err(|e| e.to_string())?;
    }
    for t in &f.y_ticks {
        let (_, y) = f.to_px.map((f.to_px.x.0, t.value));
        p.area
            .draw(&PathElement::new(
                vec![(r.x0 as i32, y as i32), (r.x1 as i32, y as i32)],
                style,
            ))
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// The plot's border, tick marks, tick labels and axis labels.
pub fn draw_axes<DB: DrawingBackend>(
    p: &mut Painter<DB>,
    panel: &Panel,
    f: &Frame,
    sizes: &Sizes,
) -> Drawn {
    let r = f.to_px.plot;
    let ink = RGBColor(90, 90, 90);
    let corners = [(r.x0 as i32, r.y0 as i32), (r.x1 as i32, r.y1 as i32)];
    p.area
        .draw(&Rectangle::new(corners, ink))
        .map_err(|e| e.to_string())?;
    let (tick_len, color) = (p.px(4.0), BLACK.to_rgba());
    // The lowest y label and the first x label meet at the corner: where
    // they would overlap, the x label gives way (its tick stays).
    let lowest_y = f.y_ticks.first().map(|t| {
        let (_, y) = f.to_px.map((f.to_px.x.0, t.value));
        let size = p.measure(&t.label, sizes.tick);
        Anchor::RIGHT_MIDDLE.place((r.x0 - tick_len - p.px(2.0), y), size)
    });
    for (k, t) in f.x_ticks.iter().enumerate() {
        let (x, _) = f.to_px.map((t.value, f.to_px.y.0));
        let mark = vec![
            (x as i32, r.y1 as i32),
            (x as i32, (r.y1 + tick_len) as i32),
        ];
        p.area
            .draw(&PathElement::new(mark, ink))
            .map_err(|e| e.to_string())?;
        let at = (x, r.y1 + tick_len + p.px(1.0));
        let own = Anchor::CENTRE_TOP.place(at, p.measure(&t.label, sizes.tick));
        if k == 0 && lowest_y.is_some_and(|y| y.overlaps(&own, 1.0)) {
            continue;
        }
        p.text(
            panel.id,
            Role::Tick,
            &t.label,
            at,
            Anchor::CENTRE_TOP,
            sizes.tick,
            color,
            false,
        )?;
    }
    draw_y_ticks(p, panel, f, sizes)?;
    draw_axis_labels(p, panel, f, sizes)
}

fn draw_y_ticks<DB: DrawingBackend>(
    p: &mut Painter<DB>,
    panel: &Panel,
    f: &Frame,
    sizes: &Sizes,
) -> Drawn {
    let r = f.to_px.plot;
    let ink = RGBColor(90, 90, 90);
    let (tick_len, color) = (p.px(4.0), BLACK.to_rgba());
    for t in &f.y_ticks {
        let (_, y) = f.to_px.map((f.to_px.x.0, t.value));
        let mark = vec![
            ((r.x0 - tick_len) as i32, y as i32),
            (r.x0 as i32, y as i32),
        ];
        p.area
            .draw(&PathElement::new(mark, ink))
            .map_err(|e| e.to_string())?;
        p.text(
            panel.id,
            Role::Tick,
            &t.label,
            (r.x0 - tick_len - p.px(2.0), y),
            Anchor::RIGHT_MIDDLE,
            sizes.tick,
            color,
            false,
        )?;
    }
    Ok(())
}

fn draw_axis_labels<DB: DrawingBackend>(
    p: &mut Painter<DB>,
    panel: &Panel,
    f: &Frame,
    sizes: &Sizes,
) -> Drawn {
    let r = f.to_px.plot;
    let (tick_len, color) = (p.px(4.0), BLACK.to_rgba());
    if !panel.x.label.is_empty() {
        let at = (
            (r.x0 + r.x1) / 2.0,
            f.axis_bottom - p.line_height(sizes.label),
        );
        p.text(
            panel.id,
            Role::AxisLabel,
            &panel.x.label,
            at,
            Anchor::CENTRE_TOP,
            sizes.label,
            color,
            false,
        )?;
    }
    if !panel.y.label.is_empty() {
        let widest = f
            .y_ticks
            .iter()
            .map(|t| p.measure(&t.label, sizes.tick).0)
            .fold(0.0, f64::max);
        let x = r.x0 - tick_len - p.px(4.0) - widest - p.line_height(sizes.label) / 2.0;
        p.text(
            panel.id,
            Role::AxisLabel,
            &panel.y.label,
            (x, (r.y0 + r.y1) / 2.0),
            Anchor::CENTRE,
            sizes.label,
            color,
            true,
        )?;
    }
    Ok(())
}
