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
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "ImportedController"))]
pub(crate) struct Imported {
    /// `doc` with its `fuzzy` replaced by the file's controller (validated).
    scenario: fuzzynav::Scenario,
    /// One line each, as the CLI prints them after `warning: `.
    warnings: Vec<String>,
}

/// Reads a `.fis`/`.fll` file's bytes (`fileName` picks the format by its
/// extension, else the first line does) into a copy of `doc`. Throws an
/// `Error` whose message is the CLI's (`LINE: what is wrong`) and changes
/// nothing.
#[wasm_bindgen(js_name = importController, unchecked_return_type = "ImportedController")]
pub fn import_controller(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    bytes: &[u8],
    file_name: &str,
) -> Result<JsValue, JsError> {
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
pub fn export_controller(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    format: &str,
) -> Result<String, JsError> {
    let f = Format::from_name(format).ok_or_else(|| {
        js_error(format!(
            "format must be \"fis\" or \"fll\", got \"{format}\""
        ))
    })?;
    Ok(export(&scenario_from_js(doc)?, f))
}

/// What `importGeneral` returns.
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub(crate) struct ImportedGeneral {
    /// `doc` with the file as its general fuzzy controller `name` (validated).
    scenario: fuzzynav::Scenario,
    /// The controller's name: `asName`, or the one chosen for it.
    name: String,
}

/// Reads any `.fis`/`.fll` engine into a copy of `doc` as the general fuzzy
/// controller `asName` (spec §16): `fuzzynav import FILE --as NAME --into
/// DOC`, the same function (`fuzzynav_formats::import_general`), so the
/// scenario is the CLI's byte for byte. Without `asName` the name is the
/// file's engine name (else its stem) made a valid controller name and not
/// yet used in `doc` (`general_name`). Throws the CLI's one line (`LINE: …`,
/// or the validator's `controllers[3].fll has input speed, …`) and changes
/// nothing.
#[wasm_bindgen(js_name = importGeneral, unchecked_return_type = "ImportedGeneral")]
pub fn import_general(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    bytes: &[u8],
    file_name: &str,
    as_name: Option<String>,
) -> Result<JsValue, JsError> {
    let base = scenario_from_js(doc)?;
    let name = match as_name {
        Some(n) => n,
        None => general_name(&base, bytes, file_name),
    };
    let scenario =
        fuzzynav_formats::import_general(bytes, file_name, &base, &name).map_err(|e| match e {
            fuzzynav_formats::GeneralImportError::Name(m) => js_error(format!("name {m}")),
            fuzzynav_formats::GeneralImportError::File(m) => js_error(m),
        })?;
    to_js(&ImportedGeneral { scenario, name })
}

/// The longest controller name a document may have (spec §12).
const MAX_CONTROLLER_NAME: usize = 40;

/// The name the page gives an imported engine: the engine's own name (FLL's
/// `Engine:`, FIS's `Name=`), else the file's stem, lower-cased, every run of
/// characters outside `a–z 0–9 - _ .` made one `-`, trimmed of `-` and cut to
/// 40 characters (`general` if nothing is left); then `-2`, `-3`, … (the
/// stem cut to fit) while the name is taken in `base`.
fn general_name(base: &fuzzynav::Scenario, bytes: &[u8], file_name: &str) -> String {
    let engine = std::str::from_utf8(bytes)
        .ok()
        .and_then(|text| fuzzynav_engine::parse(file_name, text).ok())
        .map(|e| e.name)
        .unwrap_or_default();
    let base_name = file_name.rsplit(['/', '\\']).next().unwrap_or("");
    let stem = base_name.rsplit_once('.').map_or(base_name, |(s, _)| s);
    let valid = |raw: &str| {
        let mut out = String::new();
        for ch in raw.chars().flat_map(char::to_lowercase) {
            if ch.is_ascii_lowercase() || ch.is_ascii_digit() || "-_.".contains(ch) {
                out.push(ch);
            } else if !out.ends_with('-') {
                out.push('-');
            }
        }
        let out = out.trim_matches('-');
        out.chars().take(MAX_CONTROLLER_NAME).collect::<String>()
    };
    let mut name = valid(&engine);
    if name.is_empty() {
        name = valid(stem);
    }
    if name.is_empty() {
        name = "general".into();
    }
    let taken = |n: &str| base.controller_index(n).is_some();
    if !taken(&name) {
        return name;
    }
    (2..)
        .map(|k| {
            let suffix = format!("-{k}");
            let keep = MAX_CONTROLLER_NAME - suffix.len();
            format!("{}{suffix}", name.chars().take(keep).collect::<String>())
        })
        .find(|n| !taken(n))
        .expect("some suffix is free")
}

/// The fuzzy controller `name` of `doc` as a `"fis"` or `"fll"` file: the
/// bytes of `fuzzynav export DOC --format F --controller NAME` (a general
/// controller as the FLL it runs; FIS of one is refused with the CLI's
/// line, as is a name that is not a fuzzy controller's).
#[wasm_bindgen(js_name = exportNamedController)]
pub fn export_named_controller(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    name: &str,
    format: &str,
) -> Result<String, JsError> {
    let f = Format::from_name(format).ok_or_else(|| {
        js_error(format!(
            "format must be \"fis\" or \"fll\", got \"{format}\""
        ))
    })?;
    let mut s = scenario_from_js(doc)?;
    let names: Vec<&str> = s.controllers.iter().map(|e| e.name()).collect();
    let i = match s.controller_index(name) {
        None => {
            return Err(js_error(format!(
                "--controller must name one of the scenario's controllers ({}), got {name:?}",
                names.join(", ")
            )))
        }
        Some(i) if s.controllers[i].kind() != fuzzynav::ControllerKind::Fuzzy => {
            return Err(js_error(format!(
                "--controller must name a fuzzy controller, got {name:?}, of kind {}",
                s.controllers[i].kind()
            )))
        }
        Some(i) => i,
    };
    if let Some(fll) = s.controllers[i].own_fll() {
        return match f {
            Format::Fll => Ok(fll.to_string()),
            Format::Fis => Err(js_error(format!(
                "--format fis: {name} is a general fuzzy controller (fll), exported as the FLL it runs: use --format fll"
            ))),
        };
    }
    s.fuzzy = s.fuzzy_at(i).clone();
    Ok(export(&s, f))
}

// Native only: the wasm suites (wasm-pack test) run wasm_bindgen_test tests.
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::general_name;

    fn base() -> fuzzynav::Scenario {
        fuzzynav::scenario::preset("paper-static").expect("a preset")
    }

    #[test]
    fn the_engine_name_else_the_stem_made_valid_and_unused() {
        let fll = include_str!("../../fuzzynav/src/scenario/mamdani-pd.fll");
        assert_eq!(general_name(&base(), fll.as_bytes(), "x.fll"), "mamdani-pd");
        let odd = fll.replace("Engine: mamdani-pd", "Engine: My_Engine!");
        assert_eq!(general_name(&base(), odd.as_bytes(), "x.fll"), "my_engine");
        // No engine name (or an unreadable file): the file's stem.
        assert_eq!(
            general_name(&base(), b"Engine:\n", "dir/PD Law.fll"),
            "pd-law"
        );
        assert_eq!(
            general_name(&base(), b"\xff", "C:\\a\\Odd__name.v2.fis"),
            "odd__name.v2"
        );
        assert_eq!(general_name(&base(), b"", "!!!.fll"), "general");
        // Taken names get -2, -3, …, cut to 40 characters with the suffix.
        let taken = fll.replace("Engine: mamdani-pd", "Engine: fuzzy");
        assert_eq!(general_name(&base(), taken.as_bytes(), "a.fll"), "fuzzy-2");
        let long = fll.replace("Engine: mamdani-pd", &format!("Engine: {}", "a".repeat(60)));
        let name = general_name(&base(), long.as_bytes(), "a.fll");
        assert_eq!(name, "a".repeat(40));
        let mut s = base();
        s.version = 3;
        s.controllers.push(fuzzynav::ControllerEntry::Named(
            fuzzynav::NamedController {
                name: name.clone(),
                kind: fuzzynav::ControllerKind::Fuzzy,
                fuzzy: None,
                boundary: None,
                fll: None,
            },
        ));
        assert_eq!(
            general_name(&s, long.as_bytes(), "a.fll"),
            format!("{}-2", "a".repeat(38))
        );
    }
}
