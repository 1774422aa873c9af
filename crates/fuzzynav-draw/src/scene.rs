//! The scene: metric grid, goal, obstacles (with inflated radii and
//! velocity arrows), start, trails, the planner's explanation for one
//! robot, the robots, the scale bar and axis titles; for a figure also its
//! title and legend. Also the geometry of what can be grabbed (handles) and
//! the hit test, so the page keeps no copy of either.

use crate::layout::{self, nice_step, LegendEntry, Placer};
use crate::surface::{Align, Baseline, Path, Stroke, Surface, TextStyle};
use crate::theme::{self, controller_styles};
use fuzzynav::planner::PointKind;
use fuzzynav::recording::Track;
use fuzzynav::world::Status;
use fuzzynav::{Scenario, World};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

pub use crate::hit::{heading_handle, hit, obstacle_handles, Hit, Selection};
pub use crate::view::View;

/// A velocity arrow shows where a moving obstacle will be this many seconds
/// ahead.
pub const ARROW_SECONDS: f64 = 10.0;

/// Radius of a drawn handle, CSS pixels.
pub const HANDLE_PX: f64 = 7.0;

/// Above this many obstacles in view, the inflated radii are drawn as faint
/// solid rings instead of dashed ones.
pub const MAX_DASHED_RINGS: usize = 200;

/// Below this on-screen radius an obstacle's number goes beside it.
const SMALL_PX: f64 = 13.0;

/// Everything the scene is drawn from: the world at the step shown (its
/// scenario is the document in force there), the run's recorded history
/// (the trails) and how to show it.
pub struct SceneInput<'a> {
    /// The world at the step shown.
    pub world: &'a World,
    /// Each robot's recorded rows (trails are drawn up to the step shown).
    pub tracks: &'a [Track],
    /// Where and how large.
    pub view: View,
    /// Draw the inflated radii.
    pub show_inflated: bool,
    /// Draw the planner's explanation for robot `explain`.
    pub show_overlay: bool,
    /// The robot whose planner is explained (index into the controllers).
    pub explain: usize,
    /// The selection, with its handles (the page only).
    pub selection: Option<Selection>,
    /// A figure's title; a figure also gets a legend.
    pub title: Option<String>,
}

/// Draws the grid, tick labels and background (what only changes with the
/// view: the page caches it).
pub fn draw_background(out: &mut dyn Surface, v: &View) {
    let mut bg = Path::new();
    bg.rect(0.0, 0.0, v.width, v.height);
    out.fill(&bg, theme::SCENE_BG);
    let step = nice_step(80.0 / v.scale);
    let minor = step / 5.0;
    let (x0, y1) = v.to_world(0.0, 0.0);
    let (x1, y0) = v.to_world(v.width, v.height);
    let lines = |out: &mut dyn Surface, st: f64, color| {
        let mut p = Path::new();
        for x in layout::ticks(x0, x1, st) {
            let sx = libm::round(v.to_px(x, 0.0).0) + 0.5;
            p.move_to(sx, 0.0).line_to(sx, v.height);
        }
        for y in layout::ticks(y0, y1, st) {
            let sy = libm::round(v.to_px(0.0, y).1) + 0.5;
            p.move_to(0.0, sy).line_to(v.width, sy);
        }
        out.stroke(&p, &Stroke::solid(color, 1.0));
    };
    if minor * v.scale >= 10.0 && (x1 - x0) / minor < 400.0 && (y1 - y0) / minor < 400.0 {
        lines(out, minor, theme::GRID_MINOR);
    }
    lines(out, step, theme::GRID_MAJOR);
    let (ox, oy) = v.to_px(0.0, 0.0);
    let mut p = Path::new();
    let (ox, oy) = (libm::round(ox) + 0.5, libm::round(oy) + 0.5);
    p.move_to(ox, 0.0).line_to(ox, v.height);
    p.move_to(0.0, oy).line_to(v.width, oy);
    out.stroke(&p, &Stroke::solid(theme::GRID_AXIS, 1.0));
    // Tick labels on the bottom and left edges, on a light strip.
    let mut strip = Path::new();
    strip.rect(0.0, v.height - 18.0, v.width, 18.0);
    strip.rect(0.0, 0.0, 34.0, v.height - 18.0);
    out.fill(&strip, theme::WHITE.alpha(0.85));
    let digits = if step < 1.0 {
        (libm::ceil(-libm::log10(step)) as usize).min(3)
    } else {
        0
    };
    let st = TextStyle::new(11.0, theme::INK_MUTED)
        .align(Align::Center)
        .baseline(Baseline::Bottom);
    for x in layout::ticks(x0, x1, step) {
        let sx = v.to_px(x, 0.0).0;
        if sx < 44.0 || sx > v.width - 62.0 {
            continue;
        }
        out.text(&layout::fixed(x, digits), sx, v.height - 3.0, &st);
    }
    let st = st.align(Align::Right).baseline(Baseline::Middle);
    for y in layout::ticks(y0, y1, step) {
        let sy = v.to_px(0.0, y).1;
        if sy < 10.0 || sy > v.height - 26.0 {
            continue;
        }
        out.text(&layout::fixed(y, digits), 31.0, sy, &st);
    }
}

