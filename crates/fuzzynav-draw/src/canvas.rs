//! The page's backend: the same drawing calls on a web-sys
//! `CanvasRenderingContext2d`. The caller sets the device-pixel transform;
//! coordinates here are CSS pixels, as on the SVG backend.
//!
//! Each call sets only the context state it needs, and skips setting what
//! is already set (a style string crosses into JavaScript on every set, and
//! a frame with many obstacles makes a few hundred calls).

use crate::surface::{
    circles_as_paths, Align, CircleGroup, Color, Path, Seg, Stroke, Surface, TextStyle,
};
use crate::svg::FONT_FAMILY;
use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, TAU};
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, OffscreenCanvas, OffscreenCanvasRenderingContext2d};

/// From this many circles in one [`Surface::circles`] call the canvas
/// stamps cached images of them instead of filling and stroking paths:
/// measured in headless Chromium's software canvas (docs/performance.md),
/// 1,000 obstacle bodies cost about 23 ms filled and stroked as paths and
/// about 4 ms stamped.
pub const STAMP_MIN: usize = 150;

/// The images of circles already drawn once, by look, size and sub-pixel
/// offset, kept between frames by whoever owns the canvas (the page's
/// `Sim`). A circle is stamped at a whole device pixel with one of four
/// half-pixel offsets and its radius rounded to a quarter device pixel, so
/// a stamp is within a quarter pixel of the path it stands for.
#[derive(Default)]
pub struct Stamps {
    images: HashMap<StampKey, (OffscreenCanvas, f64)>,
}

/// fill rgba, outline rgba, outline width ×100, radius ×4, ring rgba,
/// ring radius ×4, offsets ×2 (all in device pixels).
type StampKey = (u32, u32, u32, u32, u32, u32, u8, u8);

fn rgba(c: Option<Color>) -> u32 {
    c.map_or(0, |c| {
        (u32::from(c.r) << 24)
            | (u32::from(c.g) << 16)
            | (u32::from(c.b) << 8)
            | (libm::round(c.a * 254.0) as u32 + 1)
    })
}

/// A device-pixel coordinate as a whole pixel and the half pixels (0 or 1)
/// past it, to the nearest half.
fn half_pixel(v: f64) -> (f64, u8) {
    let whole = libm::floor(v);
    match libm::round((v - whole) * 2.0) {
        h if h >= 2.0 => (whole + 1.0, 0),
        h => (whole, h as u8),
    }
}

/// More looks and sizes than a zoomed and re-zoomed scene needs: past
/// this the cache starts again rather than grow without end.
const MAX_STAMPS: usize = 4096;

impl Stamps {
    /// The image for `key`, drawn now if new, and where its centre is
    /// (pixels from its top-left corner, the same both ways).
    /// `dpr` scales the strokes' widths (the key is in device pixels
    /// already).
    fn get(
        &mut self,
        key: StampKey,
        dpr: f64,
        fill: Option<Color>,
        outline: Option<&Stroke<'_>>,
        ring: Option<&Stroke<'_>>,
    ) -> Option<&(OffscreenCanvas, f64)> {
        if !self.images.contains_key(&key) {
            if self.images.len() >= MAX_STAMPS {
                self.images.clear();
            }
            let r = f64::from(key.3) / 4.0;
            let rr = f64::from(key.5) / 4.0;
            let w = outline.map_or(0.0, |st| st.width * dpr);
            let rw = ring.map_or(0.0, |st| st.width * dpr);
            let c0 = libm::ceil((r + w / 2.0).max(rr + rw / 2.0) + 1.0);
            let size = (2.0 * c0 + 1.0) as u32;
            let canvas = OffscreenCanvas::new(size, size).ok()?;
            let ctx: OffscreenCanvasRenderingContext2d =
                canvas.get_context("2d").ok()??.dyn_into().ok()?;
            let (cx, cy) = (c0 + f64::from(key.6) / 2.0, c0 + f64::from(key.7) / 2.0);
            let circle = |r: f64| {
                ctx.begin_path();
                ctx.move_to(cx + r, cy);
                let _ = ctx.arc(cx, cy, r, 0.0, TAU);
            };
            if let (Some(st), true) = (ring, rr > 0.0) {
                circle(rr);
                ctx.set_stroke_style_str(&st.color.css());
                ctx.set_line_width(rw);
                ctx.stroke();
            }
            circle(r);
            if let Some(c) = fill {
                ctx.set_fill_style_str(&c.css());
                ctx.fill();
            }
            if let Some(st) = outline {
                ctx.set_stroke_style_str(&st.color.css());
                ctx.set_line_width(w);
                ctx.stroke();
            }
            self.images.insert(key, (canvas, c0));
        }
        self.images.get(&key)
    }
}

