//! The functions on a scenario document the page calls without a running
//! world: the presets, validation, the warnings, the validator's limits,
//! the control curves, memberships and rule viewer of its fuzzy controller,
//! one plan, the trace CSV and the run's metrics.

#[cfg(not(feature = "first-frame-only"))]
use crate::scenario_from_js;
use crate::{js_error, to_js};
use fuzzynav::controller::Controller;
use fuzzynav::scenario::{self, Scenario};
#[cfg(not(feature = "first-frame-only"))]
use fuzzynav::world::World;
use fuzzynav::{ControllerKind, DVec2};
use serde::Serialize;
use std::collections::BTreeMap;
use wasm_bindgen::prelude::*;

/// A preset's name and description, as `presets()` lists them.
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "PresetInfo"))]
pub(crate) struct PresetInfo {
    name: &'static str,
    description: &'static str,
}

/// The preset names and descriptions, as `[{name, description}]`: those
/// this module can run (`fuzzynav presets`' list in the whole module, whose
/// core has the general engine; without `mamdani` and the other presets
/// with a general controller in the lean one).
#[wasm_bindgen(unchecked_return_type = "PresetInfo[]")]
pub fn presets() -> Result<JsValue, JsError> {
    let list: Vec<PresetInfo> = scenario::all_presets()
        .map(|(name, description)| PresetInfo { name, description })
        .collect();
    to_js(&list)
}

/// The full scenario document of a preset; an `Error` for an unknown name.
#[wasm_bindgen(unchecked_return_type = "Scenario")]
pub fn preset(name: &str) -> Result<JsValue, JsError> {
    match scenario::preset(name) {
        Some(s) => to_js(&s),
        None => Err(js_error(format!("unknown preset \"{name}\""))),
    }
}

/// Validates a JS scenario object and returns it normalised (defaults filled in).
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(unchecked_return_type = "Scenario")]
pub fn validate(
    #[wasm_bindgen(unchecked_param_type = "unknown")] doc: JsValue,
) -> Result<JsValue, JsError> {
    to_js(&scenario_from_js(doc)?)
}

/// Parses and validates scenario JSON text (import, URL hash, localStorage).
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = parseScenario, unchecked_return_type = "Scenario")]
pub fn parse_scenario(text: &str) -> Result<JsValue, JsError> {
    to_js(&Scenario::from_json(text).map_err(js_error)?)
}

/// Pretty JSON of a scenario in the CLI's schema, after validation.
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = scenarioToJson)]
pub fn scenario_to_json(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
) -> Result<String, JsError> {
    Ok(scenario_from_js(doc)?.to_json_pretty())
}

/// Warnings for a valid but suspicious scenario (e.g. a goal inside an
/// obstacle). For the loaded scenario, `Sim.warnings` does not parse again.
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(unchecked_return_type = "string[]")]
pub fn warnings(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
) -> Result<JsValue, JsError> {
    to_js(&scenario_from_js(doc)?.warnings())
}

/// The control curves e → ω of every controller kind, as `controllers()`
/// lists them: `{e: [...], fuzzy: [...], sign: [...], saturation: [...]}`,
/// one column per kind under its name.
///
/// Its TypeScript type is written here, not derived: ts-rs declares a map
/// keyed by an enum with every key optional, and this one has every kind.
#[derive(Serialize)]
#[cfg_attr(
    feature = "ts",
    derive(ts_rs::TS),
    ts(
        type = r#"{ e: Array<number> } & Record<import("./ControllerKind.js").ControllerKind, Array<number>>"#
    )
)]
pub(crate) struct Curves {
    /// The abscissae, radians.
    e: Vec<f64>,
    /// ω of each kind at each `e`, rad/s. A map ordered by the kinds' own
    /// order (`ControllerKind::ALL`'s, which `Ord` follows), so a kind added
    /// to the core gets its column with no edit here.
    #[serde(flatten)]
    columns: BTreeMap<ControllerKind, Vec<f64>>,
}

