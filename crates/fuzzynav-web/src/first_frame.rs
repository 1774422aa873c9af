//! What only the first-frame module has (feature `first-frame-only`, see
//! Cargo.toml): that module reads no document from JavaScript, so its `Sim`
//! is built from a preset made in Rust, and the two document readings the
//! first render makes (the fuzzy editor's handles and rules in force) are
//! asked of the loaded scenario instead. Each answers exactly as the lean
//! module's free function does for the same document: the same core
//! function on the same scenario (the document the page holds is this
//! scenario, serialised).

use crate::{js_error, to_js, Sim};
use fuzzynav::scenario;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
impl Sim {
    /// A simulation at t = 0 of the preset called `name`, built in Rust
    /// (`scenario::preset`): no document crosses, so nothing is parsed. An
    /// `Error` for an unknown name. The page's first frame on a first visit
    /// (web/js/boot/first-frame.js).
    #[wasm_bindgen(js_name = fromPreset)]
    pub fn from_preset(name: &str) -> Result<Sim, JsError> {
        let s =
            scenario::preset(name).ok_or_else(|| js_error(format!("unknown preset \"{name}\"")))?;
        Sim::of_scenario(s)
    }

    /// The drag handles of set `k` of the loaded (latest) scenario's fuzzy
    /// controller, as the free `setHandles` returns them for that set; an
    /// `Error` naming `k` if there is no such set.
    #[wasm_bindgen(js_name = setHandles, unchecked_return_type = "SetHandles")]
    pub fn set_handles(&self, k: usize) -> Result<JsValue, JsError> {
        let sets = &self.rec.head().scenario().fuzzy.sets;
        let s = sets
            .get(k)
            .ok_or_else(|| js_error(format!("set: no set {k} (there are {})", sets.len())))?;
        crate::fuzzy::handles_of(s)
    }

    /// The rules in force of the loaded (latest) scenario's fuzzy
    /// controller, as the free `effectiveRules` returns them for that
    /// document.
    #[wasm_bindgen(js_name = effectiveRules, unchecked_return_type = "Rule[]")]
    pub fn effective_rules(&self) -> Result<JsValue, JsError> {
        to_js(&self.rec.head().scenario().fuzzy.effective_rules())
    }
}