/// Draws on a canvas 2D context.
pub struct CanvasSurface<'a> {
    ctx: CanvasRenderingContext2d,
    /// Device pixels per CSS pixel, and the stamps, when the caller keeps
    /// them (else circles are always paths).
    stamps: Option<(f64, &'a mut Stamps)>,
    fill: Option<Color>,
    stroke: Option<Color>,
    width: f64,
    dash: Vec<f64>,
    round: Option<bool>,
    font: String,
    align: Option<Align>,
}

impl<'a> CanvasSurface<'a> {
    /// A surface over `ctx`, whose state it then owns: the caller should set
    /// nothing but the transform while drawing through it.
    pub fn new(ctx: CanvasRenderingContext2d) -> CanvasSurface<'a> {
        ctx.set_text_baseline("alphabetic");
        ctx.set_line_dash(&js_sys::Array::new()).ok();
        CanvasSurface {
            ctx,
            stamps: None,
            fill: None,
            stroke: None,
            width: -1.0,
            dash: Vec::new(),
            round: None,
            font: String::new(),
            align: None,
        }
    }

    /// The same surface stamping many circles from `stamps` (kept by the
    /// caller between frames); the context's transform must be `dpr` times
    /// the identity, as the page sets it.
    pub fn with_stamps(mut self, dpr: f64, stamps: &'a mut Stamps) -> CanvasSurface<'a> {
        if dpr.is_finite() && dpr > 0.0 {
            self.stamps = Some((dpr, stamps));
        }
        self
    }

    /// The context.
    pub fn context(&self) -> &CanvasRenderingContext2d {
        &self.ctx
    }

    /// Forgets the cached state (after someone else drew on the context).
    pub fn invalidate(&mut self) {
        self.fill = None;
        self.stroke = None;
        self.width = -1.0;
        self.round = None;
        self.font.clear();
        self.align = None;
        self.ctx.set_text_baseline("alphabetic");
        self.ctx.set_line_dash(&js_sys::Array::new()).ok();
        self.dash.clear();
    }

    /// Traces the path as the context's current path, piece by piece: a
    /// web-sys call per piece is cheaper than writing the path as SVG text
    /// for a `Path2D` to parse (measured with 1,000 obstacles: formatting
    /// and parsing the text took about 15 ms a frame, docs/performance.md).
    /// A piece means what [`crate::svg::path_data`] writes for it, with one
    /// saving: Blink's `closePath` costs time in proportion to the path
    /// already traced (with 1,000 obstacles it took a quarter of a frame),
    /// so a whole circle is not closed (its arc ends where it began, and
    /// its tangent is smooth there), and a fill closes its subpaths itself
    /// (`closing` false).
    fn trace(&self, path: &Path, closing: bool) {
        let c = &self.ctx;
        c.begin_path();
        for seg in &path.segs {
            match *seg {
                Seg::Move(x, y) => c.move_to(x, y),
                Seg::Line(x, y) => c.line_to(x, y),
                Seg::Close => {
                    if closing {
                        c.close_path();
                    }
                }
                Seg::Circle(x, y, r) => {
                    c.move_to(x + r, y);
                    let _ = c.arc(x, y, r, 0.0, TAU);
                }
                Seg::Arc {
                    cx,
                    cy,
                    r,
                    a0,
                    a1,
                    ccw,
                } => {
                    let _ = c.arc_with_anticlockwise(cx, cy, r, a0, a1, ccw);
                }
            }
        }
    }

    fn set_fill(&mut self, color: Color) {
        if self.fill != Some(color) {
            self.ctx.set_fill_style_str(&color.css());
            self.fill = Some(color);
        }
    }

    fn set_stroke(&mut self, st: &Stroke<'_>) {
        if self.stroke != Some(st.color) {
            self.ctx.set_stroke_style_str(&st.color.css());
            self.stroke = Some(st.color);
        }
        if self.width != st.width {
            self.ctx.set_line_width(st.width);
            self.width = st.width;
        }
        if self.dash != st.dash {
            let a: js_sys::Array = st.dash.iter().map(|&v| JsValue::from_f64(v)).collect();
            self.ctx.set_line_dash(&a).ok();
            self.dash = st.dash.to_vec();
        }
        if self.round != Some(st.round) {
            let (join, cap) = if st.round {
                ("round", "round")
            } else {
                ("miter", "butt")
            };
            self.ctx.set_line_join(join);
            self.ctx.set_line_cap(cap);
            self.round = Some(st.round);
        }
    }
}

