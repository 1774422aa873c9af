//! Any number of controllers (spec §12): version-3 documents whose
//! `controllers` mix kind names and objects with their own name and
//! parameters, the overrides, the validator's lines, and version-1/2
//! documents keeping their bytes.

use fuzzynav::scenario::{preset, PRESETS};
use fuzzynav::world::trace_csv;
use fuzzynav::{ControllerEntry, ControllerKind, Scenario, World};
use serde_json::{json, Value};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// `paper-static` as a JSON value.
fn base() -> Value {
    serde_json::from_str(&preset("paper-static").unwrap().to_json_pretty()).unwrap()
}

/// The default fuzzy controller with its consequents scaled by `k` and its
/// widths by `w`.
fn variant(k: f64, w: f64) -> Value {
    let mut f = base()["fuzzy"].clone();
    for c in f["consequents"].as_array_mut().unwrap() {
        *c = json!(c.as_f64().unwrap() * k);
    }
    for s in f["sets"].as_array_mut().unwrap() {
        s["width"] = json!(s["width"].as_f64().unwrap() * w);
    }
    f
}

/// A version-3 document with four controllers: two fuzzy variants, sign and
/// a saturation with its own boundary.
fn four() -> Value {
    let mut v = base();
    v["version"] = json!(3);
    v["controllers"] = json!([
        "fuzzy",
        { "name": "fuzzy-wide", "kind": "fuzzy", "fuzzy": variant(0.6, 2.0) },
        "sign",
        { "name": "sat-45", "kind": "saturation", "boundary": std::f64::consts::FRAC_PI_4 }
    ]);
    v
}

fn parse(v: &Value) -> Result<Scenario, String> {
    Scenario::from_json(&v.to_string()).map_err(|e| e.to_string())
}

