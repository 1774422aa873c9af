//! The page redraws only the strip of a time plot that each animation
//! frame's new rows reach (`plot::draw_plot_strip`) instead of drawing the
//! whole run again. These tests check that what the strips draw is what one
//! whole drawing draws: the same robot line pieces, and obstacle dashes that
//! go on where the whole line's pattern has got to.

use fuzzynav::recording::Recording;
use fuzzynav::scenario::preset;
use fuzzynav_draw::plot::{dash_along, draw_plot, draw_plot_strip, frame, PlotInput, PlotKind};
use fuzzynav_draw::surface::{Color, Path, Seg, Stroke, Surface, TextStyle};

/// A straight piece of a stroked path, end to end.
type Piece = ((f64, f64), (f64, f64));

/// Every stroke, as (colour, dash, pieces); fills and text are left out.
#[derive(Default)]
struct Strokes(Vec<(Color, Vec<f64>, Vec<Piece>)>);

fn pieces(p: &Path) -> Vec<Piece> {
    let mut out = Vec::new();
    let mut cur = None;
    for s in &p.segs {
        match *s {
            Seg::Move(x, y) => cur = Some((x, y)),
            Seg::Line(x, y) => {
                if let Some(a) = cur {
                    out.push((a, (x, y)));
                }
                cur = Some((x, y));
            }
            _ => cur = None,
        }
    }
    out
}

impl Surface for Strokes {
    fn fill(&mut self, _: &Path, _: Color) {}
    fn stroke(&mut self, path: &Path, st: &Stroke<'_>) {
        self.0.push((st.color, st.dash.to_vec(), pieces(path)));
    }
    fn text(&mut self, _: &str, _: f64, _: f64, _: &TextStyle) {}
    fn push_clip(&mut self, _: f64, _: f64, _: f64, _: f64) {}
    fn pop_clip(&mut self) {}
}

fn run(name: &str) -> Recording {
    let mut rec = Recording::new(preset(name).unwrap()).unwrap();
    while rec.step() {}
    rec
}

fn input<'a>(rec: &'a Recording, kind: PlotKind, width: f64, t_end: f64) -> PlotInput<'a> {
    PlotInput {
        scenario: rec.head().scenario(),
        tracks: rec.tracks(),
        kind,
        width,
        height: 300.0,
        t_axis: 100.0,
        t_end,
        cursor: None,
        range: Some((-10.0, 30.0)),
        title: None,
    }
}

/// The "on" length of a line of length `len` dashed (2, 3) from its start,
/// counted period by period.
fn on_length(len: f64) -> f64 {
    let full = (len / 5.0).floor();
    full * 2.0 + (len - full * 5.0).min(2.0)
}

fn total(p: &[Piece]) -> f64 {
    p.iter().map(|(a, b)| (b.0 - a.0).hypot(b.1 - a.1)).sum()
}

/// The plot as the page draws it while a run plays to each of `cuts` (the
/// first 0): whole up to the first, then a strip from the pixel column of
/// the previous head to just past the new one.
fn strips(out: &mut Strokes, rec: &Recording, kind: PlotKind, width: f64, cuts: &[f64]) {
    for w in cuts.windows(2) {
        let inp = input(rec, kind, width, w[1]);
        if w[0] == 0.0 {
            draw_plot(out, &inp);
        } else {
            let f = frame(&inp);
            draw_plot_strip(out, &inp, f.px(w[0]).floor(), f.px(w[1]).floor() + 2.0);
        }
    }
}

#[test]
fn dash_along_goes_on_with_the_pattern() {
    let (a, b) = ((3.0, 4.0), (90.0, 41.5));
    let len = (87.0f64).hypot(37.5);
    let mut whole = Path::new();
    dash_along(&mut whole, a, b, &[2.0, 3.0], 0.0);
    assert!((total(&pieces(&whole)) - on_length(len)).abs() < 1e-9);
    // Split anywhere: the two halves' dashes add up to the whole's.
    for u in [0.013, 0.2, 0.41, 0.5, 0.777, 0.99] {
        let m = (a.0 + (b.0 - a.0) * u, a.1 + (b.1 - a.1) * u);
        let mut first = Path::new();
        let mut second = Path::new();
        dash_along(&mut first, a, m, &[2.0, 3.0], 0.0);
        dash_along(&mut second, m, b, &[2.0, 3.0], u * len);
        let got = total(&pieces(&first)) + total(&pieces(&second));
        assert!((got - on_length(len)).abs() < 1e-9, "split at {u}: {got}");
        assert!((total(&pieces(&first)) - on_length(u * len)).abs() < 1e-9);
    }
    // Nothing for an empty line or an empty pattern.
    let mut p = Path::new();
    dash_along(&mut p, a, a, &[2.0, 3.0], 0.0);
    dash_along(&mut p, a, b, &[], 0.0);
    assert!(p.is_empty());
}