/// The control curves e → ω of every controller kind for a scenario's
/// parameters: `{e: [...], fuzzy: [...], sign: [...], saturation: [...]}`
/// (one column per kind of `controllers()`), `samples` points evenly spaced
/// from `from` to `to` inclusive (the core's one grid, `scenario::grid`,
/// which the CLI's `surface` samples too).
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(unchecked_return_type = "Curves")]
pub fn curves(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    from: f64,
    to: f64,
    samples: u32,
) -> Result<JsValue, JsError> {
    curves_of(&scenario_from_js(doc)?, from, to, samples)
}

pub(crate) fn curves_of(
    s: &Scenario,
    from: f64,
    to: f64,
    samples: u32,
) -> Result<JsValue, JsError> {
    let e = plot_grid(from, to, samples);
    let w = s.robot.omega_max;
    let eval = |c: Controller| e.iter().map(|&x| c.omega(x, w)).collect::<Vec<_>>();
    let columns = ControllerKind::ALL
        .iter()
        .map(|&k| (k, eval(s.controller(k))))
        .collect();
    to_js(&Curves { e, columns })
}

/// A controller kind as the page shows it: its name and the renderer's
/// colour and dash for it (the same as the scene's and the plots').
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub(crate) struct ControllerInfo {
    /// The kind's name in documents, outputs and the page.
    kind: ControllerKind,
    /// Its colour, CSS `#rrggbb`.
    color: String,
    /// Its dash pattern, CSS pixels on/off (empty: solid).
    dash: &'static [f64],
}

/// The controller kinds of the core, in its order (`ControllerKind::ALL`),
/// each with the renderer's colour and dash: `[{kind, color, dash}]`. The
/// page's kind lists, colours and control-curve legend read these, so a
/// kind added to the core needs no page edit.
#[wasm_bindgen(unchecked_return_type = "ControllerInfo[]")]
pub fn controllers() -> Result<JsValue, JsError> {
    let list: Vec<ControllerInfo> = ControllerKind::ALL
        .iter()
        .map(|&kind| ControllerInfo {
            kind,
            color: fuzzynav_draw::theme::controller_color(kind).css(),
            dash: fuzzynav_draw::theme::controller_dash(kind),
        })
        .collect();
    to_js(&list)
}

/// The abscissae of a plotted curve: the core's one grid, with at most
/// `limits::MAX_PLOT_SAMPLES` points.
fn plot_grid(from: f64, to: f64, samples: u32) -> Vec<f64> {
    let n = (samples as usize).clamp(2, scenario::limits::MAX_PLOT_SAMPLES);
    scenario::grid(from, to, n).collect()
}

/// The rule viewer at heading error `e`: each rule's activation μ_i, their
/// sum, the weighted sum, whether the fallback was used, and the resulting ω.
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(unchecked_return_type = "Explanation")]
pub fn activations(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    e: f64,
) -> Result<JsValue, JsError> {
    let s = scenario_from_js(doc)?;
    to_js(&s.fuzzy.explain(e, s.robot.omega_max))
}

/// The membership functions sampled for plotting: `{e: [...], mu: [[...], ...]}`,
/// one row of μ_i(e) per set, `samples` points from `from` to `to` inclusive
/// (`scenario::grid`)
/// (the MF editor draws these instead of evaluating Eq. 8 itself).
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(unchecked_return_type = "Memberships")]
pub fn memberships(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    from: f64,
    to: f64,
    samples: u32,
) -> Result<JsValue, JsError> {
    memberships_of(&scenario_from_js(doc)?, from, to, samples)
}

pub(crate) fn memberships_of(
    s: &Scenario,
    from: f64,
    to: f64,
    samples: u32,
) -> Result<JsValue, JsError> {
    let e = plot_grid(from, to, samples);
    let mu = (0..s.fuzzy.sets.len())
        .map(|k| e.iter().map(|&x| s.fuzzy.membership(k, x)).collect())
        .collect();
    to_js(&Memberships { e, mu })
}

/// The membership functions sampled for plotting (`memberships`).
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub(crate) struct Memberships {
    /// The abscissae, radians.
    e: Vec<f64>,
    /// μ_i(e), one row per set.
    mu: Vec<Vec<f64>>,
}