/// The scale bar's box (x0, y0, x1, y1): labels keep off it.
fn scale_bar_box(v: &View) -> ([f64; 4], f64) {
    let step = nice_step(80.0 / v.scale);
    let px = step * v.scale;
    let x1 = v.width - 52.0;
    let y = v.height - 26.0;
    ([x1 - px - 4.0, y - 18.0, x1 + 4.0, y + 4.0], step)
}

fn draw_axes_titles(out: &mut dyn Surface, v: &View) {
    let st = TextStyle::new(11.0, theme::INK)
        .bold()
        .align(Align::Right)
        .baseline(Baseline::Bottom);
    out.text("x [m]", v.width - 6.0, v.height - 3.0, &st);
    let st = TextStyle::new(11.0, theme::INK).bold().vertical();
    out.text("y [m]", 11.0, v.height - 24.0, &st);
    let (b, step) = scale_bar_box(v);
    let (x0, x1, y) = (b[0] + 4.0, b[2] - 4.0, b[3] - 4.0);
    let mut p = Path::new();
    p.move_to(x0, y).line_to(x1, y);
    p.move_to(x0, y - 4.0).line_to(x0, y + 2.0);
    p.move_to(x1, y - 4.0).line_to(x1, y + 2.0);
    out.stroke(&p, &Stroke::solid(theme::INK, 1.5));
    let st = TextStyle::new(11.0, theme::INK)
        .align(Align::Center)
        .baseline(Baseline::Bottom);
    out.text(
        &format!("{} m", layout::fmt(step, 3)),
        (x0 + x1) / 2.0,
        y - 4.0,
        &st,
    );
}

/// A label with a white halo, moved by the placer off what is already there.
#[allow(clippy::too_many_arguments)]
fn label(
    out: &mut dyn Surface,
    placer: &mut Placer,
    text: &str,
    x: f64,
    y: f64,
    color: crate::surface::Color,
    align: Align,
    small: bool,
) {
    let st = TextStyle::new(if small { 10.0 } else { 12.0 }, color)
        .bold()
        .align(align)
        .halo(3.0);
    let (x, y) = placer.place_text(text, x, y, st.width(text), 14.0, align);
    out.text(text, x, y, &st);
}

fn polar(sx: f64, sy: f64, a: f64, r: f64) -> (f64, f64) {
    (sx + libm::cos(a) * r, sy - libm::sin(a) * r)
}

fn ray(out: &mut dyn Surface, sx: f64, sy: f64, a: f64, len: f64, st: &Stroke<'_>) {
    let (ex, ey) = polar(sx, sy, a, len);
    let mut p = Path::new();
    p.move_to(sx, sy).line_to(ex, ey);
    out.stroke(&p, st);
}

