//! The sweep's figure (`sweep --svg`): collision rate against mean ω total
//! variation, one labelled marker per point and controller.
//!
//! Written by hand as a few dozen SVG elements: the renderer crate that will
//! draw every figure of the page and the CLI (crates/fuzzynav-draw, spec §15)
//! is being built in parallel and cannot be used yet; when it lands, this
//! module should become a call into it, so the sweep's figure looks like the
//! page's.

use crate::sweep::{Axis, Row};
use std::fmt::Write;

const WIDTH: f64 = 720.0;
const HEIGHT: f64 = 480.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 170.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 56.0;

/// Marker colours per controller, in order of first appearance (the page's
/// palette order: fuzzy blue, sign orange, saturation green, then more).
const COLOURS: [&str; 8] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
];

/// Text safe inside SVG.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// About five round tick values covering [lo, hi].
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).max(1e-12);
    let raw = span / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| span / s <= 6.0)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick label without float noise (0.30000000000000004 → 0.3).
fn label(v: f64) -> String {
    let s = format!("{:.6}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// A swept number as a marker's label: four significant digits are enough
/// to tell points apart (the tooltip and the CSV have every digit).
fn brief(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) {
        let digits = (3 - v.abs().log10().floor() as i32).clamp(0, 6) as usize;
        let t = format!("{v:.digits$}");
        let t = if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        };
        if t == "-0" {
            "0".into()
        } else {
            t
        }
    } else {
        format!("{v:.3e}")
    }
}

