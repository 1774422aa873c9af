//! The step API's own tests, run in headless Chromium by
//! `wasm-pack test --headless --chrome crates/fuzzynav-web`.
//!
//! They go through the JS-facing functions exactly as the page does: JS
//! objects in, JS objects out, and errors as JS `Error`s.
#![cfg(all(target_family = "wasm", not(feature = "first-frame-only")))]

use fuzzynav_web::fuzzy::effective_rules;
use fuzzynav_web::*;
use js_sys::{Object, Reflect, JSON};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

mod common;
use common::{get, message, num, set};

fn paper_static() -> JsValue {
    preset("paper-static").expect("preset exists")
}

#[wasm_bindgen_test]
fn presets_list_the_spec_names() {
    let list: js_sys::Array = presets().unwrap().dyn_into().unwrap();
    let names: Vec<String> = list
        .iter()
        .map(|p| get(&p, "name").as_string().unwrap())
        .collect();
    for required in ["paper-static", "paper-dynamic", "blind-spot"] {
        assert!(names.iter().any(|n| n == required), "missing {required}");
    }
}

#[wasm_bindgen_test]
fn unknown_preset_is_an_error() {
    let e = preset("nope").unwrap_err();
    assert_eq!(message(e), "unknown preset \"nope\"");
}

#[wasm_bindgen_test]
fn sim_runs_paper_static_to_the_goal() {
    let mut sim = Sim::new(paper_static()).unwrap();
    assert_eq!(sim.time(), 0.0);
    while sim.step(100) {}
    assert!(sim.finished());
    let metrics: js_sys::Array = sim.metrics().unwrap().dyn_into().unwrap();
    assert_eq!(metrics.length(), 3);
    let mut tv = std::collections::HashMap::new();
    for m in metrics.iter() {
        assert_eq!(get(&m, "reached"), JsValue::TRUE);
        assert_eq!(get(&m, "collided"), JsValue::FALSE);
        tv.insert(
            get(&m, "controller").as_string().unwrap(),
            num(&m, "omega_total_variation"),
        );
    }
    assert!(tv["fuzzy"] <= tv["sign"] / 5.0, "{tv:?}");
}

#[wasm_bindgen_test]
fn history_rows_match_steps_and_append_incrementally() {
    let mut sim = Sim::new(paper_static()).unwrap();
    sim.step(10);
    assert_eq!(sim.history_len(0), 10);
    let first = sim.history(0, 0);
    assert_eq!(first.length() as usize, 10 * HISTORY_COLUMNS);
    sim.step(5);
    let tail = sim.history(0, 10);
    assert_eq!(tail.length() as usize, 5 * HISTORY_COLUMNS);
    // Row 10 is the state at t = 10·τ = 1.0 s.
    assert!((tail.get_index(0) - 1.0).abs() < 1e-12);
    // Out-of-range reads are empty, never a panic.
    assert_eq!(sim.history(7, 0).length(), 0);
    assert_eq!(sim.history(0, 1000).length(), 0);
}

#[wasm_bindgen_test]
fn invalid_document_throws_with_the_field_path_and_changes_nothing() {
    let doc = paper_static();
    let obstacles = get(&doc, "obstacles");
    let o2 = Reflect::get_u32(&obstacles, 2).unwrap();
    set(&o2, "radius", JsValue::from_f64(-1.0));
    let err = Sim::new(doc.clone()).err().expect("must fail");
    assert_eq!(message(err), "obstacles[2].radius must be > 0, got -1");

    let mut sim = Sim::new(paper_static()).unwrap();
    sim.step(20);
    let before = JSON::stringify(&sim.scenario().unwrap()).unwrap();
    let err = sim.update(doc).unwrap_err();
    assert!(message(err).starts_with("obstacles[2].radius"));
    let after = JSON::stringify(&sim.scenario().unwrap()).unwrap();
    assert_eq!(before, after);
    assert!((sim.time() - 2.0).abs() < 1e-12, "time kept");
}

