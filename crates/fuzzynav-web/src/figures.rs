//! Figures (spec §15) for the page: the renderer's SVG of a document, the
//! same bytes as `fuzzynav figure` for the same document, kind, size and
//! time. Only in the whole module (feature `lazy`): the page loads it on the
//! first figure download or `playground.figureSvg` call.

use crate::{js_error, scenario_from_js};
use fuzzynav_draw::figure::{self, FigureKind, FigureOptions};
use wasm_bindgen::prelude::*;

/// A size in CSS pixels: a whole number (the CLI's flags are whole numbers
/// too, so both spell the figure's size the same way).
fn size(name: &str, v: f64) -> Result<u32, JsError> {
    if v.fract() != 0.0 || !(f64::from(figure::MIN_SIZE)..=f64::from(figure::MAX_SIZE)).contains(&v)
    {
        return Err(js_error(format!(
            "{name} must be a whole number of pixels from {} to {}, got {v}",
            figure::MIN_SIZE,
            figure::MAX_SIZE
        )));
    }
    Ok(v as u32)
}

/// The figure `kind` (`scene`, `omega`, `x`, `y`, `e`) of scenario `doc` as
/// SVG text, `width` × `height` CSS pixels, at time `t` (seconds; `null` or
/// `undefined`: the end of the run). An `Error` naming the field on bad
/// input.
#[wasm_bindgen(js_name = figureSvg)]
pub fn figure_svg(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    kind: &str,
    width: f64,
    height: f64,
    t: Option<f64>,
) -> Result<String, JsError> {
    let kind = FigureKind::parse(kind).map_err(js_error)?;
    let width = size("width", width)?;
    let height = size("height", height)?;
    let s = scenario_from_js(doc)?;
    figure::figure_svg(&s, kind, &FigureOptions { width, height, t }).map_err(js_error)
}