/// A range with some room around the data (and a width when all are equal).
fn padded(values: impl Iterator<Item = f64>, floor_zero: bool) -> (f64, f64) {
    let (mut lo, mut hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-9 {
        lo -= 0.5_f64.max(lo.abs() * 0.1);
        hi += 0.5_f64.max(hi.abs() * 0.1);
    }
    let pad = (hi - lo) * 0.08;
    lo -= pad;
    hi += pad;
    if floor_zero {
        lo = lo.max(0.0);
    }
    (lo, hi)
}

/// The whole SVG document.
pub(crate) fn draw(axes: &[Axis], rows: &[Row]) -> String {
    let (x0, x1) = padded(rows.iter().map(|r| r.mean_tv), true);
    let (y0, y1) = padded(rows.iter().map(|r| r.collision_rate), true);
    let y1 = y1.min(1.0).max(y0 + 1e-6);
    let pw = WIDTH - LEFT - RIGHT;
    let ph = HEIGHT - TOP - BOTTOM;
    let px = |x: f64| LEFT + (x - x0) / (x1 - x0) * pw;
    let py = |y: f64| TOP + ph - (y - y0) / (y1 - y0) * ph;
    let mut controllers: Vec<&str> = Vec::new();
    for r in rows {
        if !controllers.contains(&r.controller.as_str()) {
            controllers.push(&r.controller);
        }
    }
    let colour = |name: &str| {
        let k = controllers.iter().position(|c| *c == name).unwrap_or(0);
        COLOURS[k % COLOURS.len()]
    };
    let paths: Vec<String> = axes.iter().map(|a| a.path().to_string()).collect();
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(
        s,
        r#"<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>"#
    );
    let _ = writeln!(
        s,
        r#"<text x="{}" y="22" text-anchor="middle" font-size="14">Sweep of {}: collisions against chattering</text>"#,
        LEFT + pw / 2.0,
        escape(&paths.join(", "))
    );
    // Axes, grid and ticks.
    for t in ticks(x0, x1) {
        let x = px(t);
        let _ = writeln!(
            s,
            r##"<line x1="{x:.1}" y1="{TOP}" x2="{x:.1}" y2="{:.1}" stroke="#e4e4e4"/><text x="{x:.1}" y="{:.1}" text-anchor="middle">{}</text>"##,
            TOP + ph,
            TOP + ph + 16.0,
            label(t)
        );
    }
    for t in ticks(y0, y1) {
        let y = py(t);
        let _ = writeln!(
            s,
            r##"<line x1="{LEFT}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#e4e4e4"/><text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"##,
            LEFT + pw,
            LEFT - 6.0,
            y + 4.0,
            label(t)
        );
    }
    let _ = writeln!(
        s,
        r##"<rect x="{LEFT}" y="{TOP}" width="{pw}" height="{ph}" fill="none" stroke="#333"/>"##
    );
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">mean ω total variation (rad/s)</text>"#,
        LEFT + pw / 2.0,
        HEIGHT - 14.0
    );
    let _ = writeln!(
        s,
        r#"<text x="18" y="{:.1}" text-anchor="middle" transform="rotate(-90 18 {:.1})">collision rate (episodes with a collision)</text>"#,
        TOP + ph / 2.0,
        TOP + ph / 2.0
    );
    // Markers, one per point and controller, each with a tooltip. Markers
    // that fall on the same spot (a controller the swept value does not
    // touch) share one label listing their values; labels are then moved
    // down until they overlap no label placed before them.
    let value_text = |r: &Row, short: bool| -> String {
        r.values
            .iter()
            .map(|v| match v {
                serde_json::Value::String(t) => t.clone(),
                serde_json::Value::Number(n) if short => {
                    n.as_f64().map_or_else(|| n.to_string(), brief)
                }
                other => other.to_string(),
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    // (x, y, the values of every marker at that spot)
    let mut labels: Vec<(f64, f64, Vec<String>)> = Vec::new();
    for r in rows {
        let (x, y) = (px(r.mean_tv), py(r.collision_rate));
        let _ = writeln!(
            s,
            r#"<g><title>{}: {} — collision rate {}, mean ω TV {}</title><circle cx="{x:.1}" cy="{y:.1}" r="4.5" fill="{}" stroke="black" stroke-width="0.6"/></g>"#,
            escape(&r.controller),
            escape(&value_text(r, false)),
            label(r.collision_rate),
            label(r.mean_tv),
            colour(&r.controller),
        );
        let text = value_text(r, true);
        match labels
            .iter_mut()
            .find(|(lx, ly, _)| (lx - x).abs() < 1.0 && (ly - y).abs() < 1.0)
        {
            Some(l) => l.2.push(text),
            None => labels.push((x, y, vec![text])),
        }
    }
    let points = rows
        .iter()
        .map(|r| value_text(r, true))
        .collect::<std::collections::BTreeSet<_>>()
        .len();
    let right_edge = LEFT + pw;
    let mut placed: Vec<(f64, f64, f64)> = Vec::new(); // left x, baseline y, width
    for (x, y, texts) in &labels {
        // A marker every point shares (a controller the swept values do not
        // touch) says so instead of listing them all.
        let text = if texts.len() > 1 && texts.len() == points {
            format!("every point ({})", texts.len())
        } else {
            texts.join(" | ")
        };
        let width = 5.6 * text.chars().count() as f64;
        // Right of the marker, or left of it where the plot ends.
        let tx = if x + 6.0 + width > right_edge {
            (x - 6.0 - width).max(LEFT + 2.0)
        } else {
            x + 6.0
        };
        let mut ty = y - 5.0;
        for _ in 0..40 {
            let clash = placed
                .iter()
                .any(|(px, py, pw)| tx < px + pw && *px < tx + width && (ty - py).abs() < 11.0);
            if !clash {
                break;
            }
            ty += 11.0;
        }
        placed.push((tx, ty, width));
        if (ty - (y - 5.0)).abs() > 1.0 {
            // Moved away from its marker: a leader line says whose it is.
            let lx = if tx > *x { tx - 1.0 } else { tx + width + 1.0 };
            let _ = writeln!(
                s,
                r##"<line x1="{x:.1}" y1="{y:.1}" x2="{lx:.1}" y2="{:.1}" stroke="#999" stroke-width="0.6"/>"##,
                ty - 3.0
            );
        }
        let _ = writeln!(
            s,
            r#"<text x="{tx:.1}" y="{ty:.1}" font-size="10">{}</text>"#,
            escape(&text)
        );
    }
    // Legend: one entry per controller.
    let lx = LEFT + pw + 16.0;
    for (k, c) in controllers.iter().enumerate() {
        let y = TOP + 12.0 + 20.0 * k as f64;
        let _ = writeln!(
            s,
            r#"<circle cx="{lx:.1}" cy="{y:.1}" r="4.5" fill="{}" stroke="black" stroke-width="0.6"/><text x="{:.1}" y="{:.1}">{}</text>"#,
            colour(c),
            lx + 10.0,
            y + 4.0,
            escape(c)
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{lx:.1}" y="{:.1}" font-size="10">labels: {}</text>"#,
        TOP + 20.0 + 20.0 * controllers.len() as f64,
        escape(&paths.join(", "))
    );
    s.push_str("</svg>\n");
    s
}
