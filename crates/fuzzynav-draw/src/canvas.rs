//! The page's backend: the same drawing calls on a web-sys
//! `CanvasRenderingContext2d`. The caller sets the device-pixel transform;
//! coordinates here are CSS pixels, as on the SVG backend.
//!
//! Each call sets only the context state it needs, and skips setting what
//! is already set (a style string crosses into JavaScript on every set, and
//! a frame with many obstacles makes a few hundred calls).

use crate::surface::{Align, Color, Path, Stroke, Surface, TextStyle};
use crate::svg::{path_data, FONT_FAMILY};
use std::f64::consts::FRAC_PI_2;
use wasm_bindgen::JsValue;
use web_sys::{CanvasRenderingContext2d, Path2d};

/// Draws on a canvas 2D context.
pub struct CanvasSurface {
    ctx: CanvasRenderingContext2d,
    fill: Option<Color>,
    stroke: Option<Color>,
    width: f64,
    dash: Vec<f64>,
    round: Option<bool>,
    font: String,
    align: Option<Align>,
}

impl CanvasSurface {
    /// A surface over `ctx`, whose state it then owns: the caller should set
    /// nothing but the transform while drawing through it.
    pub fn new(ctx: CanvasRenderingContext2d) -> CanvasSurface {
        ctx.set_text_baseline("alphabetic");
        ctx.set_line_dash(&js_sys::Array::new()).ok();
        CanvasSurface {
            ctx,
            fill: None,
            stroke: None,
            width: -1.0,
            dash: Vec::new(),
            round: None,
            font: String::new(),
            align: None,
        }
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

    /// The path as a `Path2D` built from its SVG path text: one call into
    /// the browser per path, however many pieces it has (tracing piece by
    /// piece cost one call per line, thousands a frame), parsed natively.
    fn trace(&self, path: &Path) -> Option<Path2d> {
        Path2d::new_with_path_string(&path_data(path)).ok()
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

impl Surface for CanvasSurface {
    fn fill(&mut self, path: &Path, color: Color) {
        if path.is_empty() {
            return;
        }
        self.set_fill(color);
        if let Some(p) = self.trace(path) {
            self.ctx.fill_with_path_2d(&p);
        }
    }

    fn stroke(&mut self, path: &Path, st: &Stroke<'_>) {
        if path.is_empty() {
            return;
        }
        self.set_stroke(st);
        if let Some(p) = self.trace(path) {
            self.ctx.stroke_with_path(&p);
        }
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