#[wasm_bindgen_test]
fn nan_and_unknown_fields_are_rejected() {
    let doc = paper_static();
    set(&doc, "dt", JsValue::from_f64(f64::NAN));
    assert_eq!(
        message(validate(doc).unwrap_err()),
        "dt must be a finite number, got NaN"
    );
    let doc = paper_static();
    set(&get(&doc, "robot"), "sped", JsValue::from_f64(1.0));
    let m = message(validate(doc).unwrap_err());
    assert!(m.contains("robot") && m.contains("sped"), "{m}");
}

#[wasm_bindgen_test]
fn live_fuzzy_edit_applies_without_reset() {
    let mut sim = Sim::new(paper_static()).unwrap();
    sim.step(50);
    let doc = sim.scenario().unwrap();
    let cons = get(&get(&doc, "fuzzy"), "consequents");
    for i in 0..7 {
        Reflect::set_u32(&cons, i, &JsValue::from_f64(0.0)).unwrap();
    }
    assert!(!sim.update(doc).unwrap(), "a fuzzy edit must not reset");
    assert!((sim.time() - 5.0).abs() < 1e-12);
    sim.step(1);
    // With every consequent 0 the fuzzy robot's next command is 0.
    let state = sim.state().unwrap();
    let robot0 = Reflect::get_u32(&get(&state, "robots"), 0).unwrap();
    assert_eq!(get(&robot0, "controller").as_string().unwrap(), "fuzzy");
    assert_eq!(num(&robot0, "omega"), 0.0);
}

/// Spec §12: every robot of the state has its name and its kind; a
/// version-2 document's names are its kinds, so `controller` reads as
/// before.
#[wasm_bindgen_test]
fn state_names_every_robot_and_gives_its_kind() {
    let doc = paper_static();
    set(&doc, "version", JsValue::from_f64(3.0));
    let list = JSON::parse(
        r#"["fuzzy", {"name": "sat-45", "kind": "saturation", "boundary": 0.7853981633974483}]"#,
    )
    .unwrap();
    set(&doc, "controllers", list);
    let mut sim = Sim::new(doc).unwrap();
    sim.step(3);
    let state = sim.state().unwrap();
    let robots = get(&state, "robots");
    let r1 = Reflect::get_u32(&robots, 1).unwrap();
    assert_eq!(get(&r1, "name").as_string().unwrap(), "sat-45");
    assert_eq!(get(&r1, "controller").as_string().unwrap(), "sat-45");
    assert_eq!(get(&r1, "kind").as_string().unwrap(), "saturation");
    let r0 = Reflect::get_u32(&robots, 0).unwrap();
    assert_eq!(get(&r0, "name").as_string().unwrap(), "fuzzy");
    assert_eq!(get(&r0, "kind").as_string().unwrap(), "fuzzy");

    let mut old = Sim::new(paper_static()).unwrap();
    old.step(1);
    let r = Reflect::get_u32(&get(&old.state().unwrap(), "robots"), 1).unwrap();
    assert_eq!(get(&r, "controller").as_string().unwrap(), "sign");
    assert_eq!(get(&r, "name").as_string().unwrap(), "sign");
    assert_eq!(get(&r, "kind").as_string().unwrap(), "sign");
}

#[wasm_bindgen_test]
fn changing_dt_resets() {
    let mut sim = Sim::new(paper_static()).unwrap();
    sim.step(50);
    let doc = sim.scenario().unwrap();
    set(&doc, "dt", JsValue::from_f64(0.05));
    assert!(sim.update(doc).unwrap());
    assert_eq!(sim.time(), 0.0);
    assert_eq!(sim.history_len(0), 0);
}

