//! The page's scene canvas and time plots, drawn by the renderer
//! (crates/fuzzynav-draw) through web-sys's `CanvasRenderingContext2d`, and
//! the scene's glyph geometry (handles, hit test), so the page keeps no
//! drawing code and no copy of the geometry: JavaScript keeps the view, the
//! layers and the events.
//!
//! A view crosses as five numbers (canvas width and height in CSS pixels,
//! the world point at its middle, pixels per metre); the caller has set the
//! context's device-pixel transform.

use crate::{js_error, to_js, Sim};
use fuzzynav_draw::canvas::CanvasSurface;
use fuzzynav_draw::plot::{self, PlotInput, PlotKind};
use fuzzynav_draw::scene::{self, Hit, SceneInput, Selection, View};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::CanvasRenderingContext2d;

fn view(width: f64, height: f64, cx: f64, cy: f64, scale: f64) -> View {
    View {
        cx,
        cy,
        scale,
        width,
        height,
    }
}

/// The selection as the page spells it: `start`, `goal`, `obstacle` (with
/// its index) or anything else for none.
fn selection(kind: &str, index: usize) -> Option<Selection> {
    match kind {
        "start" => Some(Selection::Start),
        "goal" => Some(Selection::Goal),
        "obstacle" => Some(Selection::Obstacle(index)),
        _ => None,
    }
}

/// A box the scene's labels were placed in, or kept off (empty `text`: a
/// robot, the scale bar), in CSS pixels of the canvas.
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "SceneLabel"))]
pub(crate) struct LabelBox<'a> {
    text: &'a str,
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

fn plot_kind(kind: &str) -> Result<PlotKind, JsError> {
    PlotKind::from_name(kind).ok_or_else(|| {
        js_error(format!(
            "plot kind must be omega, x, y or e, got \"{kind}\""
        ))
    })
}

#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "SceneHit"))]
pub(crate) struct HitOut {
    kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    index: Option<usize>,
}

/// A robot's colour and dash as the renderer draws it.
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "RobotStyle"))]
pub(crate) struct StyleOut {
    color: String,
    dash: &'static [f64],
}

impl Sim {
    /// A time plot's input over the recorded run up to `t_end`, y from `y0`
    /// to `y1`, without a cursor or title (the page draws the cursor apart).
    #[allow(clippy::too_many_arguments)]
    fn plot_input(
        &self,
        kind: PlotKind,
        width: f64,
        height: f64,
        t_axis: f64,
        y0: f64,
        y1: f64,
        t_end: f64,
    ) -> PlotInput<'_> {
        PlotInput {
            scenario: self.rec.head().scenario(),
            tracks: self.rec.tracks(),
            kind,
            width,
            height,
            t_axis,
            t_end,
            cursor: None,
            range: Some((y0, y1)),
            title: None,
        }
    }
}

#[wasm_bindgen]
impl Sim {
    /// The renderer's colour (CSS) and dash pattern of every robot, in the
    /// document's `controllers` order, so the page's legends match the
    /// canvas for named controllers too (spec §12): `[{color, dash}]`.
    #[wasm_bindgen(js_name = robotStyles, unchecked_return_type = "RobotStyle[]")]
    pub fn robot_styles(&self) -> Result<JsValue, JsError> {
        let styles: Vec<StyleOut> =
            fuzzynav_draw::theme::controller_styles(&self.world.scenario().controllers)
                .into_iter()
                .map(|st| StyleOut {
                    color: st.color.css(),
                    dash: st.dash,
                })
                .collect();
        to_js(&styles)
    }

    /// Draws the scene's background and grid (what changes only with the
    /// view; the page caches it in a layer).
    #[wasm_bindgen(js_name = drawSceneBackground)]
    pub fn draw_scene_background(
        &self,
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        cx: f64,
        cy: f64,
        scale: f64,
    ) {
        let mut out = CanvasSurface::new(ctx);
        scene::draw_background(&mut out, &view(width, height, cx, cy, scale));
    }

