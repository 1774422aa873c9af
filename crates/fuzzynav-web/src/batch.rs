//! Batch mode for the page: the core's seeded Monte Carlo, cut into
//! index ranges so a pool of Web Workers can share it.
//!
//! Every worker instantiates this same module, calls [`run_episodes`] on a
//! contiguous range of indices and posts the plain results back; the main
//! thread merges them and calls [`summarize`], which is the core's
//! `Summary::from_results` and reduces in index order. Episode `i` depends on
//! `(seed, i)` alone, so the summary is the same for any number of workers and
//! equals `fuzzynav batch --seed S --episodes N`'s `summary`.
//!
//! Like the rest of this crate it owns no physics: it only moves the core's
//! configurations, results and summaries across the JS boundary.

use super::{js_error, to_js};
use fuzzynav::batch::{self, BatchConfig, EpisodeResult, HistogramSpec, Summary};
use fuzzynav::scenario::limits;
use fuzzynav::Scenario;
use fuzzynav::{ControllerKind, Metrics};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

/// Parses and validates a batch configuration given as a JS object, in the
/// same two passes as a scenario (`document_from_js`), so NaN gets the
/// validator's message and unknown fields are rejected as by the CLI's
/// `--config`.
fn config_from_js(config: JsValue) -> Result<BatchConfig, JsError> {
    crate::document_from_js(
        config,
        "batch configuration",
        BatchConfig::from_deserializer,
        BatchConfig::from_json,
    )
}

/// The CLI's default batch configuration, as a plain object:
/// `{seed, episodes, controllers, obstacle_count, radius, speed, field_x,
/// field_y, clearance}`.
#[wasm_bindgen(js_name = defaultBatchConfig, unchecked_return_type = "BatchConfig")]
pub fn default_batch_config() -> Result<JsValue, JsError> {
    to_js(&BatchConfig::default())
}

/// The batch limits (`batchLimits`).
#[derive(serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "BatchLimits"))]
pub(crate) struct Limits {
    max_episodes: u64,
    max_obstacles: u32,
    max_seed: f64,
}

/// The core's batch limits, so the page can clamp its inputs:
/// `{max_episodes, max_obstacles, max_seed}` (`max_seed` is the largest seed
/// a JS number holds exactly, 2⁵³ − 1; the core accepts any u64).
#[wasm_bindgen(js_name = batchLimits, unchecked_return_type = "BatchLimits")]
pub fn batch_limits() -> Result<JsValue, JsError> {
    to_js(&Limits {
        max_episodes: limits::MAX_EPISODES,
        max_obstacles: limits::MAX_BATCH_OBSTACLES,
        max_seed: limits::MAX_EXACT_INTEGER,
    })
}

/// Validates a batch configuration and returns it with every default filled
/// in (`field_y` from the base `scenario`'s route, `paper-static` when
/// omitted); an `Error` naming the field otherwise.
#[wasm_bindgen(js_name = validateBatchConfig, unchecked_return_type = "BatchConfig")]
pub fn validate_batch_config(
    #[wasm_bindgen(unchecked_param_type = "BatchConfig")] config: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Scenario | null | undefined")] scenario: JsValue,
) -> Result<JsValue, JsError> {
    let base = base_from_js(scenario)?;
    to_js(&config_from_js(config)?.resolved(&base))
}

/// The base scenario of a batch: the given document (validated like any
/// scenario), or `paper-static` when it is `undefined` or `null`.
fn base_from_js(scenario: JsValue) -> Result<Scenario, JsError> {
    if scenario.is_undefined() || scenario.is_null() {
        Ok(batch::default_base())
    } else {
        crate::scenario_from_js(scenario)
    }
}

/// Runs episodes `start .. start + count` of `config` (clipped to
/// `config.episodes`) on the base `scenario` (spec §9; `paper-static` when
/// omitted) on this thread and returns their results, in index order, as
/// plain objects `{index, obstacles, robots: [metrics…]}`.
#[wasm_bindgen(js_name = runEpisodes, unchecked_return_type = "EpisodeResult[]")]
pub fn run_episodes(
    #[wasm_bindgen(unchecked_param_type = "BatchConfig")] config: JsValue,
    start: f64,
    count: f64,
    #[wasm_bindgen(unchecked_param_type = "Scenario | null | undefined")] scenario: JsValue,
) -> Result<JsValue, JsError> {
    let config = config_from_js(config)?;
    let base = base_from_js(scenario)?;
    let start = index_arg("start", start)?;
    let count = index_arg("count", count)?;
    let end = start.saturating_add(count).min(config.episodes);
    let results = (start..end)
        .map(|i| batch::run_episode(&base, &config, i))
        .collect::<Result<Vec<_>, _>>()
        .map_err(js_error)?;
    to_js(&results)
}

