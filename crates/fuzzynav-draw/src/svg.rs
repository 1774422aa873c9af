//! The SVG text backend: every call becomes one element, with coordinates
//! written to two decimals by one fixed rule ([`num`]), so the same drawing
//! gives the same bytes natively and in the page's wasm.

use crate::surface::{Align, Color, Path, Seg, Stroke, Surface, TextStyle};
use std::f64::consts::{PI, TAU};
use std::fmt::Write;

/// The font the figures ask for: DejaVu Sans first (the PNG is rasterised
/// with it and the layout measures with its widths), then common sans fonts.
pub const FONT_FAMILY: &str = "DejaVu Sans, Verdana, Arial, sans-serif";

/// A number as the SVG writes it: rounded to two decimals (a hundredth of a
/// CSS pixel), trailing zeros dropped, and never `-0`.
pub fn num(v: f64) -> String {
    let mut s = String::new();
    push_num(&mut s, v);
    s
}

fn push_num(out: &mut String, v: f64) {
    if !v.is_finite() {
        out.push('0');
        return;
    }
    // Rust's `{:.2}` rounds the exact binary value to nearest, the same on
    // every target.
    let start = out.len();
    let _ = write!(out, "{v:.2}");
    while out.ends_with('0') {
        out.pop();
    }
    if out.ends_with('.') {
        out.pop();
    }
    if &out[start..] == "-0" {
        out.truncate(start);
        out.push('0');
    }
}

fn esc(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            _ => s.push(c),
        }
    }
    s
}

/// Writes a path's `d` attribute.
pub fn path_data(path: &Path) -> String {
    let mut d = String::new();
    let mut started = false;
    let pt = |d: &mut String, c: char, x: f64, y: f64| {
        d.push(c);
        push_num(d, x);
        d.push(' ');
        push_num(d, y);
    };
    for seg in &path.segs {
        match *seg {
            Seg::Move(x, y) => {
                pt(&mut d, 'M', x, y);
                started = true;
            }
            Seg::Line(x, y) => {
                pt(&mut d, if started { 'L' } else { 'M' }, x, y);
                started = true;
            }
            Seg::Close => {
                if started {
                    d.push('Z');
                }
            }
            Seg::Circle(cx, cy, r) => {
                // Two half arcs: SVG cannot draw a whole circle in one.
                pt(&mut d, 'M', cx + r, cy);
                for x in [cx - r, cx + r] {
                    d.push('A');
                    push_num(&mut d, r);
                    d.push(' ');
                    push_num(&mut d, r);
                    d.push_str(" 0 0 1 ");
                    push_num(&mut d, x);
                    d.push(' ');
                    push_num(&mut d, cy);
                }
                d.push('Z');
                started = true;
            }
            Seg::Arc {
                cx,
                cy,
                r,
                a0,
                a1,
                ccw,
            } => {
                let mut delta = if ccw { a0 - a1 } else { a1 - a0 };
                if delta >= TAU {
                    delta = TAU;
                } else {
                    delta %= TAU;
                    if delta < 0.0 {
                        delta += TAU;
                    }
                }
                let at = |a: f64| (cx + r * libm::cos(a), cy + r * libm::sin(a));
                let (sx, sy) = at(a0);
                pt(&mut d, if started { 'L' } else { 'M' }, sx, sy);
                started = true;
                let dir = if ccw { -1.0 } else { 1.0 };
                let pieces = if delta > PI - 1e-9 { 2 } else { 1 };
                for p in 1..=pieces {
                    let (ex, ey) = at(a0 + dir * delta * (p as f64 / pieces as f64));
                    d.push('A');
                    push_num(&mut d, r);
                    d.push(' ');
                    push_num(&mut d, r);
                    d.push_str(if ccw { " 0 0 0 " } else { " 0 0 1 " });
                    push_num(&mut d, ex);
                    d.push(' ');
                    push_num(&mut d, ey);
                }
            }
        }
    }
    d
}

fn paint_attrs(out: &mut String, name: &str, c: Color) {
    let _ = write!(out, "{name}=\"{}\"", c.css_rgb());
    if c.a < 1.0 {
        let _ = write!(out, " {name}-opacity=\"{}\"", num(c.a));
    }
}

/// Records drawing calls as SVG elements; [`SvgSurface::finish`] gives the
/// document.
pub struct SvgSurface {
    width: f64,
    height: f64,
    body: String,
    defs: String,
    clips: usize,
    open: usize,
}

