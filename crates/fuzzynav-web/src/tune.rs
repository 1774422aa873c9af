//! The tuner for the page: the `fuzzynav-tune` ask/tell loop across
//! the JS boundary, so the page's worker pool can evaluate its jobs.
//!
//! The main thread owns a [`Tuner`]: `ask()` returns jobs (plain objects
//! `{id, role, scenario, config}`), workers run any episode ranges of a job
//! with [`evaluate_job`] and post the outcomes back, the main thread
//! concatenates a job's outcomes (any order) and calls `tell(id, outcomes)`.
//! Outcomes are reduced in index order inside the tuner, so the report is the
//! same for any number of workers and equals `fuzzynav tune`'s (`reportJson`
//! is byte for byte the CLI's stdout without its final newline).
//!
//! Like the rest of this crate it owns no physics and no search logic.

use super::{js_error, to_js};
use fuzzynav_tune::{self as tune, Job, Outcome, TuneOptions};
use wasm_bindgen::prelude::*;

/// Tune options from JS: `{seed, episodes, budget, params, symmetric, margin,
/// z, fields, start, finalists}`, every field optional; unknown fields are
/// errors; errors name the field.
fn options_from_js(options: JsValue) -> Result<TuneOptions, JsError> {
    if options.is_undefined() || options.is_null() {
        return Ok(TuneOptions::default());
    }
    let o: TuneOptions = serde_wasm_bindgen::from_value(options)
        .map_err(|e| js_error(format!("tune options: {e}")))?;
    o.validate().map_err(js_error)?;
    Ok(o)
}

/// A tuner of a scenario's fuzzy controller (see the module documentation).
#[wasm_bindgen]
pub struct Tuner {
    inner: tune::Tuner,
}

#[wasm_bindgen]
impl Tuner {
    /// A tuner for `scenario` (validated like any scenario) with `options`
    /// (`{seed, episodes, budget, params, symmetric}`, defaults as the CLI's).
    /// Throws an `Error` naming the field (`budget must be between 1 and
    /// 10000, got 0`, `params: …`, `symmetric needs …`).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Partial<TuneOptions>")] options: JsValue,
    ) -> Result<Tuner, JsError> {
        let base = crate::scenario_from_js(scenario)?;
        let options = options_from_js(options)?;
        Ok(Tuner {
            inner: tune::Tuner::new(base, options).map_err(js_error)?,
        })
    }

    /// A tuner for the general controller (spec §16) at `index` of
    /// `scenario`'s controllers, as `fuzzynav tune --controller NAME` of a
    /// general one: every term parameter and rule weight, from the
    /// controller as it is (`start` must be `current`, which is this
    /// constructor's default; `params` `all`; no `symmetric`). Throws an
    /// `Error` naming the option, as the CLI does.
    #[wasm_bindgen(js_name = forGeneral)]
    pub fn for_general(
        #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
        index: f64,
        #[wasm_bindgen(unchecked_param_type = "Partial<TuneOptions>")] options: JsValue,
    ) -> Result<Tuner, JsError> {
        let base = crate::scenario_from_js(scenario)?;
        let explicit_start = !options.is_undefined()
            && !options.is_null()
            && js_sys::Reflect::get(&options, &JsValue::from_str("start"))
                .map(|v| !v.is_undefined() && !v.is_null())
                .unwrap_or(false);
        let mut options = options_from_js(options)?;
        if !explicit_start {
            options.start = tune::Start::Current;
        }
        let index = whole("index", index)? as usize;
        Ok(Tuner {
            inner: tune::Tuner::for_general(base, index, options).map_err(js_error)?,
        })
    }

    /// The jobs to evaluate now, `[{id, role, scenario, config}]`; `[]` when
    /// done. While some job has not been told, returns the untold jobs again.
    #[wasm_bindgen(unchecked_return_type = "Job[]")]
    pub fn ask(&mut self) -> Result<JsValue, JsError> {
        to_js(&self.inner.ask())
    }

    /// Records job `id`'s outcomes: the concatenation, in any order, of
    /// `evaluateJob` answers whose ranges cover its episodes exactly once.
    pub fn tell(
        &mut self,
        id: f64,
        #[wasm_bindgen(unchecked_param_type = "Outcome[]")] outcomes: JsValue,
    ) -> Result<(), JsError> {
        let outcomes: Vec<Outcome> = serde_wasm_bindgen::from_value(outcomes)
            .map_err(|e| js_error(format!("outcomes: {e}")))?;
        self.inner.tell(id as u64, &outcomes).map_err(js_error)
    }

    /// Stops the search (the page's cancel): the next `ask()` validates the
    /// best so far, then the report is ready.
    pub fn stop(&mut self) {
        self.inner.stop();
    }

    /// The options with every default filled in, as the report will give
    /// them (`symmetric` resolved for this scenario's controller).
    #[wasm_bindgen(unchecked_return_type = "TuneOptions")]
    pub fn options(&self) -> Result<JsValue, JsError> {
        to_js(self.inner.options())
    }

    /// `{phase, evaluations, budget, best_objective}`.
    #[wasm_bindgen(unchecked_return_type = "Progress")]
    pub fn progress(&self) -> Result<JsValue, JsError> {
        to_js(&self.inner.progress())
    }

    /// Candidates evaluated from number `from` on (so the page can fetch only
    /// the new ones): `[{evaluation, training: {objective, excess, episodes,
    /// collisions, timeouts, collision_rate, mean_omega_total_variation,
    /// mean_path_length}, fuzzy}]`.
    #[wasm_bindgen(unchecked_return_type = "Candidate[]")]
    pub fn candidates(&self, from: f64) -> Result<JsValue, JsError> {
        let all = self.inner.candidates();
        let from = (from.max(0.0) as usize).min(all.len());
        to_js(&all[from..])
    }

    /// The report (the CLI's JSON as an object), or `null` until done.
    #[wasm_bindgen(unchecked_return_type = "Report | null")]
    pub fn report(&self) -> Result<JsValue, JsError> {
        to_js(&self.inner.report())
    }

    /// The report as the CLI prints it (pretty JSON, same bytes without the
    /// final newline), or `null` until done.
    #[wasm_bindgen(js_name = reportJson)]
    pub fn report_json(&self) -> Option<String> {
        self.inner
            .report()
            .map(|r| serde_json::to_string_pretty(&r).expect("a report serializes"))
    }

    /// The scenario with only `fuzzy` replaced by the best (what the CLI's
    /// `--out` writes), or `null` until done.
    #[wasm_bindgen(js_name = tunedScenario, unchecked_return_type = "Scenario | null")]
    pub fn tuned_scenario(&self) -> Result<JsValue, JsError> {
        to_js(&self.inner.tuned_scenario())
    }
}

