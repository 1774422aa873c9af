//! What every figure lays out the same way: nice tick steps and their
//! labels, the legend box, the title, and labels kept from overlapping.

use crate::surface::{Align, Baseline, Color, Path, Stroke, Surface, TextStyle};
use crate::theme;

/// A "nice" step (1, 2, 5 × 10^k) close to `raw`.
pub fn nice_step(raw: f64) -> f64 {
    if raw.is_nan() || raw <= 0.0 || !raw.is_finite() {
        return 1.0;
    }
    let p = libm::pow(10.0, libm::floor(libm::log10(raw)));
    let m = raw / p;
    let f = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    };
    f * p
}

/// Multiples of `step` within [lo, hi], each computed as k·step (no
/// accumulated error), at most 200.
pub fn ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    if step.is_nan() || step <= 0.0 || !lo.is_finite() || !hi.is_finite() {
        return Vec::new();
    }
    let k0 = libm::ceil(lo / step - 1e-9) as i64;
    let k1 = libm::floor(hi / step + 1e-9) as i64;
    (k0..=k1)
        .take(200)
        .map(|k| if k == 0 { 0.0 } else { k as f64 * step })
        .collect()
}

/// A number for a label: up to `digits` decimals, trailing zeros dropped,
/// the exponent form beyond 10⁵ and below 10⁻⁴, and a real minus sign.
pub fn fmt(v: f64, digits: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_nan() { "NaN".into() } else { "0".into() };
    }
    let a = v.abs();
    let s = if !(1e-4..1e5).contains(&a) {
        format!("{v:.2e}")
    } else {
        let mut s = format!("{v:.digits$}");
        if s.contains('.') {
            while s.ends_with('0') {
                s.pop();
            }
            if s.ends_with('.') {
                s.pop();
            }
        }
        if s == "-0" {
            s = "0".into();
        }
        s
    };
    s.replace('-', "−")
}

/// A number with exactly `digits` decimals (a time in a title).
pub fn fixed(v: f64, digits: usize) -> String {
    let s = format!("{v:.digits$}");
    let all_zero = s
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    if all_zero {
        s.trim_start_matches('-').to_string()
    } else {
        s.replace('-', "−")
    }
}

/// A label for multiples of π/4 ("−π/2"), else a plain number.
pub fn pi_label(v: f64) -> String {
    let q = v / std::f64::consts::FRAC_PI_4;
    let r = libm::round(q);
    if (q - r).abs() > 1e-9 {
        return fmt(v, 2);
    }
    let n = r.abs() as i64;
    if n == 0 {
        return "0".into();
    }
    let sign = if r < 0.0 { "−" } else { "" };
    let body = match n {
        1 => "π/4".to_string(),
        2 => "π/2".to_string(),
        3 => "3π/4".to_string(),
        4 => "π".to_string(),
        6 => "3π/2".to_string(),
        8 => "2π".to_string(),
        _ => format!("{n}π/4"),
    };
    format!("{sign}{body}")
}

/// A legend row: line colour, dash, width and text.
#[derive(Clone, Debug)]
pub struct LegendEntry {
    /// Line colour.
    pub color: Color,
    /// Dash pattern.
    pub dash: &'static [f64],
    /// Line width.
    pub width: f64,
    /// What the line stands for.
    pub text: String,
    /// Drawn as a filled swatch (a band) instead of a line.
    pub swatch: bool,
}

impl LegendEntry {
    /// A line entry.
    pub fn line(color: Color, dash: &'static [f64], width: f64, text: impl Into<String>) -> Self {
        LegendEntry {
            color,
            dash,
            width,
            text: text.into(),
            swatch: false,
        }
    }
}

const LEGEND_FONT: TextStyle = TextStyle::new(12.0, theme::INK);

/// The legend box's size for these entries.
pub fn legend_size(entries: &[LegendEntry]) -> (f64, f64) {
    let w = entries
        .iter()
        .map(|e| LEGEND_FONT.width(&e.text))
        .fold(0.0, f64::max)
        + 48.0;
    (w, entries.len() as f64 * 17.0 + 8.0)
}

/// A boxed legend with its top right corner at (x1, y0); returns its box.
pub fn legend(s: &mut dyn Surface, entries: &[LegendEntry], x1: f64, y0: f64) -> [f64; 4] {
    let (w, h) = legend_size(entries);
    let x0 = x1 - w;
    let mut p = Path::new();
    p.rect(x0, y0, w, h);
    s.fill(&p, theme::WHITE.alpha(0.92));
    let mut p = Path::new();
    p.rect(x0 + 0.5, y0 + 0.5, w - 1.0, h - 1.0);
    s.stroke(&p, &Stroke::solid(theme::GRID_AXIS, 1.0));
    for (i, e) in entries.iter().enumerate() {
        let y = y0 + 12.0 + i as f64 * 17.0;
        let mut p = Path::new();
        if e.swatch {
            p.rect(x0 + 8.0, y - 5.0, 30.0, 10.0);
            s.fill(&p, e.color);
        } else {
            p.move_to(x0 + 8.0, y).line_to(x0 + 38.0, y);
            s.stroke(&p, &Stroke::solid(e.color, e.width).dashed(e.dash));
        }
        s.text(&e.text, x0 + 44.0, y, &LEGEND_FONT);
    }
    [x0, y0, x0 + w, y0 + h]
}