impl SvgSurface {
    /// A document of `width` × `height` CSS pixels.
    pub fn new(width: f64, height: f64) -> SvgSurface {
        SvgSurface {
            width,
            height,
            body: String::new(),
            defs: String::new(),
            clips: 0,
            open: 0,
        }
    }

    /// The SVG document, every clip group closed.
    pub fn finish(mut self) -> String {
        for _ in 0..self.open {
            self.body.push_str("</g>\n");
        }
        let mut s = String::with_capacity(self.body.len() + self.defs.len() + 200);
        let _ = write!(
            s,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"{FONT_FAMILY}\">\n",
            w = num(self.width),
            h = num(self.height)
        );
        if !self.defs.is_empty() {
            let _ = writeln!(s, "<defs>{}</defs>", self.defs);
        }
        s.push_str(&self.body);
        s.push_str("</svg>\n");
        s
    }
}

impl Surface for SvgSurface {
    fn fill(&mut self, path: &Path, color: Color) {
        if path.is_empty() {
            return;
        }
        let b = &mut self.body;
        let _ = write!(b, "<path d=\"{}\" ", path_data(path));
        paint_attrs(b, "fill", color);
        b.push_str("/>\n");
    }

    fn stroke(&mut self, path: &Path, st: &Stroke<'_>) {
        if path.is_empty() {
            return;
        }
        let b = &mut self.body;
        let _ = write!(b, "<path d=\"{}\" fill=\"none\" ", path_data(path));
        paint_attrs(b, "stroke", st.color);
        let _ = write!(b, " stroke-width=\"{}\"", num(st.width));
        if !st.dash.is_empty() {
            let dash: Vec<String> = st.dash.iter().map(|&v| num(v)).collect();
            let _ = write!(b, " stroke-dasharray=\"{}\"", dash.join(" "));
        }
        if st.round {
            b.push_str(" stroke-linejoin=\"round\" stroke-linecap=\"round\"");
        }
        b.push_str("/>\n");
    }

    fn text(&mut self, text: &str, x: f64, y: f64, st: &TextStyle) {
        let anchor = match st.align {
            Align::Left => "start",
            Align::Center => "middle",
            Align::Right => "end",
        };
        // The anchor's baseline offset runs along the text's own up
        // direction, so a vertical title turns about its anchor.
        let shift = st.baseline_shift();
        let (tx, ty) = if st.vertical {
            (x + shift, y)
        } else {
            (x, y + shift)
        };
        let mut attrs = format!(
            "x=\"{}\" y=\"{}\" font-size=\"{}\"",
            num(tx),
            num(ty),
            num(st.size)
        );
        if st.bold {
            attrs.push_str(" font-weight=\"600\"");
        }
        if anchor != "start" {
            let _ = write!(attrs, " text-anchor=\"{anchor}\"");
        }
        if st.vertical {
            let _ = write!(attrs, " transform=\"rotate(-90 {} {})\"", num(tx), num(ty));
        }
        let b = &mut self.body;
        let text = esc(text);
        if st.halo > 0.0 {
            let _ = writeln!(
                b,
                "<text {attrs} fill=\"none\" stroke=\"#ffffff\" stroke-opacity=\"0.9\" stroke-width=\"{}\" stroke-linejoin=\"round\">{text}</text>",
                num(st.halo)
            );
        }
        let _ = write!(b, "<text {attrs} ");
        paint_attrs(b, "fill", st.color);
        let _ = writeln!(b, ">{text}</text>");
    }

    fn push_clip(&mut self, x: f64, y: f64, w: f64, h: f64) {
        self.clips += 1;
        let id = self.clips;
        let _ = write!(
            self.defs,
            "<clipPath id=\"clip{id}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>",
            num(x),
            num(y),
            num(w),
            num(h)
        );
        let _ = writeln!(self.body, "<g clip-path=\"url(#clip{id})\">");
        self.open += 1;
    }

    fn pop_clip(&mut self) {
        if self.open > 0 {
            self.open -= 1;
            self.body.push_str("</g>\n");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_one_spelling() {
        assert_eq!(num(0.0), "0");
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(1.5), "1.5");
        assert_eq!(num(2.0), "2");
        assert_eq!(num(-1.23456), "-1.23");
        assert_eq!(num(10.0), "10");
        assert_eq!(num(100.006), "100.01");
        assert_eq!(num(f64::NAN), "0");
    }

    #[test]
    fn a_circle_is_two_half_arcs() {
        let mut p = Path::new();
        p.circle(10.0, 20.0, 5.0);
        assert_eq!(path_data(&p), "M15 20A5 5 0 0 1 5 20A5 5 0 0 1 15 20Z");
    }
}