fn wedge(
    out: &mut dyn Surface,
    sx: f64,
    sy: f64,
    a0: f64,
    a1: f64,
    r: f64,
    fill: crate::surface::Color,
) {
    let mut p = Path::new();
    p.move_to(sx, sy).arc(sx, sy, r, -a0, -a1, true).close();
    out.fill(&p, fill);
}

fn arrow_into(shafts: &mut Path, heads: &mut Path, x0: f64, y0: f64, x1: f64, y1: f64, head: f64) {
    let a = libm::atan2(y1 - y0, x1 - x0);
    if libm::hypot(x1 - x0, y1 - y0) < 1.0 {
        return;
    }
    shafts.move_to(x0, y0).line_to(
        x1 - libm::cos(a) * head * 0.6,
        y1 - libm::sin(a) * head * 0.6,
    );
    heads
        .move_to(x1, y1)
        .line_to(
            x1 - libm::cos(a - 0.42) * head,
            y1 - libm::sin(a - 0.42) * head,
        )
        .line_to(
            x1 - libm::cos(a + 0.42) * head,
            y1 - libm::sin(a + 0.42) * head,
        )
        .close();
}

#[allow(clippy::too_many_arguments)]
fn arrow(
    out: &mut dyn Surface,
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
    color: crate::surface::Color,
    width: f64,
    head: f64,
) {
    let (mut s, mut h) = (Path::new(), Path::new());
    arrow_into(&mut s, &mut h, x0, y0, x1, y1, head);
    out.stroke(&s, &Stroke::solid(color, width));
    out.fill(&h, color);
}

/// The legend entries of a scene figure.
pub fn legend_entries(s: &Scenario, show_inflated: bool) -> Vec<LegendEntry> {
    let styles = controller_styles(&s.controllers);
    let mut e: Vec<LegendEntry> = s
        .controllers
        .iter()
        .zip(&styles)
        .map(|(c, st)| {
            LegendEntry::line(
                st.color,
                st.dash,
                2.0,
                format!("{} robot and trail", c.name()),
            )
        })
        .collect();
    if !s.obstacles.is_empty() {
        e.push(LegendEntry::line(
            theme::OBSTACLE_STROKE,
            &[],
            1.5,
            "obstacle",
        ));
        if show_inflated {
            e.push(LegendEntry::line(
                theme::INFLATED,
                &[4.0, 4.0],
                1.0,
                "inflated radius",
            ));
        }
    }
    e
}

/// Where a figure's legend box starts: beside the title, top right, when
/// both fit on the width; under the title otherwise (a narrow figure).
pub fn legend_top(width: f64, legend_width: f64, title_width: f64) -> f64 {
    if 42.0 + title_width + 12.0 <= width - 8.0 - legend_width {
        8.0
    } else {
        30.0
    }
}

/// Draws the whole scene (background included).
pub fn draw_scene(out: &mut dyn Surface, input: &SceneInput<'_>) {
    draw_background(out, &input.view);
    draw_foreground(out, input);
}

