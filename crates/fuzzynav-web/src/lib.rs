//! # fuzzynav-web — the page's step API
//!
//! A thin wasm-bindgen façade over the [`fuzzynav`] core. It owns no physics:
//! every number the page shows comes from the core through here. Its rules:
//!
//! - JS values cross the boundary with serde-wasm-bindgen, as plain objects in
//!   the shapes of the scenario document (spec §6) and the CLI's JSON.
//! - Every document, whatever its source (import, URL hash, localStorage,
//!   `playground.setScenario`, a live edit), goes through the core's one
//!   validator; a failure becomes a JS `Error` whose message names the field
//!   path and the bad value, through [`js_error`].
//! - Nothing panics across the boundary; should a bug panic anyway, the hook
//!   installed at start logs it to the console so the page can show a banner.

#[cfg(not(feature = "first-frame-only"))]
use fuzzynav::scenario::{Scenario, ScenarioError};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Batch mode: `runEpisodes` / `summarize` for the page's worker pool.
/// Not needed by the first frame, so only in the whole module (feature `lazy`).
#[cfg(feature = "lazy")]
pub mod batch;
/// The timeline (spec §11): seek, the step shown, the one history.
pub mod timeline;

/// The fuzzy editor's set geometry: handles, drags, shape changes.
pub mod fuzzy;

/// The scene canvas and the time plots through the renderer (spec §15),
/// and the scene's handles and hit test.
pub mod draw;

/// The tuner: `Tuner` (ask/tell) and `evaluateJob` for the pool.
/// Behind the default feature `tune` (see Cargo.toml for its size).
#[cfg(feature = "tune")]
pub mod tune;

/// Controller files: `importController` / `exportController`.
/// Only in the whole module (feature `lazy`): the page loads it on the
/// first import or export (web/js/controls/files.js).
#[cfg(feature = "lazy")]
pub mod files;

/// The user's own obstacle fields (spec §13, `batch --fields FILE.jsonl`):
/// `parseFields`, `runFieldEpisodes`, `fieldEpisode`. Only in the whole
/// module (feature `lazy`), beside the batch it feeds.
#[cfg(feature = "lazy")]
pub mod fields;

/// Figures (spec §15): `figureSvg`, the renderer's SVG. Only in the whole
/// module (feature `lazy`).
#[cfg(feature = "lazy")]
pub mod figures;
// The control surface of a general two-input controller (spec §16), for
// the fuzzy editor's heat map: only the whole module runs such controllers.
#[cfg(feature = "lazy")]
pub mod surface;
// The fuzzy editor's view of a general controller (spec §16): its
// variables and terms, their plots, the rules' firing, a parameter's edit.
#[cfg(feature = "lazy")]
pub mod general;

// `first-frame-only` (Cargo.toml) leaves out every export that reads a
// document, which batch mode, the tuner, the files and the figures all do:
// it is for the first-frame build only, never with `lazy`.
#[cfg(all(feature = "first-frame-only", feature = "lazy"))]
compile_error!(
    "`first-frame-only` is for the first-frame build: use it with --no-default-features"
);

mod document;
/// The first-frame module's own `Sim` methods (feature `first-frame-only`).
#[cfg(feature = "first-frame-only")]
mod first_frame;
mod sim;
// The TypeScript declarations (web/js/types/generated), written by a test.
#[cfg(all(test, feature = "ts"))]
mod ts;
pub use document::*;
pub use sim::{Sim, HISTORY_COLUMNS};

// The TypeScript types the `unchecked_param_type` / `unchecked_return_type`
// annotations name, imported into wasm-bindgen's own .d.ts of the module
// from ts-rs's declarations of the Rust types (web/js/types/generated,
// feature `ts`), and exported again so the page can name them through the
// module. The paths are relative to web/js/types, where the page keeps
// copies of the two modules' .d.ts (web/README.md, "Types").
#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
import type { ControllerInfo, Curves, Explanation, FuzzyLimits, FuzzySet, Limits, Memberships, Metrics, Plan, PlanUnseen, PresetInfo, RobotStyle, Rule, Scenario, SceneHit, SceneLabel, SetHandles, ShapeInfo, SimState } from "./generated/index.js";
export type { ControllerInfo, Curves, Explanation, FuzzyLimits, FuzzySet, Limits, Memberships, Metrics, Plan, PlanUnseen, PresetInfo, RobotStyle, Rule, Scenario, SceneHit, SceneLabel, SetHandles, ShapeInfo, SimState };
"#;

// The types only the whole module's functions name (feature `lazy`).
#[cfg(feature = "lazy")]
#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES_LAZY: &'static str = r#"
import type { BatchConfig, BatchLimits, Candidate, EpisodeResult, Field, GeneralDescription, GeneralFired, GeneralSamples, GeneralSurface, ImportedController, ImportedGeneral, Job, Outcome, Progress, Report, Summary, TuneLimits, TuneOptions } from "./generated/index.js";
export type { BatchConfig, BatchLimits, Candidate, EpisodeResult, Field, GeneralDescription, GeneralFired, GeneralSamples, GeneralSurface, ImportedController, ImportedGeneral, Job, Outcome, Progress, Report, Summary, TuneLimits, TuneOptions };
"#;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = console, js_name = error)]
    fn console_error(s: &str);
}

/// Installs a panic hook that logs the panic message to the console.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error(&format!("fuzzynav panicked: {info}"));
    }));
}

/// The one way errors leave this crate: a JS `Error` carrying the message.
pub(crate) fn js_error(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// Serializes to a plain JS value: maps become objects, `None` becomes null.
pub(crate) fn to_js<T: Serialize + ?Sized>(v: &T) -> Result<JsValue, JsError> {
    let ser = serde_wasm_bindgen::Serializer::json_compatible();
    v.serialize(&ser).map_err(js_error)
}

/// Parses and validates a document given as a JS object, in two passes,
/// because neither alone sees everything. serde-wasm-bindgen reads the
/// object's values as they are, so NaN or Infinity reach the validator and get
/// its precise message; but it only looks up the fields a struct declares, so a
/// misspelt key would pass unnoticed. The JSON text then goes through the
/// CLI's own entry (`from_json`), which rejects unknown fields and oversized
/// documents with the same messages as the CLI.
#[cfg(not(feature = "first-frame-only"))]
pub(crate) fn document_from_js<T>(
    doc: JsValue,
    what: &str,
    from_deserializer: impl FnOnce(serde_wasm_bindgen::Deserializer) -> Result<T, ScenarioError>,
    from_json: impl FnOnce(&str) -> Result<T, ScenarioError>,
) -> Result<T, JsError> {
    from_deserializer(serde_wasm_bindgen::Deserializer::from(doc.clone())).map_err(js_error)?;
    let text: String = js_sys::JSON::stringify(&doc)
        .map_err(|_| js_error(format!("the {what} cannot be written as JSON")))?
        .into();
    from_json(&text).map_err(js_error)
}

/// Parses and validates a scenario given as a JS object ([`document_from_js`]).
#[cfg(not(feature = "first-frame-only"))]
pub(crate) fn scenario_from_js(doc: JsValue) -> Result<Scenario, JsError> {
    document_from_js(
        doc,
        "scenario",
        Scenario::from_deserializer,
        Scenario::from_json,
    )
}