/// Runs episodes `start .. end` (clipped to the job's count) of a job from
/// `Tuner.ask()` on this thread: `[{index, reached, collided,
/// omega_total_variation, path_length}]` in index order.
#[wasm_bindgen(js_name = evaluateJob, unchecked_return_type = "Outcome[]")]
pub fn evaluate_job(
    #[wasm_bindgen(unchecked_param_type = "Job")] job: JsValue,
    start: f64,
    end: f64,
) -> Result<JsValue, JsError> {
    let job: Job =
        serde_wasm_bindgen::from_value(job).map_err(|e| js_error(format!("job: {e}")))?;
    job.scenario.validate().map_err(js_error)?;
    job.config.validate().map_err(js_error)?;
    let start = whole("start", start)?;
    let end = whole("end", end)?;
    to_js(&tune::evaluate(&job, start, end).map_err(js_error)?)
}

fn whole(name: &str, v: f64) -> Result<u64, JsError> {
    if v.is_finite() && v >= 0.0 && v.fract() == 0.0 && v <= 9_007_199_254_740_991.0 {
        Ok(v as u64)
    } else {
        Err(js_error(format!(
            "{name} must be a whole number >= 0, got {}",
            fuzzynav::format_number(v)
        )))
    }
}

/// The tuner's limits and defaults (`tuneLimits`).
#[derive(serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "TuneLimits"))]
pub(crate) struct Limits {
    max_episodes: u64,
    max_budget: u64,
    max_finalists: u64,
    default_episodes: u64,
    default_budget: u64,
    default_params: &'static str,
    validation_offset: u64,
    params: Vec<&'static str>,
    fields: Vec<&'static str>,
    starts: Vec<&'static str>,
}

/// The tuner's limits and defaults, for the page's inputs: `{max_episodes,
/// max_budget, max_finalists, default_episodes, default_budget,
/// default_params, validation_offset, params, fields, starts}`.
#[wasm_bindgen(js_name = tuneLimits, unchecked_return_type = "TuneLimits")]
pub fn tune_limits() -> Result<JsValue, JsError> {
    to_js(&Limits {
        max_episodes: tune::MAX_EPISODES,
        max_budget: tune::MAX_BUDGET,
        max_finalists: tune::MAX_FINALISTS,
        default_episodes: tune::DEFAULT_EPISODES,
        default_budget: tune::DEFAULT_BUDGET,
        default_params: TuneOptions::default().params.name(),
        validation_offset: tune::VALIDATION_OFFSET,
        params: tune::ParamKind::ALL.iter().map(|k| k.name()).collect(),
        fields: tune::Fields::ALL.iter().map(|k| k.name()).collect(),
        starts: tune::Start::ALL.iter().map(|k| k.name()).collect(),
    })
}
