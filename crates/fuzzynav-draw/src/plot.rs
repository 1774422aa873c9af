//! The time plots on a shared time axis: ω(t) (the paper's Figs. 14–15),
//! x(t) and y(t) of robots and obstacles (Fig. 13), and e(t).

use crate::layout::{self, nice_step, LegendEntry};
use crate::surface::{Align, Baseline, Path, Stroke, Surface, TextStyle};
use crate::theme::{self, controller_styles};
use fuzzynav::recording::Track;
use fuzzynav::Scenario;
use std::f64::consts::PI;

/// Which time plot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlotKind {
    /// The command ω(t).
    Omega,
    /// x(t) of robots and obstacles.
    X,
    /// y(t) of robots and obstacles.
    Y,
    /// The heading error e(t).
    E,
}

impl PlotKind {
    /// Every kind, in page order.
    pub const ALL: [PlotKind; 4] = [PlotKind::Omega, PlotKind::X, PlotKind::Y, PlotKind::E];

    /// The name used by the CLI and the page (`omega`, `x`, `y`, `e`).
    pub fn name(self) -> &'static str {
        match self {
            PlotKind::Omega => "omega",
            PlotKind::X => "x",
            PlotKind::Y => "y",
            PlotKind::E => "e",
        }
    }

    /// The kind of a name.
    pub fn from_name(name: &str) -> Option<PlotKind> {
        PlotKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// What the plot shows, as a title says it.
    pub fn label(self) -> &'static str {
        match self {
            PlotKind::Omega => "ω(t)",
            PlotKind::X => "x(t)",
            PlotKind::Y => "y(t)",
            PlotKind::E => "e(t)",
        }
    }

    /// The y axis title, with its unit.
    pub fn y_title(self) -> &'static str {
        match self {
            PlotKind::Omega => "ω [rad/s]",
            PlotKind::X => "x [m]",
            PlotKind::Y => "y [m]",
            PlotKind::E => "e [rad]",
        }
    }

    fn column(self, tr: &Track) -> &[f64] {
        match self {
            PlotKind::Omega => &tr.omega,
            PlotKind::X => &tr.x,
            PlotKind::Y => &tr.y,
            PlotKind::E => &tr.e,
        }
    }

    fn of_obstacles(self) -> bool {
        matches!(self, PlotKind::X | PlotKind::Y)
    }
}

/// Above this many obstacles the x(t) and y(t) plots draw the band they
/// span instead of one dashed line each: 1,000 dashed lines are a grey
/// smear that costs most of a frame, and say no more than the band.
pub const MAX_OBSTACLE_LINES: usize = 40;

/// The obstacles' dash on the x(t) and y(t) plots (on, off, CSS pixels).
const OBSTACLE_DASH: [f64; 2] = [2.0, 3.0];

/// Plot margins (left, right, top, bottom), CSS pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Margins {
    /// Left (the y tick labels and title).
    pub l: f64,
    /// Right.
    pub r: f64,
    /// Top.
    pub t: f64,
    /// Bottom (the t tick labels).
    pub b: f64,
}

/// The page's margins; a figure adds room for its title on top.
pub const MARGINS: Margins = Margins {
    l: 48.0,
    r: 10.0,
    t: 8.0,
    b: 24.0,
};

/// Everything a time plot is drawn from.
pub struct PlotInput<'a> {
    /// The document in force (ω_max, the obstacles).
    pub scenario: &'a Scenario,
    /// Each robot's recorded rows.
    pub tracks: &'a [Track],
    /// Which plot.
    pub kind: PlotKind,
    /// Surface width, CSS pixels.
    pub width: f64,
    /// Surface height, CSS pixels.
    pub height: f64,
    /// The time axis runs from 0 to this.
    pub t_axis: f64,
    /// Rows up to this time are drawn (the head of the run).
    pub t_end: f64,
    /// A vertical line at the time shown, if any.
    pub cursor: Option<f64>,
    /// The y range; `None` = [`y_range`]'s.
    pub range: Option<(f64, f64)>,
    /// A figure's title; a figure also gets a legend.
    pub title: Option<String>,
}