#[test]
fn a_plot_drawn_in_pieces_draws_the_whole_plots_robot_lines() {
    let rec = run("paper-dynamic");
    let t_end = rec.head().time();
    assert!(t_end > 20.0, "the run lasts {t_end} s");
    // Wide enough that no pixel column holds more than four rows: thinning
    // keeps every row, whole or in pieces.
    let width = 8000.0;
    for kind in PlotKind::ALL {
        let mut whole = Strokes::default();
        draw_plot(&mut whole, &input(&rec, kind, width, t_end));
        let cuts = [0.0, 3.3, 3.35, 10.0, 17.77, t_end * 0.9, t_end];
        let mut parts = Strokes::default();
        strips(&mut parts, &rec, kind, width, &cuts);
        let styles = fuzzynav_draw::theme::controller_styles(&rec.head().scenario().controllers);
        for st in styles {
            // Every line piece, end points bit for bit: a piece added later
            // must start at the row before its first, or a gap opens.
            let pts = |s: &Strokes| {
                let bits = |(x, y): (f64, f64)| (x.to_bits(), y.to_bits());
                let mut v: Vec<_> =
                    s.0.iter()
                        .filter(|(c, _, _)| *c == st.color)
                        .flat_map(|(_, _, p)| p.iter().map(|&(a, b)| (bits(a), bits(b))))
                        .collect();
                v.sort_unstable();
                v.dedup();
                v
            };
            let (w, p) = (pts(&whole), pts(&parts));
            assert!(w.len() > 100, "{kind:?}: {} pieces", w.len());
            assert_eq!(
                w, p,
                "{kind:?} {:?}: the pieces draw other points",
                st.color
            );
        }
    }
}

/// Whether point q lies on the piece a–b (to 1e-6 px).
fn on_piece(q: (f64, f64), (a, b): Piece) -> bool {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    if len2 == 0.0 {
        return false;
    }
    let u = ((q.0 - a.0) * dx + (q.1 - a.1) * dy) / len2;
    let (px, py) = (a.0 + u * dx, a.1 + u * dy);
    (-1e-9..=1.0 + 1e-9).contains(&u) && (q.0 - px).hypot(q.1 - py) < 1e-6
}

#[test]
fn obstacle_lines_drawn_in_pieces_keep_their_dashes() {
    let rec = run("paper-dynamic");
    let s = rec.head().scenario();
    assert!(s.obstacles.iter().any(|o| o.speed > 0.0));
    let t_end = rec.head().time();
    let ink = fuzzynav_draw::theme::OBSTACLE_STROKE;
    for kind in [PlotKind::X, PlotKind::Y] {
        let mut whole = Strokes::default();
        draw_plot(&mut whole, &input(&rec, kind, 900.0, t_end));
        // The whole plot strokes each obstacle's line with a canvas dash.
        let lines: Vec<_> = whole.0.iter().filter(|(c, _, _)| *c == ink).collect();
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].1, vec![2.0, 3.0]);
        let mut parts = Strokes::default();
        strips(
            &mut parts,
            &rec,
            kind,
            900.0,
            &[0.0, 1.0, 1.01, 7.5, t_end * 0.6, t_end],
        );
        // What the pieces ink: the dashed strokes' on pieces, the solid ones whole.
        let mut inked = Vec::new();
        for (c, dash, p) in &parts.0 {
            if *c != ink {
                continue;
            }
            for &(a, b) in p {
                if dash.is_empty() {
                    inked.push((a, b));
                } else {
                    let mut d = Path::new();
                    dash_along(&mut d, a, b, dash, 0.0);
                    inked.extend(pieces(&d));
                }
            }
        }
        // Along every whole line, every 0.05 px: inked by some piece
        // exactly where the whole line's dash (2 on, 3 off from its start) is on.
        let mut checked = 0;
        for &(a, b) in &lines[0].2 {
            let len = (b.0 - a.0).hypot(b.1 - a.1);
            let mut l = 0.025;
            while l < len {
                let phase = l % 5.0;
                if (phase - 2.0).abs() > 1e-3 && phase > 1e-3 && 5.0 - phase > 1e-3 {
                    let q = (a.0 + (b.0 - a.0) * l / len, a.1 + (b.1 - a.1) * l / len);
                    let got = inked.iter().any(|&pc| on_piece(q, pc));
                    assert_eq!(got, phase < 2.0, "{kind:?}: at {l:.3} px along {a:?}–{b:?}");
                    checked += 1;
                }
                l += 0.05;
            }
        }
        assert!(checked > 5000, "{checked} points");
    }
}

