//! The canvas backend with text measured by the canvas itself.
//!
//! plotters measures text in the browser by adding a span to the page and
//! reading its size, a forced layout per label (12% of a frame of the
//! lyapunov scene in Chromium's profiler). This wrapper answers the
//! backend's size queries with `measureText` and a cache that lives as long
//! as the page, and draws through `plotters_canvas`, except that runs of
//! filled circles of one colour and radius (a scene's atoms) are batched
//! into one path and one fill instead of one fill per circle.

use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
};
use plotters_canvas::CanvasBackend;
use std::cell::RefCell;
use std::collections::HashMap;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// Text sizes by (CSS font, text).
pub type TextSizes = RefCell<HashMap<(String, String), (u32, u32)>>;

pub struct MeasuredCanvas<'a> {
    inner: CanvasBackend,
    context: CanvasRenderingContext2d,
    sizes: &'a TextSizes,
    /// Filled circles not drawn yet: colour, radius, centres.
    circles: Option<(BackendColor, u32, Vec<BackendCoord>)>,
}

/// A line of text is this many font sizes tall (the span plotters measures
/// has the normal line height).
const LINE_HEIGHT: f64 = 1.2;

impl<'a> MeasuredCanvas<'a> {
    pub fn new(canvas: &HtmlCanvasElement, sizes: &'a TextSizes) -> Option<Self> {
        let context = canvas
            .get_context("2d")
            .ok()??
            .dyn_into::<CanvasRenderingContext2d>()
            .ok()?;
        Some(MeasuredCanvas {
            inner: CanvasBackend::with_canvas_object(canvas.clone())?,
            context,
            sizes,
            circles: None,
        })
    }

    /// Draws the batched circles as one path.
    fn flush(&mut self) {
        let Some((color, radius, centres)) = self.circles.take() else {
            return;
        };
        let (r, g, b) = color.rgb;
        self.context
            .set_fill_style_str(&format!("rgba({r},{g},{b},{})", color.alpha));
        self.context.begin_path();
        let r = radius as f64;
        for (x, y) in centres {
            let (x, y) = (x as f64, y as f64);
            self.context.move_to(x + r, y);
            let _ = self.context.arc(x, y, r, 0.0, std::f64::consts::TAU);
        }
        self.context.fill();
    }
}

type Drawn = Result<(), DrawingErrorKind<<CanvasBackend as DrawingBackend>::ErrorType>>;

impl DrawingBackend for MeasuredCanvas<'_> {
    type ErrorType = <CanvasBackend as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Drawn {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Drawn {
        self.flush();
        self.inner.present()
    }
    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Drawn {
        self.flush();
        self.inner.draw_pixel(point, color)
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Drawn {
        self.flush();
        self.inner.draw_line(from, to, style)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Drawn {
        self.flush();
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Drawn {
        self.flush();
        self.inner.draw_path(path, style)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Drawn {
        let color = style.color();
        if !fill || color.alpha == 0.0 {
            self.flush();
            return self.inner.draw_circle(center, radius, style, fill);
        }
        match &mut self.circles {
            Some((c, r, centres))
                if c.rgb == color.rgb && c.alpha == color.alpha && *r == radius =>
            {
                centres.push(center)
            }
            _ => {
                self.flush();
                self.circles = Some((color, radius, vec![center]));
            }
        }
        Ok(())
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Drawn {
        self.flush();
        self.inner.fill_polygon(vert, style)
    }
    fn draw_text<T: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &T,
        pos: BackendCoord,
    ) -> Drawn {
        self.flush();
        self.inner.draw_text(text, style, pos)
    }
    /// A bitmap (a field) in one putImageData, not pixel by pixel as
    /// plotters_canvas would.
    fn blit_bitmap(&mut self, pos: BackendCoord, (w, h): (u32, u32), src: &[u8]) -> Drawn {
        self.flush();
        let mut rgba = Vec::with_capacity((w * h * 4) as usize);
        for px in src.chunks_exact(3) {
            rgba.extend_from_slice(&[px[0], px[1], px[2], 255]);
        }
        let image = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
            wasm_bindgen::Clamped(&rgba),
            w,
            h,
        );
        if let Ok(image) = image {
            let _ = self
                .context
                .put_image_data(&image, pos.0 as f64, pos.1 as f64);
        }
        Ok(())
    }

    fn estimate_text_size<T: BackendTextStyle>(
        &self,
        text: &str,
        style: &T,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        Ok(measure_text(&self.context, self.sizes, text, style))
    }
}

/// The size of `text` in `style` as the canvas draws it, from the cache or
/// by `measureText` (then cached): what plotters asks to lay text out.
pub fn measure_text<T: BackendTextStyle>(
    context: &CanvasRenderingContext2d,
    sizes: &TextSizes,
    text: &str,
    style: &T,
) -> (u32, u32) {
    // The font string plotters_canvas draws with.
    let font = format!(
        "{} {}px {}",
        style.style().as_str(),
        style.size(),
        style.family().as_str()
    );
    let key = (font, text.to_string());
    if let Some(&size) = sizes.borrow().get(&key) {
        return size;
    }
    context.set_font(&key.0);
    let width = context.measure_text(text).map_or(0.0, |m| m.width()).ceil() as u32;
    let size = (width, (LINE_HEIGHT * style.size()).round() as u32);
    let mut cache = sizes.borrow_mut();
    // Live labels (a number in a title) are new strings every frame, and a
    // cache that only grows grows with them (roundoff's wasm memory went
    // from 4.3 to 13.8 MB in 90 s of play, scripts/soak.mjs). Starting
    // over when full keeps it bounded.
    if cache.len() >= MAX_CACHED {
        cache.clear();
    }
    cache.insert(key, size);
    size
}

/// Text sizes kept at most (the labels of a few hundred frames).
const MAX_CACHED: usize = 4096;
