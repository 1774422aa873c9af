//! The fuzzy editor's geometry (spec §8): the page draws and drags every set
//! shape with these, so it knows no shape formula. Each takes a set as the
//! document writes it (`{label, shape?, …parameters}`) and returns plain
//! objects in the same shape.

#[cfg(not(feature = "first-frame-only"))]
use super::js_error;
use super::to_js;
#[cfg(not(feature = "first-frame-only"))]
use fuzzynav::fuzzy::FuzzySet;
use fuzzynav::fuzzy::{limits, Shape};
use serde::Serialize;
use wasm_bindgen::prelude::*;

#[cfg(not(feature = "first-frame-only"))]
fn set_from_js(set: JsValue) -> Result<FuzzySet, JsError> {
    serde_wasm_bindgen::from_value(set).map_err(|e| js_error(format!("set is invalid: {e}")))
}

/// A set shape as `setShapes` lists it: its name and its parameters' names.
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "ShapeInfo"))]
pub(crate) struct S {
    name: &'static str,
    params: &'static [&'static str],
}

/// The shapes a set can take: `[{name, params}]`, in the selector's order.
#[wasm_bindgen(js_name = setShapes, unchecked_return_type = "ShapeInfo[]")]
pub fn set_shapes() -> Result<JsValue, JsError> {
    let list: Vec<S> = Shape::ALL
        .iter()
        .map(|s| S {
            name: s.name(),
            params: s.params(),
        })
        .collect();
    to_js(&list)
}

/// A set's centre and drag handles (`setHandles`).
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "SetHandles"))]
pub(crate) struct H {
    center: f64,
    handles: Vec<fuzzynav::fuzzy::Handle>,
}

/// A set's drag handles: `[{kind, param, e, mu}]`, `kind` one of `center`,
/// `width`, `slope`, `vertex`; [`move_handle`] numbers them in this order.
/// Also `center`: the set's centre (where its label goes).
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = setHandles, unchecked_return_type = "SetHandles")]
pub fn set_handles(
    #[wasm_bindgen(unchecked_param_type = "FuzzySet")] set: JsValue,
) -> Result<JsValue, JsError> {
    handles_of(&set_from_js(set)?)
}

/// [`set_handles`] of a set the module already holds (the first-frame
/// module's `Sim.setHandles` too, so the two answer alike).
pub(crate) fn handles_of(s: &fuzzynav::fuzzy::FuzzySet) -> Result<JsValue, JsError> {
    to_js(&H {
        center: s.membership.center(),
        handles: s.membership.handles(),
    })
}

/// The set after its handle `i` is dragged to abscissa `e`, kept valid
/// (vertices in order, widths and slopes positive).
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = moveHandle, unchecked_return_type = "FuzzySet")]
pub fn move_handle(
    #[wasm_bindgen(unchecked_param_type = "FuzzySet")] set: JsValue,
    i: usize,
    e: f64,
) -> Result<JsValue, JsError> {
    let mut s = set_from_js(set)?;
    s.membership = s.membership.with_handle(i, e, limits::MAX_SLOPE);
    to_js(&s)
}

/// The set moved by `delta` (every abscissa), e.g. by the arrow keys.
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = shiftSet, unchecked_return_type = "FuzzySet")]
pub fn shift_set(
    #[wasm_bindgen(unchecked_param_type = "FuzzySet")] set: JsValue,
    delta: f64,
) -> Result<JsValue, JsError> {
    let mut s = set_from_js(set)?;
    s.membership = s.membership.shifted(delta);
    to_js(&s)
}

/// The set widened (`factor` > 1) or narrowed about its centre.
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = scaleSet, unchecked_return_type = "FuzzySet")]
pub fn scale_set(
    #[wasm_bindgen(unchecked_param_type = "FuzzySet")] set: JsValue,
    factor: f64,
) -> Result<JsValue, JsError> {
    let mut s = set_from_js(set)?;
    if !(factor.is_finite() && factor > 0.0) {
        return Err(js_error(format!(
            "factor must be > 0, got {}",
            fuzzynav::format_number(factor)
        )));
    }
    s.membership = s.membership.scaled(factor);
    to_js(&s)
}

/// The set as another shape with the same centre and μ = ½ crossings.
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = setWithShape, unchecked_return_type = "FuzzySet")]
pub fn set_with_shape(
    #[wasm_bindgen(unchecked_param_type = "FuzzySet")] set: JsValue,
    shape: &str,
) -> Result<JsValue, JsError> {
    let mut s = set_from_js(set)?;
    let shape =
        Shape::from_name(shape).ok_or_else(|| js_error(format!("unknown shape \"{shape}\"")))?;
    s.membership = s.membership.with_shape(shape);
    to_js(&s)
}

/// The rules in force of a document's fuzzy controller (its `fuzzy`): its
/// explicit rules, or set i → consequent i with weight 1 (the core's
/// `FuzzyController::effective_rules`), as `[{if, then, weight}]`. The rule
/// table, the consequent stems and the Eq. 9 readout read these, so the
/// page keeps no copy of the implicit-rule convention. It takes the whole
/// document, read by the one document reader the first-frame module has
/// anyway: a reader of the `fuzzy` object alone would add about 8 kB to it
/// (measured), and the page asks once per edit.
#[cfg(not(feature = "first-frame-only"))]
#[wasm_bindgen(js_name = effectiveRules, unchecked_return_type = "Rule[]")]
pub fn effective_rules(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
) -> Result<JsValue, JsError> {
    to_js(&crate::scenario_from_js(doc)?.fuzzy.effective_rules())
}

/// The fuzzy controller's limits (`fuzzyLimits`).
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "FuzzyLimits"))]
pub(crate) struct L {
    max_sets: usize,
    max_consequents: usize,
    max_rules: usize,
    max_abscissa: f64,
    max_slope: f64,
    min_drag: f64,
}

/// The fuzzy controller's limits: `{max_sets, max_consequents, max_rules,
/// max_abscissa, max_slope, min_drag}`.
#[wasm_bindgen(js_name = fuzzyLimits, unchecked_return_type = "FuzzyLimits")]
pub fn fuzzy_limits() -> Result<JsValue, JsError> {
    to_js(&L {
        max_sets: limits::MAX_SETS,
        max_consequents: limits::MAX_CONSEQUENTS,
        max_rules: limits::MAX_RULES,
        max_abscissa: limits::MAX_ABSCISSA,
        max_slope: limits::MAX_SLOPE,
        min_drag: fuzzynav::fuzzy::MIN_DRAG,
    })
}
