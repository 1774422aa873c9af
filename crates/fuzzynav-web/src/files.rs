//! Controller files for the page (spec §10): `importController` and
//! `exportController`, the very functions `fuzzynav import` and `fuzzynav
//! export` call (crate `fuzzynav-formats`), so the page's results are the
//! CLI's bytes. Like the rest of this crate it only moves values across.

use super::{js_error, scenario_from_js, to_js};
use fuzzynav_formats::{export, import_into, Format};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// What `importController` returns.
#[derive(Serialize)]
struct Imported {
    /// `doc` with its `fuzzy` replaced by the file's controller (validated).
    scenario: fuzzynav::Scenario,
    /// One line each, as the CLI prints them after `warning: `.
    warnings: Vec<String>,
}

/// Reads a `.fis`/`.fll` file's bytes (`fileName` picks the format by its
/// extension, else the first line does) into a copy of `doc`. Throws an
/// `Error` whose message is the CLI's (`LINE: what is wrong`) and changes
/// nothing.
#[wasm_bindgen(js_name = importController)]
pub fn import_controller(doc: JsValue, bytes: &[u8], file_name: &str) -> Result<JsValue, JsError> {
    let base = scenario_from_js(doc)?;
    let got = import_into(bytes, file_name, &base).map_err(js_error)?;
    to_js(&Imported {
        scenario: got.scenario,
        warnings: got.warnings.iter().map(|w| w.to_string()).collect(),
    })
}

/// `doc`'s fuzzy controller as a `"fis"` or `"fll"` file: the bytes of
/// `fuzzynav export SCENARIO --format fis|fll`.
#[wasm_bindgen(js_name = exportController)]
pub fn export_controller(doc: JsValue, format: &str) -> Result<String, JsError> {
    let f = Format::from_name(format).ok_or_else(|| {
        js_error(format!(
            "format must be \"fis\" or \"fll\", got \"{format}\""
        ))
    })?;
    Ok(export(&scenario_from_js(doc)?, f))
}
