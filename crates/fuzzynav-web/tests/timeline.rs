//! The step API's timeline: seek, the step shown, state(), the
//! history kept once. Run by `wasm-pack test --headless --chrome crates/fuzzynav-web`.
#![cfg(all(target_family = "wasm", not(feature = "first-frame-only")))]

use fuzzynav_web::*;
use js_sys::Reflect;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

mod common;
use common::{get, message};

fn robot(state: &JsValue, i: u32) -> JsValue {
    Reflect::get_u32(&get(state, "robots"), i).unwrap()
}

#[wasm_bindgen_test]
fn seek_shows_the_trace_row_and_play_on_is_the_same_run() {
    let doc = preset("paper-dynamic").unwrap();
    let csv = trace_csv(doc.clone()).unwrap();
    let mut sim = Sim::new(doc.clone()).unwrap();
    assert_eq!(sim.seek(30.0).unwrap(), 300.0 * 0.1);
    assert_eq!(sim.head_step(), 300);
    for k in [0usize, 1, 77, 256, 299, 300] {
        let t = k as f64 * 0.1;
        assert_eq!(sim.seek(t).unwrap(), t);
        assert_eq!(sim.shown_step(), k);
        assert_eq!(sim.head_step(), 300, "seeking back simulates nothing");
        let st = sim.state().unwrap();
        let r = robot(&st, 0);
        let row = format!(
            "{},{},{},{},{},{},{},{}",
            t,
            get(&r, "controller").as_string().unwrap(),
            get(&r, "x").as_f64().unwrap(),
            get(&r, "y").as_f64().unwrap(),
            get(&r, "heading").as_f64().unwrap(),
            get(&r, "omega").as_f64().unwrap(),
            get(&r, "e").as_f64().unwrap(),
            get(&r, "case").as_f64().unwrap()
        );
        // JS numbers print like Rust's shortest round trip for these values
        // only approximately, so compare through the trace's own formatting.
        let parsed: Vec<f64> = row.split(',').skip(2).map(|v| v.parse().unwrap()).collect();
        let line = csv
            .lines()
            // The trace spells t in its shortest round-trip form ("0.0"),
            // so match the time by value.
            .find(|l| {
                let mut f = l.split(',');
                f.next().and_then(|v| v.parse::<f64>().ok()) == Some(t) && f.next() == Some("fuzzy")
            })
            .unwrap_or_else(|| panic!("CLI row at {t}"));
        let want: Vec<f64> = line
            .split(',')
            .skip(2)
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(parsed, want, "row at t = {t}");
        assert_eq!(sim.rows_shown(0), k);
        assert_eq!(sim.history_len(0), 300);
    }
    // Play on from a past step to the end: the CLI's trace and metrics.
    sim.seek(12.0).unwrap();
    while sim.step(7) {}
    assert_eq!(sim.recorded_trace_csv(), csv);
    assert_eq!(sim.run_trace_csv(), csv);
    let want = run_metrics(doc).unwrap();
    assert_eq!(
        js_sys::JSON::stringify(&sim.metrics().unwrap()).unwrap(),
        js_sys::JSON::stringify(&want).unwrap()
    );
    assert!(message(sim.seek(-1.0).unwrap_err()).starts_with("seek: t must be"));
    assert!(message(sim.seek(f64::NAN).unwrap_err()).starts_with("seek: t must be"));
}

#[wasm_bindgen_test]
fn an_edit_at_a_past_step_continues_from_there() {
    let mut sim = Sim::new(preset("paper-static").unwrap()).unwrap();
    sim.seek(20.0).unwrap();
    sim.seek(5.0).unwrap();
    assert!(!sim.at_head());
    let doc = sim.scenario().unwrap();
    let obstacles = get(&doc, "obstacles");
    let o0 = Reflect::get_u32(&obstacles, 0).unwrap();
    Reflect::set(&o0, &"radius".into(), &JsValue::from_f64(0.9)).unwrap();
    assert!(!sim.update(doc).unwrap());
    assert!(sim.at_head());
    assert_eq!(sim.head_step(), 50);
    assert_eq!(sim.history_len(0), 50);
    assert_eq!(sim.edit_count(), 1);
}