impl Surface for CanvasSurface<'_> {
    fn circles(
        &mut self,
        groups: &[CircleGroup<'_>],
        outline: Option<&Stroke<'_>>,
        rings: Option<&Stroke<'_>>,
    ) {
        let n: usize = groups.iter().map(|g| g.0.len()).sum();
        let solid = outline.map_or(true, |st| st.dash.is_empty())
            && rings.map_or(true, |st| st.dash.is_empty());
        let Some((dpr, stamps)) = self.stamps.as_mut().filter(|_| n >= STAMP_MIN && solid) else {
            circles_as_paths(self, groups, outline, rings);
            return;
        };
        let dpr = *dpr;
        // Each circle is one image (ring, fill, outline), stamped in device
        // pixels: a later circle covers an earlier one where they overlap,
        // as separate discs would, where the paths draw every ring under
        // every fill and every outline over them.
        self.ctx.set_transform(1.0, 0.0, 0.0, 1.0, 0.0, 0.0).ok();
        let ow = outline.map_or(0, |st| libm::round(st.width * dpr * 100.0) as u32);
        let (oc, rc) = (
            rgba(outline.map(|st| st.color)),
            rgba(rings.map(|st| st.color)),
        );
        let quarter = |v: f64| libm::round(v * dpr * 4.0).clamp(0.0, 4e6) as u32;
        for &(cs, fill) in groups {
            let fc = rgba(fill);
            for &(x, y, r, ring) in cs {
                let (dx, dy) = (x * dpr, y * dpr);
                if !(dx.is_finite() && dy.is_finite() && r.is_finite() && ring.is_finite()) {
                    continue;
                }
                let ((ix, qx), (iy, qy)) = (half_pixel(dx), half_pixel(dy));
                let key = (
                    fc,
                    oc,
                    ow,
                    quarter(r),
                    rc,
                    if rings.is_some() { quarter(ring) } else { 0 },
                    qx,
                    qy,
                );
                if let Some((img, c0)) = stamps.get(key, dpr, fill, outline, rings) {
                    let _ = self
                        .ctx
                        .draw_image_with_offscreen_canvas(img, ix - c0, iy - c0);
                }
            }
        }
        self.ctx.set_transform(dpr, 0.0, 0.0, dpr, 0.0, 0.0).ok();
    }

    fn fill(&mut self, path: &Path, color: Color) {
        if path.is_empty() {
            return;
        }
        self.set_fill(color);
        self.trace(path, false);
        self.ctx.fill();
    }

    fn stroke(&mut self, path: &Path, st: &Stroke<'_>) {
        if path.is_empty() {
            return;
        }
        self.set_stroke(st);
        self.trace(path, true);
        self.ctx.stroke();
    }

    fn text(&mut self, text: &str, x: f64, y: f64, st: &TextStyle) {
        let font = format!(
            "{}{}px {}",
            if st.bold { "600 " } else { "" },
            crate::svg::num(st.size),
            FONT_FAMILY
        );
        if font != self.font {
            self.ctx.set_font(&font);
            self.font = font;
        }
        if self.align != Some(st.align) {
            self.ctx.set_text_align(match st.align {
                Align::Left => "left",
                Align::Center => "center",
                Align::Right => "right",
            });
            self.align = Some(st.align);
        }
        let shift = st.baseline_shift();
        let c = self.ctx.clone();
        if st.vertical {
            c.save();
            let _ = c.translate(x, y);
            let _ = c.rotate(-FRAC_PI_2);
        }
        let (tx, ty) = if st.vertical {
            (0.0, shift)
        } else {
            (x, y + shift)
        };
        if st.halo > 0.0 {
            self.set_stroke(&Stroke::solid(Color::hex(0xffffff).alpha(0.9), st.halo).rounded());
            let _ = c.stroke_text(text, tx, ty);
        }
        self.set_fill(st.color);
        let _ = c.fill_text(text, tx, ty);
        if st.vertical {
            c.restore();
            // restore() brings back the state save() saw, which the cache
            // no longer knows.
            self.invalidate();
        }
    }

    fn push_clip(&mut self, x: f64, y: f64, w: f64, h: f64) {
        self.ctx.save();
        self.ctx.begin_path();
        self.ctx.rect(x, y, w, h);
        self.ctx.clip();
    }

    fn pop_clip(&mut self) {
        self.ctx.restore();
        self.invalidate();
    }
}
