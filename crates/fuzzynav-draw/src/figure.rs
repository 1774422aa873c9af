//! Figures (spec §15): a scenario, a kind, a size and a time in; SVG text
//! out. The command line (`fuzzynav figure`) and the page
//! (`playground.figureSvg`) both call [`figure_svg`], so they give the same
//! bytes for the same document, kind, size and time.

use crate::layout;
use crate::plot::{self, PlotInput, PlotKind};
use crate::scene::{self, SceneInput, View};
use crate::svg::SvgSurface;
use fuzzynav::{Recording, Scenario};

/// Smallest figure side, CSS pixels: room for the axes and a legend.
pub const MIN_SIZE: u32 = 100;
/// Largest figure side, CSS pixels (a PNG is twice that).
pub const MAX_SIZE: u32 = 4096;

/// What a figure shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FigureKind {
    /// The scene at one step.
    Scene,
    /// A time plot.
    Plot(PlotKind),
}

impl FigureKind {
    /// Every kind, as the CLI lists them.
    pub const ALL: [FigureKind; 5] = [
        FigureKind::Scene,
        FigureKind::Plot(PlotKind::Omega),
        FigureKind::Plot(PlotKind::X),
        FigureKind::Plot(PlotKind::Y),
        FigureKind::Plot(PlotKind::E),
    ];

    /// `scene`, `omega`, `x`, `y` or `e`.
    pub fn name(self) -> &'static str {
        match self {
            FigureKind::Scene => "scene",
            FigureKind::Plot(k) => k.name(),
        }
    }

    /// The kind of a name, or an error naming the choices.
    pub fn parse(name: &str) -> Result<FigureKind, String> {
        FigureKind::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| format!("kind must be one of scene, omega, x, y, e, got \"{name}\""))
    }

    /// The default size of this kind, CSS pixels.
    pub fn default_size(self) -> (u32, u32) {
        match self {
            FigureKind::Scene => (720, 540),
            FigureKind::Plot(_) => (720, 260),
        }
    }
}

/// A figure's size and time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FigureOptions {
    /// Width, CSS pixels.
    pub width: u32,
    /// Height, CSS pixels.
    pub height: u32,
    /// The plots show the run up to t, the scene step round(t/dt); `None`:
    /// the end of the run.
    pub t: Option<f64>,
}

/// Checks a figure's options against the scenario; the error names the
/// field (`width`, `height`, `t`) as the callers spell it.
pub fn check(s: &Scenario, o: &FigureOptions) -> Result<(), String> {
    for (name, v) in [("width", o.width), ("height", o.height)] {
        if !(MIN_SIZE..=MAX_SIZE).contains(&v) {
            return Err(format!(
                "{name} must be a whole number of pixels from {MIN_SIZE} to {MAX_SIZE}, got {v}"
            ));
        }
    }
    if let Some(t) = o.t {
        if !t.is_finite() || t < 0.0 || t > s.t_max {
            return Err(format!(
                "t must be from 0 to the scenario's t_max ({} s), got {}",
                layout::fmt(s.t_max, 6).replace('−', "-"),
                t
            ));
        }
    }
    Ok(())
}

/// The run a figure is drawn from: the document simulated from t = 0 to
/// step round(t/dt), or to its end.
pub fn simulate(s: &Scenario, t: Option<f64>) -> Result<Recording, String> {
    let mut rec = Recording::new(s.clone()).map_err(|e| e.to_string())?;
    let target = match t {
        Some(t) => (libm::round(t / s.dt) as usize).min(s.steps()),
        None => usize::MAX,
    };
    while rec.k() < target {
        let before = rec.k();
        rec.step();
        if rec.k() == before {
            break;
        }
    }
    Ok(rec)
}

/// The figure's title: the scenario's name and what is shown.
pub fn title(s: &Scenario, kind: FigureKind, t: f64) -> String {
    let name = if s.name.trim().is_empty() {
        "scenario"
    } else {
        s.name.trim()
    };
    match kind {
        FigureKind::Scene => format!("{name} · scene at t = {} s", layout::fixed(t, 2)),
        FigureKind::Plot(k) => format!("{name} · {}", k.label()),
    }
}

/// Draws a figure of a recorded run (its head is the step shown) on any
/// surface.
pub fn draw_figure(
    out: &mut dyn crate::Surface,
    rec: &Recording,
    kind: FigureKind,
    w: f64,
    h: f64,
) {
    let world = rec.head();
    let s = world.scenario();
    let t = world.time();
    let title = title(s, kind, t);
    match kind {
        FigureKind::Scene => {
            let mut pts: Vec<(f64, f64)> = Vec::new();
            for tr in rec.tracks() {
                pts.extend(tr.x.iter().zip(&tr.y).map(|(&x, &y)| (x, y)));
            }
            pts.extend(world.robots().iter().map(|r| (r.pose.x, r.pose.y)));
            let (lw, lh) = layout::legend_size(&scene::legend_entries(s, true));
            let tw = crate::TextStyle::new(13.0, crate::theme::INK)
                .bold()
                .width(&title);
            let view = View::fit(s, &pts, w, h, scene::legend_top(w, lw, tw) + lh + 6.0);
            scene::draw_scene(
                out,
                &SceneInput {
                    world,
                    tracks: rec.tracks(),
                    view,
                    show_inflated: true,
                    show_overlay: true,
                    explain: 0,
                    selection: None,
                    title: Some(title),
                },
            );
        }
        FigureKind::Plot(k) => plot::draw_plot(
            out,
            &PlotInput {
                scenario: s,
                tracks: rec.tracks(),
                kind: k,
                width: w,
                height: h,
                t_axis: t,
                t_end: t,
                cursor: None,
                range: None,
                title: Some(title),
            },
        ),
    }
}

/// The figure as an SVG document.
pub fn figure_svg(s: &Scenario, kind: FigureKind, o: &FigureOptions) -> Result<String, String> {
    s.validate().map_err(|e| e.to_string())?;
    check(s, o)?;
    let rec = simulate(s, o.t)?;
    let (w, h) = (f64::from(o.width), f64::from(o.height));
    let mut svg = SvgSurface::new(w, h);
    draw_figure(&mut svg, &rec, kind, w, h);
    Ok(svg.finish())
}