/// The validator's limits (the core's `scenario::limits`), so the page can
/// clamp its inputs to them instead of copying the numbers:
/// `{max_document_bytes, max_dt, max_t_max, max_steps, max_speed, max_omega,
/// max_disc_radius, max_obstacles, max_obstacle_speed, max_sets,
/// max_name_chars, max_coord, max_boundary, universe_tolerance,
/// controller_kinds, max_controllers, max_controller_name}` (the last three
/// are the core's controller kinds and `controller::limits`, spec §12).
#[wasm_bindgen(unchecked_return_type = "Limits")]
pub fn limits() -> Result<JsValue, JsError> {
    use scenario::limits as l;
    to_js(&Limits {
        max_document_bytes: l::MAX_DOCUMENT_BYTES,
        max_dt: l::MAX_DT,
        max_t_max: l::MAX_T_MAX,
        max_steps: l::MAX_STEPS,
        max_speed: l::MAX_SPEED,
        max_omega: l::MAX_OMEGA,
        max_disc_radius: l::MAX_DISC_RADIUS,
        max_obstacles: l::MAX_OBSTACLES,
        max_obstacle_speed: l::MAX_OBSTACLE_SPEED,
        max_sets: l::MAX_SETS,
        max_name_chars: l::MAX_NAME_CHARS,
        max_coord: l::MAX_COORD,
        max_boundary: l::MAX_BOUNDARY,
        universe_tolerance: fuzzynav::fuzzy::limits::UNIVERSE_TOLERANCE,
        controller_kinds: ControllerKind::ALL.to_vec(),
        max_controllers: fuzzynav::controller::limits::MAX_CONTROLLERS,
        max_controller_name: fuzzynav::controller::limits::MAX_CONTROLLER_NAME,
    })
}

/// The centre at t = 0 of an obstacle moving with `heading` and `speed` that
/// is at (`x`, `y`) at time `t`: what the page stores when an obstacle is
/// dragged or its velocity changed mid-run, so it stays where it was put.
/// Returns `[x0, y0]`.
#[wasm_bindgen(js_name = obstacleOrigin)]
pub fn obstacle_origin(x: f64, y: f64, heading: f64, speed: f64, t: f64) -> Vec<f64> {
    let c = fuzzynav::Obstacle::origin_at(DVec2::new(x, y), heading, speed, t);
    vec![c.x, c.y]
}

/// The planner's explanation for a pose at time `t` (what `fuzzynav plan` prints,
/// plus the blocked intervals and points).
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = planAt, unchecked_return_type = "Plan")]
pub fn plan_at(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    x: f64,
    y: f64,
    heading: f64,
    t: f64,
) -> Result<JsValue, JsError> {
    let s = scenario_from_js(doc)?;
    let plan = s.plan_at(DVec2::new(x, y), heading, t);
    to_js(&plan)
}

/// Runs a scenario to the end and returns the whole trace as CSV, exactly as
/// `fuzzynav run --trace` writes it (used to check native and wasm agree).
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = traceCsv)]
pub fn trace_csv(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
) -> Result<String, JsError> {
    fuzzynav::world::trace_csv(&scenario_from_js(doc)?).map_err(js_error)
}

/// Runs a scenario to the end and returns the metrics, as the CLI's `robots`.
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = runMetrics, unchecked_return_type = "Metrics[]")]
pub fn run_metrics(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
) -> Result<JsValue, JsError> {
    let mut w = World::new(scenario_from_js(doc)?).map_err(js_error)?;
    to_js(&w.run())
}

/// The validator's limits (`limits()`).
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub(crate) struct Limits {
    max_document_bytes: usize,
    max_dt: f64,
    max_t_max: f64,
    max_steps: f64,
    max_speed: f64,
    max_omega: f64,
    max_disc_radius: f64,
    max_obstacles: usize,
    max_obstacle_speed: f64,
    max_sets: usize,
    max_name_chars: usize,
    max_coord: f64,
    max_boundary: f64,
    universe_tolerance: f64,
    /// The controller kinds a document's `controllers` may name, in the
    /// core's order (`ControllerKind::ALL`): the page's Add menu lists
    /// these, so a new kind in the core needs no page edit to be added.
    controller_kinds: Vec<ControllerKind>,
    max_controllers: usize,
    max_controller_name: usize,
}