    /// Draws the step shown over the background: goal, obstacles, start,
    /// trails, the planner's explanation for robot `explain` (when
    /// `overlay`), robots, the selection and its handles, the axis titles
    /// and the scale bar. Keeps the boxes its labels were placed in for
    /// [`Sim::scene_labels`]. `dpr` is the context's device-pixel scale
    /// (its transform); with it, many obstacles are stamped from cached
    /// images (0 or NaN: drawn as paths).
    #[wasm_bindgen(js_name = drawScene)]
    #[allow(clippy::too_many_arguments)]
    pub fn draw_scene(
        &mut self,
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        cx: f64,
        cy: f64,
        scale: f64,
        inflated: bool,
        overlay: bool,
        explain: usize,
        selection_kind: &str,
        selection_index: usize,
        dpr: f64,
    ) {
        let mut out = CanvasSurface::new(ctx).with_stamps(dpr, &mut self.stamps);
        self.labels = scene::draw_foreground(
            &mut out,
            &SceneInput {
                world: &self.world,
                tracks: self.rec.tracks(),
                view: view(width, height, cx, cy, scale),
                show_inflated: inflated,
                show_overlay: overlay,
                explain,
                selection: selection(selection_kind, selection_index),
                title: None,
            },
        );
    }

    /// The boxes the last `drawScene` placed its labels in, and those they
    /// kept off (empty text), in CSS pixels: `[{text, x0, y0, x1, y1}]`. For
    /// the page's tests, which check that no two labels overlap.
    #[wasm_bindgen(js_name = sceneLabels, unchecked_return_type = "SceneLabel[]")]
    pub fn scene_labels(&self) -> Result<JsValue, JsError> {
        let boxes: Vec<LabelBox> = self
            .labels
            .iter()
            .map(|(text, [x0, y0, x1, y1])| LabelBox {
                text,
                x0: *x0,
                y0: *y0,
                x1: *x1,
                y1: *y1,
            })
            .collect();
        to_js(&boxes)
    }

    /// What is under canvas point (sx, sy) of the step shown: `{kind}` with
    /// kind `heading`, `goal` or `start`, or `{kind, index}` with kind
    /// `radius`, `velocity` or `obstacle`; `null` for nothing.
    #[wasm_bindgen(js_name = sceneHit)]
    #[allow(clippy::too_many_arguments)]
    #[wasm_bindgen(unchecked_return_type = "SceneHit | null")]
    pub fn scene_hit(
        &self,
        width: f64,
        height: f64,
        cx: f64,
        cy: f64,
        scale: f64,
        selection_kind: &str,
        selection_index: usize,
        sx: f64,
        sy: f64,
        touch: bool,
    ) -> Result<JsValue, JsError> {
        let v = view(width, height, cx, cy, scale);
        let sel = selection(selection_kind, selection_index);
        let h = scene::hit(
            self.world.scenario(),
            &v,
            self.world.time(),
            sel,
            sx,
            sy,
            touch,
        );
        let out = match h {
            None => return Ok(JsValue::NULL),
            Some(Hit::Heading) => HitOut {
                kind: "heading",
                index: None,
            },
            Some(Hit::Goal) => HitOut {
                kind: "goal",
                index: None,
            },
            Some(Hit::Start) => HitOut {
                kind: "start",
                index: None,
            },
            Some(Hit::Radius(i)) => HitOut {
                kind: "radius",
                index: Some(i),
            },
            Some(Hit::Velocity(i)) => HitOut {
                kind: "velocity",
                index: Some(i),
            },
            Some(Hit::Obstacle(i)) => HitOut {
                kind: "obstacle",
                index: Some(i),
            },
        };
        to_js(&out)
    }