/// Draws everything over the background: the page draws this every frame
/// over its cached background. Returns the boxes its labels were placed in
/// and those they kept off (empty text), in surface pixels.
pub fn draw_foreground(out: &mut dyn Surface, input: &SceneInput<'_>) -> Vec<(String, [f64; 4])> {
    let v = &input.view;
    let w = input.world;
    let s = w.scenario();
    let t = w.time();
    let mut placer = Placer::new(v.width, v.height, 20.0);
    // Labels keep off the robots, the scale bar and the tick strips.
    let rr = (s.robot.radius * v.scale).max(5.0) + 3.0;
    for r in w.robots() {
        let (sx, sy) = v.to_px(r.pose.x, r.pose.y);
        placer.reserve(sx - rr, sy - rr, sx + rr, sy + rr);
    }
    let (bar, _) = scale_bar_box(v);
    placer.reserve(bar[0], bar[1], bar[2], bar[3]);
    let mut legend_box = None;
    if let Some(title) = &input.title {
        let entries = legend_entries(s, input.show_inflated);
        let (lw, lh) = layout::legend_size(&entries);
        let tw = TextStyle::new(13.0, theme::INK).bold().width(title);
        let top = legend_top(v.width, lw, tw);
        placer.reserve(v.width - 8.0 - lw, top, v.width - 8.0, top + lh);
        placer.reserve(40.0, 6.0, 44.0 + tw, 24.0);
        legend_box = Some((entries, top));
    }
    let plan = if input.show_overlay {
        w.robots()
            .get(input.explain)
            .map(|r| s.plan_at(r.pose.position(), r.pose.heading, t))
    } else {
        None
    };
    draw_goal(out, &mut placer, s, v);
    draw_obstacles(out, &mut placer, input, plan.as_ref());
    draw_start(out, &mut placer, s, v);
    draw_trails(out, input);
    if let Some(plan) = &plan {
        draw_plan(out, &mut placer, input, plan);
    }
    draw_robots(out, input);
    if let Some(sel) = input.selection {
        draw_selection(out, &mut placer, input, sel);
    }
    draw_axes_titles(out, v);
    if let (Some(title), Some((entries, top))) = (&input.title, legend_box) {
        layout::legend(out, &entries, v.width - 8.0, top);
        layout::title(out, title, 42.0, 8.0);
    }
    placer.into_boxes()
}

fn draw_goal(out: &mut dyn Surface, placer: &mut Placer, s: &Scenario, v: &View) {
    let (gx, gy) = v.to_px(s.goal.x, s.goal.y);
    let r = (s.goal_tolerance * v.scale).max(4.0);
    let mut p = Path::new();
    p.circle(gx, gy, r);
    out.fill(&p, theme::GOAL_FILL);
    out.stroke(&p, &Stroke::solid(theme::GOAL, 2.0));
    let mut p = Path::new();
    p.move_to(gx - 7.0, gy).line_to(gx + 7.0, gy);
    p.move_to(gx, gy - 7.0).line_to(gx, gy + 7.0);
    out.stroke(&p, &Stroke::solid(theme::GOAL, 2.0));
    label(
        out,
        placer,
        "goal",
        gx + r + 5.0,
        gy - r - 2.0,
        theme::GOAL,
        Align::Left,
        false,
    );
}