#[wasm_bindgen_test]
fn curves_follow_eq9_and_sign() {
    let doc = paper_static();
    let c = curves(doc, -1.6, 1.6, 33).unwrap();
    let e: Vec<f64> = js_sys::Array::from(&get(&c, "e"))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let fuzzy: Vec<f64> = js_sys::Array::from(&get(&c, "fuzzy"))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let sign: Vec<f64> = js_sys::Array::from(&get(&c, "sign"))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(e.len(), 33);
    assert_eq!(e[0], -1.6);
    assert_eq!(e[32], 1.6);
    let centers = [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0].map(|k| k * std::f64::consts::PI / 6.0);
    let ys = [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3];
    let w = std::f64::consts::PI / 12.0;
    for (i, &x) in e.iter().enumerate() {
        let xc = x.clamp(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
        let mu: Vec<f64> = centers
            .iter()
            .map(|c| (-((xc - c) / w).powi(2)).exp())
            .collect();
        let expect = mu.iter().zip(ys).map(|(m, y)| m * y).sum::<f64>() / mu.iter().sum::<f64>();
        assert!((fuzzy[i] - expect).abs() < 1e-12, "e={x}");
        let s = if x > 0.0 {
            0.3
        } else if x < 0.0 {
            -0.3
        } else {
            0.0
        };
        assert_eq!(sign[i], s);
    }
}

/// `controllers()` is the core's list of kinds, in its order, each with a
/// colour, and `curves` has one column per kind under its name, after `e`:
/// what lets the page take a new kind without an edit.
#[wasm_bindgen_test]
fn controllers_and_curve_columns_are_the_cores_kinds() {
    let core: Vec<String> = fuzzynav::ControllerKind::ALL
        .iter()
        .map(|k| k.name().to_string())
        .collect();
    let list = js_sys::Array::from(&controllers().unwrap());
    let kinds: Vec<String> = list
        .iter()
        .map(|c| get(&c, "kind").as_string().unwrap())
        .collect();
    assert_eq!(kinds, core);
    for c in list.iter() {
        let color = get(&c, "color").as_string().unwrap();
        assert!(color.len() == 7 && color.starts_with('#'), "{color}");
        assert!(js_sys::Array::is_array(&get(&c, "dash")));
    }
    let curves = curves(paper_static(), -1.0, 1.0, 5).unwrap();
    let keys: Vec<String> = Object::keys(curves.unchecked_ref::<Object>())
        .iter()
        .map(|k| k.as_string().unwrap())
        .collect();
    let mut want = vec!["e".to_string()];
    want.extend(core);
    assert_eq!(keys, want);
}

#[wasm_bindgen_test]
fn activations_explain_eq9() {
    let a = activations(paper_static(), 0.3).unwrap();
    let mu: Vec<f64> = js_sys::Array::from(&get(&a, "mu"))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(mu.len(), 7);
    let omega = num(&a, "omega");
    assert!((omega - num(&a, "sum_mu_y") / num(&a, "sum_mu")).abs() < 1e-15);
    assert_eq!(get(&a, "fallback"), JsValue::FALSE);
    // Z (centre 0) and PS (centre π/6 ≈ 0.524) fire most at e = 0.3.
    let best = (0..7).max_by(|&i, &j| mu[i].total_cmp(&mu[j])).unwrap();
    assert!(best == 3 || best == 4);
}

#[wasm_bindgen_test]
fn effective_rules_are_the_cores_implicit_or_explicit_rules() {
    let doc = paper_static();
    // The paper's controller has no explicit rules: set i → consequent i.
    let rules = js_sys::Array::from(&effective_rules(doc.clone()).unwrap());
    assert_eq!(rules.length(), 7);
    for (i, r) in rules.iter().enumerate() {
        assert_eq!(num(&r, "if"), i as f64);
        assert_eq!(num(&r, "then"), i as f64);
        assert_eq!(num(&r, "weight"), 1.0);
    }
    // Explicit rules come back as written, the omitted weight as 1.
    let fuzzy = get(&doc, "fuzzy");
    let explicit =
        JSON::parse(r#"[{"if": 2, "then": 0, "weight": 0.5}, {"if": 1, "then": 6}]"#).unwrap();
    set(&fuzzy, "rules", explicit);
    set(&doc, "version", JsValue::from_f64(2.0));
    let rules = js_sys::Array::from(&effective_rules(doc.clone()).unwrap());
    assert_eq!(rules.length(), 2);
    assert_eq!(num(&rules.get(0), "if"), 2.0);
    assert_eq!(num(&rules.get(0), "then"), 0.0);
    assert_eq!(num(&rules.get(0), "weight"), 0.5);
    assert_eq!(num(&rules.get(1), "then"), 6.0);
    assert_eq!(num(&rules.get(1), "weight"), 1.0);
    // Not a valid document: the validator's line naming the field.
    set(&fuzzy, "sets", JsValue::from_str("none"));
    let err = message(effective_rules(doc).unwrap_err());
    assert!(err.contains("fuzzy"), "{err}");
}

#[wasm_bindgen_test]
fn plan_is_null_before_the_first_step_and_explains_after() {
    let mut sim = Sim::new(paper_static()).unwrap();
    assert!(sim.plan(0).unwrap().is_null());
    sim.step(1);
    let plan = sim.plan(0).unwrap();
    assert_eq!(num(&plan, "disc_radius"), 0.5);
    let case = num(&plan, "case");
    assert!((0.0..=4.0).contains(&case));
    assert!(sim.plan(99).is_err());
}

#[wasm_bindgen_test]
fn plan_at_sees_the_blind_spot_only_in_extent_mode() {
    let doc = preset("blind-spot").unwrap();
    let p = plan_at(doc.clone(), 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0).unwrap();
    assert_eq!(num(&p, "case"), 0.0, "paper mode is blind to it");
    set(&get(&doc, "planner"), "mode", JsValue::from_str("extent"));
    let p = plan_at(doc, 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0).unwrap();
    assert_ne!(num(&p, "case"), 0.0, "extent mode sees it");
}

#[wasm_bindgen_test]
fn parse_and_serialize_round_trip() {
    let text = scenario_to_json(paper_static()).unwrap();
    let back = parse_scenario(&text).unwrap();
    assert_eq!(
        JSON::stringify(&back).unwrap(),
        JSON::stringify(&paper_static()).unwrap()
    );
    let err = parse_scenario("{\"name\": 3}").unwrap_err();
    assert!(
        message(err).starts_with("name is invalid"),
        "names the field"
    );
    let err = parse_scenario("not json").unwrap_err();
    assert!(!message(err).is_empty());
}

#[wasm_bindgen_test]
fn warnings_flag_a_goal_inside_an_obstacle() {
    let doc = paper_static();
    let obstacles = get(&doc, "obstacles");
    let o: Object = Object::new();
    set(&o, "x", JsValue::from_f64(0.0));
    set(&o, "y", JsValue::from_f64(12.0));
    set(&o, "radius", JsValue::from_f64(1.0));
    // `Array::from` would copy; push onto the document's own array.
    obstacles.unchecked_ref::<js_sys::Array>().push(&o);
    let w = js_sys::Array::from(&warnings(doc).unwrap());
    assert_eq!(w.length(), 1, "{:?}", w.to_vec());
    assert!(w
        .get(0)
        .as_string()
        .unwrap()
        .contains("goal lies inside obstacles[5]"));
}

#[wasm_bindgen_test]
fn trace_csv_has_a_row_per_robot_per_step() {
    let csv = trace_csv(preset("gap").unwrap()).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,controller,x,y,heading,omega,e,case"));
    let rows = lines.count() as f64;
    let metrics = js_sys::Array::from(&run_metrics(preset("gap").unwrap()).unwrap());
    let steps: f64 = metrics.iter().map(|m| num(&m, "steps")).sum();
    assert_eq!(rows, steps);
}
