//! The first-frame module's own `Sim` methods (feature `first-frame-only`,
//! src/first_frame.rs). Run by
//! `wasm-pack test --headless --chrome crates/fuzzynav-web --test first_frame --no-default-features --features first-frame-only`
//! (the other wasm tests need the document readers this build leaves out).
//! tests/e2e/first-frame.test.mjs compares the staged module with the lean
//! one in the page as well.
#![cfg(all(target_family = "wasm", feature = "first-frame-only"))]

use fuzzynav::scenario;
use fuzzynav_web::*;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

mod common;
use common::{get, message, num};

#[wasm_bindgen_test]
fn from_preset_runs_every_preset_as_the_cli_does() {
    let mut names = 0;
    for (name, _) in scenario::all_presets() {
        let mut sim = Sim::from_preset(name).unwrap();
        while sim.step(500) {}
        let expected = fuzzynav::world::trace_csv(&scenario::preset(name).unwrap()).unwrap();
        assert_eq!(sim.run_trace_csv(), expected, "{name}");
        assert_eq!(sim.recorded_trace_csv(), expected, "{name}");
        names += 1;
    }
    assert!(names >= 5, "{names} presets");
}

#[wasm_bindgen_test]
fn an_unknown_preset_is_an_error() {
    assert_eq!(
        message(Sim::from_preset("nope").err().unwrap()),
        "unknown preset \"nope\""
    );
}

#[wasm_bindgen_test]
fn handles_and_rules_are_the_loaded_scenarios() {
    let sim = Sim::from_preset("paper-static").unwrap();
    let s = scenario::preset("paper-static").unwrap();
    for (k, set) in s.fuzzy.sets.iter().enumerate() {
        let h = sim.set_handles(k).unwrap();
        assert_eq!(num(&h, "center"), set.membership.center(), "set {k}");
        let handles: js_sys::Array = get(&h, "handles").into();
        assert_eq!(handles.length() as usize, set.membership.handles().len());
    }
    let n = s.fuzzy.sets.len();
    assert_eq!(
        message(sim.set_handles(n).err().unwrap()),
        format!("set: no set {n} (there are {n})")
    );
    let rules: js_sys::Array = sim.effective_rules().unwrap().into();
    let core = s.fuzzy.effective_rules();
    assert_eq!(rules.length() as usize, core.len());
    for (i, r) in rules.iter().enumerate() {
        assert_eq!(num(&r, "if"), core[i].set as f64, "rule {i}");
        assert_eq!(num(&r, "then"), core[i].consequent as f64, "rule {i}");
        assert_eq!(num(&r, "weight"), core[i].weight, "rule {i}");
    }
}