fn draw_obstacles(
    out: &mut dyn Surface,
    placer: &mut Placer,
    input: &SceneInput<'_>,
    plan: Option<&fuzzynav::Plan>,
) {
    let v = &input.view;
    let s = input.world.scenario();
    let t = input.world.time();
    let sc = v.scale;
    let inflate = s.robot.radius + s.planner.safety_margin;
    // Only what can be seen; one path per style for all of them (one path
    // per circle dominated the frame with many obstacles).
    let vis: Vec<(usize, f64, f64, f64)> = s
        .obstacles
        .iter()
        .enumerate()
        .filter_map(|(i, o)| {
            let c = o.center_at(t);
            let (x, y) = v.to_px(c.x, c.y);
            let reach = (o.radius + inflate) * sc + 50.0;
            let inside = x + reach >= 0.0
                && x - reach <= v.width
                && y + reach >= 0.0
                && y - reach <= v.height;
            inside.then_some((i, x, y, (o.radius * sc).max(2.0)))
        })
        .collect();
    // Dashing hundreds of rings costs most of a frame; past
    // MAX_DASHED_RINGS a faint solid ring says the same.
    let ring_stroke = if vis.len() > MAX_DASHED_RINGS {
        Stroke::solid(theme::INFLATED.alpha(0.5), 1.0)
    } else {
        Stroke::solid(theme::INFLATED, 1.0).dashed(&[4.0, 4.0])
    };
    let rings = input.show_inflated && !vis.is_empty();
    let body = |moving: bool| -> Vec<(f64, f64, f64, f64)> {
        vis.iter()
            .filter(|&&(i, ..)| (s.obstacles[i].speed > 0.0) == moving)
            .map(|&(i, x, y, r)| (x, y, r, (s.obstacles[i].radius + inflate) * sc))
            .collect()
    };
    let (still, moving) = (body(false), body(true));
    out.circles(
        &[
            (&still, Some(theme::OBSTACLE_FILL)),
            (&moving, Some(theme::OBSTACLE_MOVING_FILL)),
        ],
        Some(&Stroke::solid(theme::OBSTACLE_STROKE, 1.5)),
        rings.then_some(&ring_stroke),
    );
    let (mut shafts, mut heads) = (Path::new(), Path::new());
    for &(i, x, y, _) in &vis {
        let o = &s.obstacles[i];
        if o.speed > 0.0 {
            let a = o.center_at(t + ARROW_SECONDS);
            let (tx, ty) = v.to_px(a.x, a.y);
            arrow_into(&mut shafts, &mut heads, x, y, tx, ty, 8.0);
        }
    }
    out.stroke(&shafts, &Stroke::solid(theme::VELOCITY, 2.0));
    out.fill(&heads, theme::VELOCITY);
    // Numbers: inside a large obstacle; beside a small one when the
    // explanation names it, it is selected, or the digit keys select it
    // (0–9), as long as the label finds a free place.
    let st = TextStyle::new(10.0, theme::OBSTACLE_LABEL).align(Align::Center);
    for &(i, x, y, r) in &vis {
        if r < SMALL_PX {
            continue;
        }
        let o = &s.obstacles[i];
        let up = if o.speed > 0.0 && libm::sin(o.heading) < 0.0 {
            -1.0
        } else {
            1.0
        };
        let (nx, ny) = if o.speed > 0.0 {
            (x - 6.0, y + 6.0 * up)
        } else {
            (x, y)
        };
        out.text(&i.to_string(), nx, ny, &st);
        placer.reserve(nx - 7.0, ny - 7.0, nx + 7.0, ny + 7.0);
    }
    let mut named: Vec<usize> = plan
        .map(|p| {
            p.blocked
                .iter()
                .map(|b| b.obstacle)
                .chain(p.unseen.iter().map(|u| u.obstacle))
                .collect()
        })
        .unwrap_or_default();
    if let Some(Selection::Obstacle(i)) = input.selection {
        named.push(i);
    }
    for &(i, x, y, r) in &vis {
        // The digit keys select obstacles 0–9, so those are always numbered;
        // others when the explanation names them or they are selected.
        let keyed = i < 10;
        if r >= SMALL_PX || !(keyed || named.contains(&i)) {
            continue;
        }
        let text = format!("#{i}");
        let st = TextStyle::new(10.0, theme::OBSTACLE_LABEL).bold().halo(3.0);
        let (ax, ay) = (x + r * FRAC_1_SQRT_2 + 3.0, y - r * FRAC_1_SQRT_2 - 6.0);
        let wd = st.width(&text);
        let (lx, ly) = placer.place_text(&text, ax, ay, wd, 14.0, Align::Left);
        out.text(&text, lx, ly, &st);
    }
    if let Some(plan) = plan {
        for u in &plan.unseen {
            let o = &s.obstacles[u.obstacle];
            let c = o.center_at(t);
            let (x, y) = v.to_px(c.x, c.y);
            let r = (o.radius * sc).max(2.0);
            let mut p = Path::new();
            p.circle(x, y, r + 4.0);
            out.stroke(&p, &Stroke::solid(theme::UNSEEN, 2.0).dashed(&[3.0, 3.0]));
            label(
                out,
                placer,
                "not seen by the planner",
                x + r + 6.0,
                y + r + 12.0,
                theme::UNSEEN,
                Align::Left,
                false,
            );
        }
    }
}