/// The plot's frame: margins, size and the data → pixel mapping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Margins.
    pub m: Margins,
    /// Width.
    pub w: f64,
    /// Height.
    pub h: f64,
    /// Time axis length.
    pub t_axis: f64,
    /// y range, low.
    pub y0: f64,
    /// y range, high.
    pub y1: f64,
}

impl Frame {
    /// Pixel x of time t.
    pub fn px(&self, t: f64) -> f64 {
        self.m.l + (t / self.t_axis) * (self.w - self.m.l - self.m.r)
    }

    /// Pixel y of value v.
    pub fn py(&self, v: f64) -> f64 {
        self.m.t + (1.0 - (v - self.y0) / (self.y1 - self.y0)) * (self.h - self.m.t - self.m.b)
    }

    /// The time under pixel x.
    pub fn time_at(&self, x: f64) -> f64 {
        (x - self.m.l) / (self.w - self.m.l - self.m.r).max(1.0) * self.t_axis
    }
}

fn rows_upto(tr: &Track, t_end: f64, dt: f64) -> usize {
    tr.rows_before(t_end + 0.5 * dt)
}

/// The y range a plot of `kind` shows for rows up to `t_end`: ±1.15 ω_max
/// for ω; the smallest of π/8, π/4, π/2, π holding e; for x and y, start,
/// goal, the obstacles at 0 and at `t_end`, and the robots, padded to nice
/// steps.
pub fn y_range(kind: PlotKind, s: &Scenario, tracks: &[Track], t_end: f64) -> (f64, f64) {
    match kind {
        PlotKind::Omega => {
            let m = s.robot.omega_max.max(1e-6) * 1.15;
            (-m, m)
        }
        PlotKind::E => {
            let mx = tracks
                .iter()
                .flat_map(|tr| tr.e[..rows_upto(tr, t_end, s.dt)].iter())
                .fold(0.0f64, |a, &v| a.max(v.abs()));
            let want = [PI / 8.0, PI / 4.0, PI / 2.0, PI]
                .into_iter()
                .find(|&v| v >= mx * 1.05)
                .unwrap_or(PI);
            (-want, want)
        }
        PlotKind::X | PlotKind::Y => {
            let pick = |x: f64, y: f64| if kind == PlotKind::X { x } else { y };
            let mut lo = pick(s.start.x, s.start.y).min(pick(s.goal.x, s.goal.y));
            let mut hi = pick(s.start.x, s.start.y).max(pick(s.goal.x, s.goal.y));
            for o in &s.obstacles {
                for t in [0.0, t_end] {
                    let c = o.center_at(t);
                    lo = lo.min(pick(c.x, c.y));
                    hi = hi.max(pick(c.x, c.y));
                }
            }
            for tr in tracks {
                for &v in &kind.column(tr)[..rows_upto(tr, t_end, s.dt)] {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
            let pad = (0.08 * (hi - lo)).max(0.5);
            let step = nice_step((hi - lo + 2.0 * pad) / 4.0);
            (
                libm::floor((lo - pad) / step) * step,
                libm::ceil((hi + pad) / step) * step,
            )
        }
    }
}

/// The frame a plot input is drawn in.
pub fn frame(input: &PlotInput<'_>) -> Frame {
    let (y0, y1) = input
        .range
        .unwrap_or_else(|| y_range(input.kind, input.scenario, input.tracks, input.t_end));
    let mut m = MARGINS;
    if input.title.is_some() {
        m.t = 30.0;
    }
    Frame {
        m,
        w: input.width,
        h: input.height,
        t_axis: if input.t_axis > 0.0 {
            input.t_axis
        } else {
            1.0
        },
        y0,
        y1: if y1 > y0 { y1 } else { y0 + 1.0 },
    }
}

/// Background, grid, ticks, frame and axis titles.
pub fn draw_axes(out: &mut dyn Surface, f: &Frame, kind: PlotKind) {
    let m = f.m;
    let (w, h) = (f.w, f.h);
    let mut bg = Path::new();
    bg.rect(0.0, 0.0, w, h);
    out.fill(&bg, theme::PLOT_BG);
    let y_ticks: Vec<(f64, String)> = if kind == PlotKind::E {
        let q = if f.y1 >= PI - 1e-9 {
            PI / 2.0
        } else if f.y1 >= PI / 2.0 - 1e-9 {
            PI / 4.0
        } else {
            f.y1 / 2.0
        };
        layout::ticks(-f.y1, f.y1, q)
            .into_iter()
            .map(|v| (v, layout::pi_label(v)))
            .collect()
    } else {
        let st = nice_step((f.y1 - f.y0) / 4.0);
        layout::ticks(f.y0, f.y1, st)
            .into_iter()
            .map(|v| (v, layout::fmt(v, 3)))
            .collect()
    };
    let tick_font = TextStyle::new(11.0, theme::INK_MUTED);
    let mut grid = Path::new();
    let mut axis = Path::new();
    let st = tick_font.align(Align::Right);
    for (v, text) in &y_ticks {
        let y = libm::round(f.py(*v)) + 0.5;
        let p = if v.abs() < 1e-12 {
            &mut axis
        } else {
            &mut grid
        };
        p.move_to(m.l, y).line_to(w - m.r, y);
        out.text(text, m.l - 5.0, y, &st);
    }
    let ts = nice_step(f.t_axis / libm::floor((w - m.l - m.r) / 70.0).max(2.0));
    let bottom = h - m.b;
    let st = tick_font.baseline(Baseline::Top);
    let mut last_right = f64::NEG_INFINITY;
    let mut vgrid = Path::new();
    for t in layout::ticks(0.0, f.t_axis, ts) {
        let x = libm::round(f.px(t)) + 0.5;
        let p = if t.abs() < 1e-12 {
            &mut axis
        } else {
            &mut vgrid
        };
        p.move_to(x, m.t).line_to(x, bottom);
        let text = layout::fmt(t, 2);
        let tw = tick_font.width(&text);
        let left = (x - tw / 2.0).min(w - 2.0 - tw).max(2.0);
        if left < last_right + 6.0 {
            continue;
        }
        last_right = left + tw;
        out.text(&text, left, bottom + 4.0, &st);
    }
    out.stroke(&vgrid, &Stroke::solid(theme::GRID_MINOR, 1.0));
    out.stroke(&grid, &Stroke::solid(theme::GRID_MAJOR, 1.0));
    out.stroke(&axis, &Stroke::solid(theme::GRID_AXIS, 1.0));
    let mut fr = Path::new();
    fr.rect(
        m.l + 0.5,
        m.t + 0.5,
        w - m.l - m.r - 1.0,
        h - m.t - m.b - 1.0,
    );
    out.stroke(&fr, &Stroke::solid(theme::GRID_AXIS, 1.0));
    // The t title sits in the bottom-left corner, under the y labels, so no
    // tick label can run into it.
    let title = TextStyle::new(11.0, theme::INK)
        .bold()
        .align(Align::Right)
        .baseline(Baseline::Bottom);
    out.text("t [s]", m.l - 8.0, h - 1.0, &title);
    let title = TextStyle::new(11.0, theme::INK)
        .bold()
        .align(Align::Center)
        .vertical();
    out.text(kind.y_title(), 11.0, m.t + (h - m.t - m.b) / 2.0, &title);
}

/// The polyline of `col` over `t` in pixels, thinned to at most four
/// points per pixel column (first, lowest, highest, last, in time order), so
/// a long run costs its width, not its length, and a chattering line keeps
/// its full band.
pub fn thinned(f: &Frame, t: &[f64], col: &[f64]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(t.len().min(4 * f.w as usize + 8));
    let mut i = 0;
    while i < t.len() {
        let x = f.px(t[i]);
        let bin = libm::floor(x);
        let mut j = i + 1;
        while j < t.len() && libm::floor(f.px(t[j])) == bin {
            j += 1;
        }
        if j - i <= 4 {
            out.extend((i..j).map(|k| (f.px(t[k]), f.py(col[k]))));
        } else {
            let (mut lo, mut hi) = (i, i);
            for k in i..j {
                if col[k] < col[lo] {
                    lo = k;
                }
                if col[k] > col[hi] {
                    hi = k;
                }
            }
            let mut ks = [i, lo.min(hi), lo.max(hi), j - 1];
            ks.sort_unstable();
            let mut prev = usize::MAX;
            for k in ks {
                if k != prev {
                    out.push((f.px(t[k]), f.py(col[k])));
                    prev = k;
                }
            }
        }
        i = j;
    }
    out
}

/// A polyline dashed along the time axis rather than along its length:
/// the pattern's on and off pieces are spans of x, so a chattering line
/// shows its dash as regular columns instead of the stripes that a dash
/// along a zigzag makes; a flat line looks as a path dash would.
pub fn dash_in_time(pts: &[(f64, f64)], dash: &[f64], x0: f64) -> Path {
    let mut p = Path::new();
    if pts.is_empty() {
        return p;
    }
    if pts.len() == 1 {
        p.move_to(pts[0].0, pts[0].1)
            .line_to(pts[0].0 + 0.5, pts[0].1);
        return p;
    }
    let period: f64 = dash.iter().sum();
    if dash.is_empty() || period.is_nan() || period <= 0.0 {
        p.move_to(pts[0].0, pts[0].1);
        for &(x, y) in &pts[1..] {
            p.line_to(x, y);
        }
        return p;
    }
    // Whether x is in an "on" piece, and where that piece ends.
    let phase = |x: f64| -> (bool, f64) {
        let q = libm::floor((x - x0) / period);
        let base = x0 + q * period;
        let mut c = base;
        for (j, &d) in dash.iter().enumerate() {
            if x < c + d - 1e-9 {
                return (j % 2 == 0, c + d);
            }
            c += d;
        }
        (true, base + period + dash[0])
    };
    let mut down = false;
    for w in pts.windows(2) {
        let ((ax, ay), (bx, by)) = (w[0], w[1]);
        let (mut xa, mut ya) = (ax, ay);
        loop {
            let (on, nb) = phase(xa);
            let xe = nb.min(bx);
            let ye = if bx > ax {
                ay + (by - ay) * (xe - ax) / (bx - ax)
            } else {
                by
            };
            if on {
                if !down {
                    p.move_to(xa, ya);
                    down = true;
                }
                p.line_to(xe, ye);
            } else {
                down = false;
            }
            if xe >= bx {
                break;
            }
            xa = xe;
            ya = ye;
        }
    }
    p
}

/// Appends to `p` the "on" pieces of the straight line from `a` to `b`
/// dashed with `dash` (on, off, …), whose pattern has already run `skip`
/// pixels before `a`: what a canvas or SVG dash of the whole line draws
/// between those two points.
pub fn dash_along(p: &mut Path, a: (f64, f64), b: (f64, f64), dash: &[f64], skip: f64) {
    let len = libm::hypot(b.0 - a.0, b.1 - a.1);
    let period: f64 = dash.iter().sum();
    if !(len > 0.0 && period > 0.0 && skip.is_finite()) {
        return;
    }
    let at = |l: f64| (a.0 + (b.0 - a.0) * l / len, a.1 + (b.1 - a.1) * l / len);
    // Where the pattern is at `a`, then walk its pieces to the end of the line.
    let mut phase = skip - libm::floor(skip / period) * period;
    let mut j = 0;
    while phase >= dash[j] {
        phase -= dash[j];
        j = (j + 1) % dash.len();
    }
    let mut l = 0.0;
    while l < len {
        let end = (l + dash[j] - phase).min(len);
        if j % 2 == 0 && end > l {
            let (x0, y0) = at(l);
            let (x1, y1) = at(end);
            p.move_to(x0, y0).line_to(x1, y1);
        }
        l = end;
        phase = 0.0;
        j = (j + 1) % dash.len();
    }
}

/// The legend entries of a plot figure.
pub fn legend_entries(input: &PlotInput<'_>) -> Vec<LegendEntry> {
    let styles = controller_styles(&input.scenario.controllers);
    let mut e: Vec<LegendEntry> = input
        .scenario
        .controllers
        .iter()
        .zip(&styles)
        .map(|(c, st)| LegendEntry::line(st.color, st.dash, 1.6, c.name()))
        .collect();
    let n = input.scenario.obstacles.len();
    if input.kind.of_obstacles() && n > 0 {
        if n > MAX_OBSTACLE_LINES {
            let mut b = LegendEntry::line(
                theme::OBSTACLE_BAND,
                &[],
                1.0,
                format!("{n} obstacles (range)"),
            );
            b.swatch = true;
            e.push(b);
        } else {
            e.push(LegendEntry::line(
                theme::OBSTACLE_STROKE,
                &OBSTACLE_DASH,
                1.2,
                "obstacles",
            ));
        }
    }
    e
}

/// Draws the obstacles' lines (or their band) from `t_from` to `t_end`
/// (`t_from` = 0: the whole run, as a figure draws it).
pub fn draw_obstacles(out: &mut dyn Surface, f: &Frame, input: &PlotInput<'_>, t_from: f64) {
    let s = input.scenario;
    if !input.kind.of_obstacles()
        || s.obstacles.is_empty()
        || input.t_end.is_nan()
        || input.t_end <= 0.0
        || t_from >= input.t_end
    {
        return;
    }
    let t_from = t_from.max(0.0);
    let pick = |o: &fuzzynav::Obstacle, t: f64| {
        let c = o.center_at(t);
        if input.kind == PlotKind::X {
            c.x
        } else {
            c.y
        }
    };
    let (xa, xc) = (f.px(t_from), f.px(input.t_end));
    if s.obstacles.len() <= MAX_OBSTACLE_LINES {
        // Obstacles move in straight lines: one dashed subpath each.
        let mut p = Path::new();
        if t_from == 0.0 {
            for o in &s.obstacles {
                p.move_to(xa, f.py(pick(o, 0.0)))
                    .line_to(xc, f.py(pick(o, input.t_end)));
            }
            out.stroke(
                &p,
                &Stroke::solid(theme::OBSTACLE_STROKE, 1.2).dashed(&OBSTACLE_DASH),
            );
        } else {
            // A piece added to a plot drawn before: its dashes go on where
            // the line's pattern (from t = 0) has got to, as solid pieces,
            // so the joined line looks as if drawn whole.
            let x0 = f.px(0.0);
            for o in &s.obstacles {
                let y0 = f.py(pick(o, 0.0));
                let (ya, yc) = (f.py(pick(o, t_from)), f.py(pick(o, input.t_end)));
                let skip = libm::hypot(xa - x0, ya - y0);
                dash_along(&mut p, (xa, ya), (xc, yc), &OBSTACLE_DASH, skip);
            }
            out.stroke(&p, &Stroke::solid(theme::OBSTACLE_STROKE, 1.2));
        }
        return;
    }
    // The band between the lowest and the highest obstacle at each time:
    // the lines are straight, so their envelopes are piecewise linear and 64
    // samples draw them to well under a pixel on any plot.
    let ends: Vec<(f64, f64)> = s
        .obstacles
        .iter()
        .map(|o| (pick(o, t_from), pick(o, input.t_end)))
        .collect();
    // A piece added to a drawn plot gets samples in proportion to its share
    // of the run, at least its two ends.
    let n = if t_from == 0.0 {
        64
    } else {
        let share = (input.t_end - t_from) / input.t_end;
        (libm::ceil(64.0 * share) as usize).clamp(1, 64)
    };
    let mut top = Vec::with_capacity(n + 1);
    let mut bot = Vec::with_capacity(n + 1);
    for j in 0..=n {
        let u = j as f64 / n as f64;
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &(a, b) in &ends {
            let v = a + (b - a) * u;
            lo = lo.min(v);
            hi = hi.max(v);
        }
        let x = xa + (xc - xa) * u;
        top.push((x, f.py(hi)));
        bot.push((x, f.py(lo)));
    }
    let mut p = Path::new();
    p.move_to(top[0].0, top[0].1);
    for &(x, y) in &top[1..] {
        p.line_to(x, y);
    }
    for &(x, y) in bot.iter().rev() {
        p.line_to(x, y);
    }
    p.close();
    out.fill(&p, theme::OBSTACLE_BAND);
}

/// Draws the robots' lines for rows from `t_from` up to `t_end` (joined to
/// the last row before `t_from`, so a piece added to a drawn plot continues
/// its line), the last controller first so the first (fuzzy, by default) is
/// on top of the others' chattering.
pub fn draw_robots(out: &mut dyn Surface, f: &Frame, input: &PlotInput<'_>, t_from: f64) {
    let dt = input.scenario.dt;
    let styles = controller_styles(&input.scenario.controllers);
    for (tr, st) in input.tracks.iter().zip(&styles).rev() {
        let n = rows_upto(tr, input.t_end, dt);
        let i0 = if t_from > 0.0 {
            rows_upto(tr, t_from, dt).saturating_sub(1)
        } else {
            0
        };
        if n == 0 || (t_from > 0.0 && i0 + 1 >= n) {
            continue;
        }
        let pts = thinned(f, &tr.t[i0..n], &input.kind.column(tr)[i0..n]);
        let p = dash_in_time(&pts, st.dash, f.px(0.0));
        out.stroke(&p, &Stroke::solid(st.color, 1.4).rounded());
    }
}

/// Draws the time cursor, a vertical line at t inside the plot area (the
/// page draws it over a cached layer of the rest, so seeking redraws no
/// data).
pub fn draw_cursor(out: &mut dyn Surface, f: &Frame, t: f64) {
    let m = f.m;
    let x = f.px(t);
    if !(x >= m.l && x <= f.w - m.r) {
        return;
    }
    let mut p = Path::new();
    p.move_to(x, m.t).line_to(x, f.h - m.b);
    out.stroke(&p, &Stroke::solid(theme::CURSOR, 1.0));
}

/// Draws a whole time plot.
pub fn draw_plot(out: &mut dyn Surface, input: &PlotInput<'_>) {
    let f = frame(input);
    draw_body(out, &f, input, 0.0);
    let m = f.m;
    if let Some(t) = input.cursor {
        draw_cursor(out, &f, t);
    }
    if let Some(title) = &input.title {
        let entries = legend_entries(input);
        layout::legend(out, &entries, f.w - m.r - 6.0, m.t + 6.0);
        layout::title(out, title, m.l, 8.0);
    }
}

/// How far left of a strip its data is drawn from (pixels): more than half
/// the widest line plus its anti-aliasing.
const STRIP_REACH: f64 = 3.0;

/// Draws the strip of a time plot between pixel columns `x0` and `x1`
/// (clipped to the plot area) as [`draw_plot`] draws it there, over a plot
/// drawn before in the same frame (size, axes, y range): a playing run
/// redraws only the few columns its new rows reach, instead of the whole
/// run (docs/performance.md). The strip's background is painted again and
/// its data drawn from `STRIP_REACH` (3) pixels left of it, so the columns are
/// what a whole drawing gives them; the page starts each strip at a whole
/// pixel.
pub fn draw_plot_strip(out: &mut dyn Surface, input: &PlotInput<'_>, x0: f64, x1: f64) {
    let f = frame(input);
    let m = f.m;
    let (a, b) = (x0.max(m.l), x1.min(f.w - m.r));
    if x0.is_nan() || x1.is_nan() || b <= a {
        return;
    }
    out.push_clip(a, m.t, b - a, f.h - m.t - m.b);
    // The data from a few pixels left of the strip: a line drawn there
    // reaches into the strip by half its width and its anti-aliasing.
    draw_body(out, &f, input, f.time_at(a - STRIP_REACH).max(0.0));
    out.pop_clip();
}

/// Background, axes, the ω plot's saturation levels and the data from
/// `t_from` (0: the whole run).
fn draw_body(out: &mut dyn Surface, f: &Frame, input: &PlotInput<'_>, t_from: f64) {
    let m = f.m;
    draw_axes(out, f, input.kind);
    if input.kind == PlotKind::Omega {
        // The ±ω_max saturation levels.
        let wm = input.scenario.robot.omega_max;
        let mut p = Path::new();
        for v in [wm, -wm] {
            p.move_to(m.l, f.py(v)).line_to(f.w - m.r, f.py(v));
        }
        out.stroke(
            &p,
            &Stroke::solid(theme::GRID_AXIS, 1.0).dashed(&[4.0, 4.0]),
        );
    }
    out.push_clip(m.l, m.t, f.w - m.l - m.r, f.h - m.t - m.b);
    draw_obstacles(out, f, input, t_from);
    draw_robots(out, f, input, t_from);
    out.pop_clip();
}