#[test]
fn a_strip_outside_the_plot_area_draws_nothing() {
    let rec = run("paper-dynamic");
    let t = rec.head().time();
    for (x0, x1) in [
        (0.0, 48.0),
        (895.0, 990.0),
        (300.0, 300.0),
        (f64::NAN, 400.0),
    ] {
        let mut out = Strokes::default();
        draw_plot_strip(&mut out, &input(&rec, PlotKind::X, 900.0, t), x0, x1);
        assert!(
            out.0.is_empty(),
            "strip {x0}..{x1}: {} strokes",
            out.0.len()
        );
    }
}

/// Every stroke and the clip it was drawn in (x from, x to; the innermost
/// clip's, intersected).
#[derive(Default)]
struct Clipped {
    clips: Vec<(f64, f64)>,
    strokes: Vec<(Color, (f64, f64), Vec<Piece>)>,
}

impl Surface for Clipped {
    fn fill(&mut self, _: &Path, _: Color) {}
    fn stroke(&mut self, path: &Path, st: &Stroke<'_>) {
        let clip = self
            .clips
            .last()
            .copied()
            .unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
        self.strokes.push((st.color, clip, pieces(path)));
    }
    fn text(&mut self, _: &str, _: f64, _: f64, _: &TextStyle) {}
    fn push_clip(&mut self, x: f64, _: f64, w: f64, _: f64) {
        let (a, b) = self
            .clips
            .last()
            .copied()
            .unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
        self.clips.push((x.max(a), (x + w).min(b)));
    }
    fn pop_clip(&mut self) {
        self.clips.pop();
    }
}

#[test]
fn strips_drawn_while_the_run_records_leave_the_whole_drawings_columns() {
    // What the page does: the recording grows a few steps a frame (its
    // last row lags the head by a step), each frame paints again the
    // columns from two steps before the last head to just past the new one.
    // Each pixel column then shows what the last strip that covered it drew
    // there; that must be what one whole drawing of the run draws there.
    let s = preset("paper-dynamic").unwrap();
    let dt = s.dt;
    let mut rec = Recording::new(s).unwrap();
    let (kind, width) = (PlotKind::Omega, 776.0);
    let mut frames: Vec<(Clipped, (f64, f64))> = Vec::new();
    let mut drawn_to = 0.0;
    {
        let mut c = Clipped::default();
        draw_plot(&mut c, &input(&rec, kind, width, 0.0));
        frames.push((c, (f64::NEG_INFINITY, f64::INFINITY)));
    }
    for k in 0..150 {
        for _ in 0..1 + k % 7 {
            rec.step();
        }
        let head = rec.head().time();
        let inp = input(&rec, kind, width, head);
        let f = frame(&inp);
        let (x0, x1) = (
            f.px((drawn_to - 2.0 * dt).max(0.0)).floor(),
            f.px(head).floor() + 2.0,
        );
        let mut c = Clipped::default();
        draw_plot_strip(&mut c, &inp, x0, x1);
        frames.push((c, (x0, x1)));
        drawn_to = head;
    }
    let head = rec.head().time();
    let mut whole = Clipped::default();
    draw_plot(&mut whole, &input(&rec, kind, width, head));
    let f = frame(&input(&rec, kind, width, head));
    // The robots' ink touching column [x, x + 1), inside its clip, bit for bit.
    let column = |c: &Clipped, x: f64| {
        let mut v: Vec<_> = c
            .strokes
            .iter()
            .filter(|(_, (a, b), _)| *a <= x && x + 1.0 <= *b)
            .flat_map(|(col, _, p)| p.iter().map(move |pc| (col, pc)))
            .filter(|(_, (a, b))| a.0.min(b.0) < x + 1.0 && a.0.max(b.0) >= x)
            .filter(|(col, _)| {
                fuzzynav_draw::theme::controller_styles(&rec.head().scenario().controllers)
                    .iter()
                    .any(|st| st.color == **col)
            })
            .map(|(col, (a, b))| {
                (
                    rgba(col),
                    a.0.to_bits(),
                    a.1.to_bits(),
                    b.0.to_bits(),
                    b.1.to_bits(),
                )
            })
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let last = f.px(head).floor() - 1.0;
    let mut x = f.m.l;
    let mut checked = 0;
    while x < last {
        let painter = frames
            .iter()
            .rev()
            .find(|(_, (a, b))| *a <= x && x + 1.0 <= *b)
            .map(|(c, _)| c)
            .unwrap();
        assert_eq!(column(painter, x), column(&whole, x), "column {x}");
        checked += 1;
        x += 1.0;
    }
    assert!(checked > 300, "{checked} columns");
}

fn rgba(c: &Color) -> (u8, u8, u8) {
    (c.r, c.g, c.b)
}