fn draw_start(out: &mut dyn Surface, placer: &mut Placer, s: &Scenario, v: &View) {
    let (x, y) = v.to_px(s.start.x, s.start.y);
    let r = (s.robot.radius * v.scale).max(5.0);
    let mut p = Path::new();
    p.circle(x, y, r);
    out.stroke(&p, &Stroke::solid(theme::START, 1.5).dashed(&[3.0, 2.0]));
    let (hx, hy) = heading_handle(s, v);
    arrow(out, x, y, hx, hy, theme::START, 1.5, 7.0);
    let mut p = Path::new();
    p.circle(hx, hy, HANDLE_PX - 1.0);
    out.fill(&p, theme::WHITE);
    out.stroke(&p, &Stroke::solid(theme::START, 2.0));
    label(
        out,
        placer,
        "start",
        x + r + 4.0,
        y + r + 12.0,
        theme::START,
        Align::Left,
        false,
    );
}

/// Trails are stroked with their controller's dash; where two trails
/// coincide (sign and saturation often do) the one below is wider, so
/// each stays visible around the one above it.
fn draw_trails(out: &mut dyn Surface, input: &SceneInput<'_>) {
    let v = &input.view;
    let w = input.world;
    let t = w.time();
    let n = w.robots().len().min(input.tracks.len());
    let styles = controller_styles(&w.scenario().controllers);
    for i in (0..n).rev() {
        let tr = &input.tracks[i];
        let len = tr.rows_before(t + 1e-9 * w.scenario().dt).min(tr.len());
        if len == 0 {
            continue;
        }
        let mut p = Path::new();
        let (mut px, mut py) = v.to_px(tr.x[0], tr.y[0]);
        p.move_to(px, py);
        for k in 1..len {
            let (sx, sy) = v.to_px(tr.x[k], tr.y[k]);
            // Points under a pixel apart add nothing (long runs, far zoom).
            if (sx - px).abs() + (sy - py).abs() < 0.7 {
                continue;
            }
            p.line_to(sx, sy);
            px = sx;
            py = sy;
        }
        let pose = w.robots()[i].pose;
        let (ex, ey) = v.to_px(pose.x, pose.y);
        p.line_to(ex, ey);
        let st = styles[i];
        let width = 2.0 + 1.5 * i as f64;
        out.stroke(
            &p,
            &Stroke::solid(st.color.alpha(0.85), width)
                .dashed(st.dash)
                .rounded(),
        );
    }
}

fn draw_robots(out: &mut dyn Surface, input: &SceneInput<'_>) {
    let v = &input.view;
    let w = input.world;
    let s = w.scenario();
    let n = w.robots().len();
    let styles = controller_styles(&s.controllers);
    // The explained robot last, so it is on top where robots overlap.
    let order = (0..n)
        .filter(|&i| i != input.explain)
        .chain((input.explain < n).then_some(input.explain));
    for i in order {
        let r = &w.robots()[i];
        let (sx, sy) = v.to_px(r.pose.x, r.pose.y);
        let rad = (s.robot.radius * v.scale).max(5.0);
        let color = styles[i].color;
        let mut p = Path::new();
        p.circle(sx, sy, rad);
        out.fill(&p, color);
        let explained = i == input.explain;
        out.stroke(
            &p,
            &Stroke::solid(
                if explained { theme::INK } else { theme::WHITE },
                if explained { 2.0 } else { 1.5 },
            ),
        );
        let a = r.pose.heading;
        let (c, sn) = (libm::cos(a), libm::sin(a));
        let mut p = Path::new();
        p.move_to(sx, sy)
            .line_to(sx + c * rad * 1.7, sy - sn * rad * 1.7);
        out.stroke(&p, &Stroke::solid(color, 2.5));
        let mut p = Path::new();
        p.move_to(sx, sy)
            .line_to(sx + c * rad * 0.9, sy - sn * rad * 0.9);
        out.stroke(&p, &Stroke::solid(theme::WHITE, 1.5));
        if r.status == Status::Arrived {
            let mut p = Path::new();
            p.circle(sx, sy, rad + 3.5);
            out.stroke(&p, &Stroke::solid(color, 1.5));
        }
    }
}