/// The figure's title, top left, semibold.
pub fn title(s: &mut dyn Surface, text: &str, x: f64, y: f64) {
    let st = TextStyle::new(13.0, theme::INK)
        .bold()
        .baseline(Baseline::Top)
        .halo(3.0);
    s.text(text, x, y, &st);
}

/// Text labels that do not overlap: a label goes where it was asked if that
/// is free, else to the nearest free slot above or below, else where asked.
#[derive(Debug, Default)]
pub struct Placer {
    boxes: Vec<[f64; 4]>,
    /// What each box holds: a label's text, or empty for a reserved box.
    texts: Vec<String>,
    w: f64,
    h: f64,
    /// Room kept free at the bottom (the scale bar, the axis labels).
    bottom: f64,
}

const SLOTS: [f64; 7] = [0.0, 16.0, -16.0, 32.0, -32.0, 48.0, -48.0];

impl Placer {
    /// A placer for a surface of w × h, labels kept `bottom` px above its
    /// bottom edge.
    pub fn new(w: f64, h: f64, bottom: f64) -> Placer {
        Placer {
            boxes: Vec::new(),
            texts: Vec::new(),
            w,
            h,
            bottom,
        }
    }

    /// Reserves a box that labels must avoid.
    pub fn reserve(&mut self, x0: f64, y0: f64, x1: f64, y1: f64) {
        self.boxes.push([x0, y0, x1, y1]);
        self.texts.push(String::new());
    }

    /// [`Placer::place`] for the label `text`, which the box then carries
    /// (see [`Placer::into_boxes`]).
    #[allow(clippy::too_many_arguments)]
    pub fn place_text(
        &mut self,
        text: &str,
        x: f64,
        y: f64,
        width: f64,
        height: f64,
        align: Align,
    ) -> (f64, f64) {
        let at = self.place(x, y, width, height, align);
        if let Some(last) = self.texts.last_mut() {
            *last = text.to_string();
        }
        at
    }

    /// Every box, reserved (empty text) or placed, in the order they came:
    /// the page's tests check from them that no two labels overlap.
    pub fn into_boxes(self) -> Vec<(String, [f64; 4])> {
        self.texts.into_iter().zip(self.boxes).collect()
    }

    /// Whether a box is free of every reserved or placed one.
    pub fn free(&self, b: [f64; 4]) -> bool {
        !self.boxes.iter().any(|a| overlaps(a, &b))
    }

    /// Where to draw a `width` × `height` text anchored at (x, y) with
    /// `align` and a middle baseline; records its box.
    pub fn place(&mut self, x: f64, y: f64, width: f64, height: f64, align: Align) -> (f64, f64) {
        let x0 = match align {
            Align::Left => x,
            Align::Right => x - width,
            Align::Center => x - width / 2.0,
        };
        let y = y
            .max(height / 2.0 + 2.0)
            .min(self.h - height / 2.0 - self.bottom);
        // Where asked, then above or below, then beside to the left or the
        // right (a label under a robot in a corner has nowhere else to go).
        let mut first = None;
        for dx in [0.0, -(width + 16.0), width + 16.0] {
            let mut bx0 = x0 + dx;
            let shift = (3.0 - bx0).max(0.0) - (bx0 + width - (self.w - 3.0)).max(0.0);
            bx0 += shift;
            let ax = x + dx + shift;
            if first.is_none() {
                first = Some((ax, bx0));
            }
            for dy in SLOTS {
                let yy = y + dy;
                if yy + height / 2.0 > self.h - self.bottom + 1e-9 || yy - height / 2.0 < 0.0 {
                    continue;
                }
                let b = [
                    bx0 - 1.0,
                    yy - height / 2.0 - 1.0,
                    bx0 + width + 1.0,
                    yy + height / 2.0 + 1.0,
                ];
                if self.free(b) {
                    self.boxes
                        .push([bx0, yy - height / 2.0, bx0 + width, yy + height / 2.0]);
                    self.texts.push(String::new());
                    return (ax, yy);
                }
            }
        }
        let (ax, bx0) = first.unwrap_or((x, x0));
        self.boxes
            .push([bx0, y - height / 2.0, bx0 + width, y + height / 2.0]);
        self.texts.push(String::new());
        (ax, y)
    }
}

fn overlaps(a: &[f64; 4], b: &[f64; 4]) -> bool {
    a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels() {
        assert_eq!(fmt(-0.25, 3), "−0.25");
        assert_eq!(fmt(2.0, 2), "2");
        assert_eq!(fmt(1e6, 2), "1.00e6");
        assert_eq!(pi_label(-std::f64::consts::FRAC_PI_2), "−π/2");
        assert_eq!(fixed(-0.001, 2), "0.00");
        assert_eq!(nice_step(0.26), 0.2);
        assert_eq!(ticks(-1.0, 1.0, 0.5), vec![-1.0, -0.5, 0.0, 0.5, 1.0]);
    }

    #[test]
    fn a_label_moves_off_a_reserved_box() {
        let mut p = Placer::new(400.0, 300.0, 0.0);
        p.reserve(0.0, 90.0, 400.0, 110.0);
        let (_, y) = p.place(10.0, 100.0, 50.0, 14.0, Align::Left);
        assert!(!(83.0..117.0).contains(&y), "{y}");
    }
}