/// The scenario of episode `index` of `config` on the base `scenario`
/// (`paper-static` when omitted): the core's `batch::episode`, the very
/// document `runEpisodes` runs for that index (named `batch seed S episode
/// I`, with the configuration's controllers), so the page can open it and
/// show why a robot collided there. Throws an `Error` naming the field for a
/// bad configuration or index.
#[wasm_bindgen(js_name = batchEpisode, unchecked_return_type = "Scenario")]
pub fn batch_episode(
    #[wasm_bindgen(unchecked_param_type = "Scenario | null | undefined")] scenario: JsValue,
    #[wasm_bindgen(unchecked_param_type = "BatchConfig")] config: JsValue,
    index: f64,
) -> Result<JsValue, JsError> {
    let config = config_from_js(config)?;
    let base = base_from_js(scenario)?;
    let index = index_arg("index", index)?;
    if index >= config.episodes {
        return Err(js_error(format!(
            "index must be below the batch's {} episodes, got {index}",
            config.episodes
        )));
    }
    to_js(&batch::episode(&base, &config, index).map_err(js_error)?)
}

/// A non-negative whole number from JS, as an episode index or count.
pub(crate) fn index_arg(name: &str, v: f64) -> Result<u64, JsError> {
    if v.is_finite() && v >= 0.0 && v.fract() == 0.0 && v <= limits::MAX_EXACT_INTEGER {
        Ok(v as u64)
    } else {
        Err(js_error(format!(
            "{name} must be a whole number >= 0, got {}",
            fuzzynav::format_number(v)
        )))
    }
}

/// [`Metrics`] as it comes back from JS (the core's type is `Serialize` only).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MetricsIn {
    /// The controller's name (spec §12).
    controller: String,
    /// Its kind: present in a version-3 document's results, else the name
    /// is the kind.
    #[serde(default)]
    kind: Option<ControllerKind>,
    reached: bool,
    time_to_goal: Option<f64>,
    path_length: f64,
    min_clearance: Option<f64>,
    collided: bool,
    omega_total_variation: f64,
    omega_sign_flips: u64,
    steps: u64,
}

/// [`EpisodeResult`] as it comes back from JS.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EpisodeIn {
    index: u64,
    obstacles: usize,
    robots: Vec<MetricsIn>,
}

impl TryFrom<EpisodeIn> for EpisodeResult {
    type Error = JsError;
    fn try_from(e: EpisodeIn) -> Result<Self, JsError> {
        Ok(EpisodeResult {
            index: e.index,
            obstacles: e.obstacles,
            robots: e
                .robots
                .into_iter()
                .map(|m| {
                    let law = m
                        .kind
                        .or_else(|| ControllerKind::from_name(&m.controller))
                        .ok_or_else(|| {
                            js_error(format!(
                                "results: controller {:?} has no kind",
                                m.controller
                            ))
                        })?;
                    Ok(Metrics {
                        controller: m.controller,
                        kind: m.kind,
                        law,
                        reached: m.reached,
                        time_to_goal: m.time_to_goal,
                        path_length: m.path_length,
                        min_clearance: m.min_clearance,
                        collided: m.collided,
                        omega_total_variation: m.omega_total_variation,
                        omega_sign_flips: m.omega_sign_flips,
                        steps: m.steps,
                    })
                })
                .collect::<Result<_, JsError>>()?,
        })
    }
}

/// Reduces episode results (the concatenation of [`run_episodes`]' answers,
/// in any order) with the core's `Summary::from_results`, which sorts by
/// index first: `{episodes, mean_obstacles, controllers: [...]}`, exactly the
/// CLI's `summary`. The histogram's bins follow the base `scenario`'s route
/// (`paper-static` when omitted), as the CLI's do.
#[wasm_bindgen(unchecked_return_type = "Summary")]
pub fn summarize(
    #[wasm_bindgen(unchecked_param_type = "EpisodeResult[]")] results: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Scenario | null | undefined")] scenario: JsValue,
) -> Result<JsValue, JsError> {
    let base = base_from_js(scenario)?;
    let results: Vec<EpisodeIn> =
        serde_wasm_bindgen::from_value(results).map_err(|e| js_error(format!("results: {e}")))?;
    let results: Vec<EpisodeResult> = results
        .into_iter()
        .map(TryInto::try_into)
        .collect::<Result<_, _>>()?;
    to_js(&Summary::from_results(
        &results,
        HistogramSpec::for_route(&base),
    ))
}