    /// The start's heading handle, canvas pixels `[x, y]`.
    #[wasm_bindgen(js_name = headingHandle)]
    pub fn heading_handle(
        &self,
        width: f64,
        height: f64,
        cx: f64,
        cy: f64,
        scale: f64,
    ) -> Vec<f64> {
        let (x, y) =
            scene::heading_handle(self.world.scenario(), &view(width, height, cx, cy, scale));
        vec![x, y]
    }

    /// Obstacle i's handles at the step shown, world coordinates
    /// `[radius x, radius y, velocity x, velocity y]` (empty for no such
    /// obstacle); `scale` places a static obstacle's velocity handle a fixed
    /// number of pixels off its rim.
    #[wasm_bindgen(js_name = obstacleHandles)]
    pub fn obstacle_handles(&self, i: usize, scale: f64) -> Vec<f64> {
        scene::obstacle_handles(self.world.scenario(), i, self.world.time(), scale)
            .map(|[r, v]| vec![r.0, r.1, v.0, v.1])
            .unwrap_or_default()
    }

    /// The y range `[lo, hi]` plot `kind` needs for the recorded run up to
    /// `t_end`.
    #[wasm_bindgen(js_name = plotRange)]
    pub fn plot_range(&self, kind: &str, t_end: f64) -> Result<Vec<f64>, JsError> {
        let (lo, hi) = plot::y_range(
            plot_kind(kind)?,
            self.rec.head().scenario(),
            self.rec.tracks(),
            t_end,
        );
        Ok(vec![lo, hi])
    }

    /// Draws a time plot's cursor at `t` (its axes as [`Sim::draw_plot`]'s),
    /// over a copy of the plot drawn without one.
    #[wasm_bindgen(js_name = drawPlotCursor)]
    pub fn draw_plot_cursor(
        &self,
        ctx: CanvasRenderingContext2d,
        width: f64,
        height: f64,
        t_axis: f64,
        t: f64,
    ) {
        let f = plot::Frame {
            m: plot::MARGINS,
            w: width,
            h: height,
            t_axis: if t_axis > 0.0 { t_axis } else { 1.0 },
            y0: 0.0,
            y1: 1.0,
        };
        plot::draw_cursor(&mut CanvasSurface::new(ctx), &f, t);
    }

    /// Draws again the strip of time plot `kind` between pixel columns
    /// `x0` and `x1`, as [`Sim::draw_plot`] with the same size and axes
    /// draws it there: a playing run redraws only the columns its new rows
    /// reach, instead of the whole run.
    #[wasm_bindgen(js_name = drawPlotStrip)]
    #[allow(clippy::too_many_arguments)]
    pub fn draw_plot_strip(
        &self,
        ctx: CanvasRenderingContext2d,
        kind: &str,
        width: f64,
        height: f64,
        t_axis: f64,
        y0: f64,
        y1: f64,
        t_end: f64,
        x0: f64,
        x1: f64,
    ) -> Result<(), JsError> {
        let input = self.plot_input(plot_kind(kind)?, width, height, t_axis, y0, y1, t_end);
        plot::draw_plot_strip(&mut CanvasSurface::new(ctx), &input, x0, x1);
        Ok(())
    }

    /// Draws time plot `kind` (`omega`, `x`, `y`, `e`) of the recorded run
    /// up to `t_end`, on a time axis from 0 to `t_axis`, y from `y0` to `y1`,
    /// with the cursor at `cursor` (NaN: none).
    #[wasm_bindgen(js_name = drawPlot)]
    #[allow(clippy::too_many_arguments)]
    pub fn draw_plot(
        &self,
        ctx: CanvasRenderingContext2d,
        kind: &str,
        width: f64,
        height: f64,
        t_axis: f64,
        y0: f64,
        y1: f64,
        t_end: f64,
        cursor: f64,
    ) -> Result<(), JsError> {
        let mut input = self.plot_input(plot_kind(kind)?, width, height, t_axis, y0, y1, t_end);
        input.cursor = cursor.is_finite().then_some(cursor);
        plot::draw_plot(&mut CanvasSurface::new(ctx), &input);
        Ok(())
    }
}
