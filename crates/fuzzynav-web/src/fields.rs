//! The user's own obstacle fields for the page's batch (spec §13): what
//! `fuzzynav batch --fields FILE.jsonl` reads, read from a file the user
//! picked on the page, by the same reader (`fuzzynav::batch::fields`), so
//! the rules and the `FILE:LINE: …` words are the CLI's.
//!
//! Like the rest of this crate it owns no physics: episodes run through the
//! core's `World`, summaries through the batch module's `summarize`.

use super::{js_error, to_js};
use fuzzynav::batch::fields::{read_fields, Field};
use fuzzynav::batch::run_scene;
use fuzzynav::Scenario;
use wasm_bindgen::prelude::*;

/// The fields of a `.jsonl` file's bytes, each checked on the base
/// `scenario`: `[{obstacles, start?, goal?}]`, one per line (episode i is
/// line i + 1). Throws `FILE:LINE: reason` naming the file as `file`, with
/// the CLI's words, for the first bad line.
#[wasm_bindgen(js_name = parseFields, unchecked_return_type = "Field[]")]
pub fn parse_fields(
    bytes: &[u8],
    file: &str,
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
) -> Result<JsValue, JsError> {
    let base = crate::scenario_from_js(scenario)?;
    to_js(&read_fields(bytes, file, &base).map_err(js_error)?)
}

/// Fields as they come back from JS (from `parseFields`); each is checked
/// again on the base, since a worker cannot know where they came from.
fn fields_from_js(fields: JsValue, base: &Scenario) -> Result<Vec<Field>, JsError> {
    let fields: Vec<Field> =
        serde_wasm_bindgen::from_value(fields).map_err(|e| js_error(format!("fields: {e}")))?;
    for (i, f) in fields.iter().enumerate() {
        f.scene(base)
            .map_err(|e| js_error(format!("fields[{i}]: {e}")))?;
    }
    Ok(fields)
}

/// Runs the user's `fields` (a contiguous slice of `parseFields`' answer,
/// whose first is episode `start`) on the base `scenario`, which keeps its
/// own controllers, and returns their results in index order, in
/// `runEpisodes`' shape `{index, obstacles, robots}`: what `fuzzynav batch
/// --scenario FILE --fields FILE.jsonl` runs for those lines.
#[wasm_bindgen(js_name = runFieldEpisodes, unchecked_return_type = "EpisodeResult[]")]
pub fn run_field_episodes(
    #[wasm_bindgen(unchecked_param_type = "Field[]")] fields: JsValue,
    start: f64,
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
) -> Result<JsValue, JsError> {
    let base = crate::scenario_from_js(scenario)?;
    let fields = fields_from_js(fields, &base)?;
    let start = crate::batch::index_arg("start", start)?;
    let results = fields
        .iter()
        .enumerate()
        .map(|(j, f)| run_scene(start + j as u64, f.onto(&base)).map_err(js_error))
        .collect::<Result<Vec<_>, JsError>>()?;
    to_js(&results)
}

/// The scenario of one field (from `parseFields`) laid onto the base
/// `scenario`: the episode the batch ran for that line, validated, so the
/// page can open it.
#[wasm_bindgen(js_name = fieldEpisode, unchecked_return_type = "Scenario")]
pub fn field_episode(
    #[wasm_bindgen(unchecked_param_type = "Field")] field: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Scenario")] scenario: JsValue,
) -> Result<JsValue, JsError> {
    let base = crate::scenario_from_js(scenario)?;
    let field: Field =
        serde_wasm_bindgen::from_value(field).map_err(|e| js_error(format!("field: {e}")))?;
    to_js(&field.scene(&base).map_err(js_error)?)
}