fn draw_plan(
    out: &mut dyn Surface,
    placer: &mut Placer,
    input: &SceneInput<'_>,
    plan: &fuzzynav::Plan,
) {
    let v = &input.view;
    let w = input.world;
    let s = w.scenario();
    let Some(robot) = w.robots().get(input.explain) else {
        return;
    };
    let style = controller_styles(&s.controllers)[input.explain];
    let alpha = robot.pose.heading;
    let sc = v.scale;
    let (sx, sy) = v.to_px(robot.pose.x, robot.pose.y);
    let big_r = plan.disc_radius;
    let reach = (2.0 * big_r * sc * 1.08).max(70.0);
    let (dcx, dcy) = v.to_px(plan.disc_center.x, plan.disc_center.y);
    let mut p = Path::new();
    p.circle(dcx, dcy, big_r * sc);
    out.fill(&p, theme::DISC_FILL);
    out.stroke(&p, &Stroke::solid(theme::DISC, 1.5).dashed(&[6.0, 4.0]));
    label(
        out,
        placer,
        "C",
        dcx + big_r * sc * 0.72 + 4.0,
        dcy - big_r * sc * 0.72 - 4.0,
        theme::DISC_INK,
        Align::Left,
        false,
    );
    ray(
        out,
        sx,
        sy,
        alpha,
        reach,
        &Stroke::solid(theme::HEADING, 1.0).dashed(&[2.0, 3.0]),
    );
    for b in &plan.blocked {
        wedge(
            out,
            sx,
            sy,
            alpha + b.lo,
            alpha + b.hi,
            reach,
            theme::BLOCKED_FILL,
        );
    }
    if let (Some(index), Some(phi)) = (plan.index, plan.phi) {
        let a0 = plan.theta[index - 1];
        wedge(
            out,
            sx,
            sy,
            alpha + a0.min(phi),
            alpha + a0.max(phi),
            reach,
            theme::GAP_FILL,
        );
        ray(
            out,
            sx,
            sy,
            alpha + phi,
            reach,
            &Stroke::solid(theme::GAP, 2.0).dashed(&[5.0, 3.0]),
        );
        let (lx, ly) = polar(sx, sy, alpha + phi, reach + 34.0);
        label(
            out,
            placer,
            "φ",
            lx,
            ly,
            theme::GAP_INK,
            Align::Center,
            false,
        );
    }
    for (k, &th) in plan.theta.iter().enumerate() {
        let chosen = plan.index == Some(k + 1);
        ray(
            out,
            sx,
            sy,
            alpha + th,
            reach,
            &Stroke::solid(theme::EDGE, if chosen { 2.5 } else { 1.2 }),
        );
        let (lx, ly) = polar(sx, sy, alpha + th, reach + if chosen { 22.0 } else { 12.0 });
        label(
            out,
            placer,
            &format!("θ{}", k + 1),
            lx,
            ly,
            theme::EDGE_INK,
            Align::Center,
            false,
        );
    }
    for pt in &plan.points {
        let (qx, qy) = v.to_px(pt.x, pt.y);
        let mut p = Path::new();
        let tangent = pt.kind == PointKind::Tangent;
        if tangent {
            p.rect(qx - 3.5, qy - 3.5, 7.0, 7.0);
        } else {
            p.circle(qx, qy, 3.5);
        }
        out.fill(&p, if tangent { theme::TANGENT } else { theme::EDGE });
        out.stroke(&p, &Stroke::solid(theme::WHITE, 1.2));
    }
    let (gx, gy) = polar(sx, sy, plan.gamma, reach * 1.15);
    arrow(out, sx, sy, gx, gy, theme::GAMMA, 2.5, 10.0);
    let (lx, ly) = polar(sx, sy, plan.gamma, reach * 1.15 + 12.0);
    label(out, placer, "γ", lx, ly, theme::GAMMA, Align::Center, false);
    // The case badge, kept off the scale bar and the other labels.
    let text = if plan.case == 0 {
        "case 0 · aim at goal".to_string()
    } else {
        format!("case {}", plan.case)
    };
    let st = TextStyle::new(11.0, theme::INK).bold();
    let bw = st.width(&text) + 10.0;
    let (bx, by) = placer.place_text(
        &text,
        sx - 14.0,
        sy + (s.robot.radius * sc).max(5.0) + 16.0,
        bw,
        18.0,
        Align::Left,
    );
    let mut p = Path::new();
    p.round_rect(bx, by - 9.0, bw, 18.0, 4.0);
    out.fill(&p, theme::WHITE);
    out.stroke(&p, &Stroke::solid(style.color, 1.5));
    out.text(&text, bx + 5.0, by, &st);
}