/// The rows of `csv` whose controller column is `name`, without it.
fn rows_of(csv: &str, name: &str) -> Vec<String> {
    csv.lines()
        .skip(1)
        .filter_map(|l| {
            let mut parts = l.splitn(3, ',');
            let t = parts.next()?;
            (parts.next()? == name).then(|| format!("{t},{}", parts.next().unwrap_or("")))
        })
        .collect()
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn a_version_3_document_mixes_names_and_objects() {
    let s = parse(&four()).unwrap();
    assert_eq!(s.version, 3);
    let names: Vec<&str> = s.controllers.iter().map(ControllerEntry::name).collect();
    assert_eq!(names, ["fuzzy", "fuzzy-wide", "sign", "sat-45"]);
    let kinds: Vec<ControllerKind> = s.controllers.iter().map(ControllerEntry::kind).collect();
    use ControllerKind::*;
    assert_eq!(kinds, [Fuzzy, Fuzzy, Sign, Saturation]);
    assert_eq!(s.controllers[0], ControllerKind::Fuzzy);
    assert!(matches!(s.controllers[1], ControllerEntry::Named(_)));
    // Strings stay strings and objects objects: show round-trips.
    let text = s.to_json_pretty();
    assert_eq!(Scenario::from_json(&text).unwrap(), s);
    assert_eq!(Scenario::from_json(&text).unwrap().to_json_pretty(), text);
    let back: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(back["controllers"][0], "fuzzy");
    assert_eq!(back["controllers"][3]["name"], "sat-45");
    assert!(back["controllers"][3].get("fuzzy").is_none());
    // Every robot is named, and its kind known, in the order written.
    let mut w = World::new(s).unwrap();
    let m = w.run();
    let got: Vec<(&str, Option<ControllerKind>)> =
        m.iter().map(|m| (m.controller.as_str(), m.kind)).collect();
    assert_eq!(
        got,
        [
            ("fuzzy", Some(Fuzzy)),
            ("fuzzy-wide", Some(Fuzzy)),
            ("sign", Some(Sign)),
            ("sat-45", Some(Saturation))
        ]
    );
    let json = serde_json::to_value(&m[1]).unwrap();
    assert_eq!(json["controller"], "fuzzy-wide");
    assert_eq!(json["kind"], "fuzzy");
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn an_objects_own_parameters_apply_to_it_alone() {
    let s = parse(&four()).unwrap();
    let csv = trace_csv(&s).unwrap();
    // The trace names robots by name.
    let mut seen: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    seen.dedup();
    assert_eq!(&seen[..4], ["fuzzy", "fuzzy-wide", "sign", "sat-45"]);

    // Each string entry runs exactly as in a version-2 document listing it.
    let plain = preset("paper-static").unwrap();
    let alone = |kind: ControllerKind| {
        let mut p = plain.clone();
        p.controllers = vec![kind.into()];
        trace_csv(&p).unwrap()
    };
    assert_eq!(
        rows_of(&csv, "fuzzy"),
        rows_of(&alone(ControllerKind::Fuzzy), "fuzzy")
    );
    assert_eq!(
        rows_of(&csv, "sign"),
        rows_of(&alone(ControllerKind::Sign), "sign")
    );
    // The overrides change their robot's run.
    assert_ne!(rows_of(&csv, "fuzzy-wide"), rows_of(&csv, "fuzzy"));
    let saturation = rows_of(&alone(ControllerKind::Saturation), "saturation");
    assert_ne!(rows_of(&csv, "sat-45"), saturation);
    // ... and are exactly the top-level parameters put in their place.
    let mut wide = plain.clone();
    wide.fuzzy = s.fuzzy_at(1).clone();
    wide.controllers = vec![ControllerKind::Fuzzy.into()];
    assert_eq!(
        rows_of(&csv, "fuzzy-wide"),
        rows_of(&trace_csv(&wide).unwrap(), "fuzzy")
    );
    let mut sat = plain.clone();
    sat.saturation.boundary = std::f64::consts::FRAC_PI_4;
    sat.controllers = vec![ControllerKind::Saturation.into()];
    assert_eq!(
        rows_of(&csv, "sat-45"),
        rows_of(&trace_csv(&sat).unwrap(), "saturation")
    );
    // An object without its own parameters is its kind under another name.
    let mut v = four();
    v["controllers"][1] = json!({ "name": "fuzzy-copy", "kind": "fuzzy" });
    let copy = trace_csv(&parse(&v).unwrap()).unwrap();
    assert_eq!(rows_of(&copy, "fuzzy-copy"), rows_of(&copy, "fuzzy"));
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn a_live_edit_of_an_objects_fuzzy_keeps_the_run() {
    let s = parse(&four()).unwrap();
    let mut w = World::new(s.clone()).unwrap();
    for _ in 0..20 {
        w.step();
    }
    let mut edited = four();
    edited["controllers"][1]["fuzzy"] = variant(0.5, 1.5);
    assert!(!w.update(parse(&edited).unwrap()).unwrap(), "no reset");
    assert_eq!(w.k(), 20);
    let mut renamed = four();
    renamed["controllers"][1]["name"] = json!("fuzzy-b");
    assert!(
        w.update(parse(&renamed).unwrap()).unwrap(),
        "a rename resets"
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn bad_controllers_are_one_line_naming_the_field() {
    let bad = |edit: &dyn Fn(&mut Value), want: &str| {
        let mut v = four();
        edit(&mut v);
        let got = parse(&v).unwrap_err();
        // serde_json ends its own complaints with the position in the text.
        let got = match got.find(" at line ") {
            Some(i) => &got[..i],
            None => &got,
        };
        assert_eq!(got, want);
    };
    bad(
        &|v| v["controllers"][1]["name"] = json!("Fuzzy Wide"),
        "controllers[1].name must be 1 to 40 characters of a-z 0-9 - _ ., got \"Fuzzy Wide\"",
    );
    bad(
        &|v| v["controllers"][1]["name"] = json!(""),
        "controllers[1].name must be 1 to 40 characters of a-z 0-9 - _ ., got \"\"",
    );
    bad(
        &|v| v["controllers"][1]["name"] = json!("a".repeat(41)),
        &format!(
            "controllers[1].name must be 1 to 40 characters of a-z 0-9 - _ ., got \"{}\"",
            "a".repeat(41)
        ),
    );
    bad(
        &|v| v["controllers"][3]["kind"] = json!("pid"),
        "controllers[3].kind is invalid: unknown variant `pid`, expected one of `fuzzy`, `sign`, `saturation`",
    );
    bad(
        &|v| {
            v["controllers"][3].as_object_mut().unwrap().remove("kind");
        },
        "controllers[3].kind is missing",
    );
    bad(
        &|v| v["controllers"][3]["name"] = json!("sign"),
        "controllers[3].name must be unique, got \"sign\", the name of controllers[2]",
    );
    bad(
        &|v| v["controllers"][1]["name"] = json!("fuzzy"),
        "controllers[1].name must be unique, got \"fuzzy\", the name of controllers[0]",
    );
    bad(
        &|v| v["controllers"][3] = json!("fuzzy"),
        "controllers[3] names \"fuzzy\" twice",
    );
    bad(
        &|v| v["controllers"][3]["boundary"] = json!(0),
        "controllers[3].boundary must be > 0, got 0",
    );
    bad(
        &|v| v["controllers"][1]["boundary"] = json!(0.5),
        "controllers[1].boundary is only for kind \"saturation\", this controller's kind is \"fuzzy\"",
    );
    bad(
        &|v| {
            v["controllers"][2] = json!({ "name": "s", "kind": "sign", "fuzzy": variant(1.0, 1.0) })
        },
        "controllers[2].fuzzy is only for kind \"fuzzy\", this controller's kind is \"sign\"",
    );
    bad(
        &|v| v["controllers"][1]["fuzzy"]["sets"][0]["width"] = json!(-1),
        "controllers[1].fuzzy.sets[0].width must be > 0, got -1",
    );
    bad(
        &|v| v["controllers"][1]["colour"] = json!("red"),
        "controllers[1].colour is invalid: unknown field `colour`, expected one of `name`, `kind`, `fuzzy`, `boundary`, `fll`",
    );
    bad(
        &|v| {
            let list: Vec<Value> = (0..9)
                .map(|i| json!({ "name": format!("s{i}"), "kind": "sign" }))
                .collect();
            v["controllers"] = json!(list);
        },
        "controllers must have at most 8 entries, got 9",
    );
    bad(
        &|v| v["controllers"] = json!([]),
        "controllers must name at least one controller",
    );
    bad(
        &|v| v["controllers"][2] = json!(7),
        "controllers[2] is invalid: invalid type: integer `7`, expected a controller kind (\"fuzzy\", \"sign\", \"saturation\") or an object {name, kind, …}",
    );
    // Objects need version 3.
    for version in [None, Some(2)] {
        bad(
            &|v| match version {
                None => {
                    v.as_object_mut().unwrap().remove("version");
                }
                Some(n) => v["version"] = json!(n),
            },
            &format!(
                "controllers[1] is an object: objects need \"version\": 3, got version {}",
                version.unwrap_or(1)
            ),
        );
    }
    // Eight is fine, and duplicate kinds under different names are too.
    let mut v = four();
    let list: Vec<Value> = (0..8)
        .map(|i| json!({ "name": format!("f.{i}_x-y"), "kind": "fuzzy" }))
        .collect();
    v["controllers"] = json!(list);
    assert_eq!(parse(&v).unwrap().controllers.len(), 8);
}

/// Version 1 and 2 documents keep their bytes: `show` round-trips, no
/// output gains a `kind`, and a version-3 document of strings alone runs as
/// the same list in an older one.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn older_documents_keep_their_bytes() {
    for (name, _) in PRESETS {
        let s = preset(name).unwrap();
        let text = s.to_json_pretty();
        assert!(!text.contains("\"version\""), "{name}");
        let back = Scenario::from_json(&text).unwrap();
        assert_eq!(back.to_json_pretty(), text, "{name}");
        assert!(!back.shows_kinds());
        let m = serde_json::to_value(World::new(back).unwrap().run()).unwrap();
        for r in m.as_array().unwrap() {
            assert!(r.get("kind").is_none(), "{name}: {r}");
        }
    }
    let mut v = base();
    v["version"] = json!(3);
    let v3 = parse(&v).unwrap();
    assert!(!v3.shows_kinds());
    assert_eq!(
        trace_csv(&v3).unwrap(),
        trace_csv(&preset("paper-static").unwrap()).unwrap()
    );
}