fn draw_selection(
    out: &mut dyn Surface,
    placer: &mut Placer,
    input: &SceneInput<'_>,
    sel: Selection,
) {
    let v = &input.view;
    let s = input.world.scenario();
    let t = input.world.time();
    let sc = v.scale;
    let ring = |out: &mut dyn Surface, x: f64, y: f64, r: f64| {
        let mut p = Path::new();
        p.circle(x, y, r);
        out.stroke(&p, &Stroke::solid(theme::SELECT, 2.0));
    };
    match sel {
        Selection::Obstacle(i) => {
            let Some(o) = s.obstacles.get(i) else { return };
            let c = o.center_at(t);
            let (x, y) = v.to_px(c.x, c.y);
            ring(out, x, y, (o.radius * sc).max(2.0) + 2.0);
            let Some([rh, vh]) = obstacle_handles(s, i, t, sc) else {
                return;
            };
            let (rx, ry) = v.to_px(rh.0, rh.1);
            let mut p = Path::new();
            p.rect(
                rx - HANDLE_PX + 1.0,
                ry - HANDLE_PX + 1.0,
                2.0 * HANDLE_PX - 2.0,
                2.0 * HANDLE_PX - 2.0,
            );
            out.fill(&p, theme::WHITE);
            out.stroke(&p, &Stroke::solid(theme::SELECT, 2.0));
            let (vx, vy) = v.to_px(vh.0, vh.1);
            if o.speed == 0.0 {
                let k = o.radius * sc * FRAC_1_SQRT_2;
                arrow(out, x + k, y + k, vx, vy, theme::VELOCITY, 1.0, 5.0);
            }
            let mut p = Path::new();
            p.circle(vx, vy, HANDLE_PX - 1.0);
            out.fill(&p, theme::WHITE);
            out.stroke(&p, &Stroke::solid(theme::VELOCITY, 2.0));
            if o.speed > 0.0 {
                let text = format!("{} s ahead", ARROW_SECONDS);
                label(
                    out,
                    placer,
                    &text,
                    vx + 9.0,
                    vy - 9.0,
                    theme::VELOCITY,
                    Align::Left,
                    false,
                );
            } else {
                label(
                    out,
                    placer,
                    "drag to set velocity",
                    vx + 9.0,
                    vy + 4.0,
                    theme::VELOCITY,
                    Align::Left,
                    false,
                );
            }
        }
        Selection::Start => {
            let (x, y) = v.to_px(s.start.x, s.start.y);
            let r = (s.robot.radius * sc).max(5.0);
            ring(out, x, y, r + 4.0);
            let deg = s.start.heading * 180.0 / PI;
            label(
                out,
                placer,
                &format!("{}°", layout::fixed(deg, 1)),
                x - 10.0,
                y - r - 8.0,
                theme::SELECT,
                Align::Right,
                false,
            );
        }
        Selection::Goal => {
            let (x, y) = v.to_px(s.goal.x, s.goal.y);
            ring(out, x, y, (s.goal_tolerance * sc).max(4.0) + 4.0);
        }
    }
}
