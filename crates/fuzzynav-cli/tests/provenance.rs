//! Provenance (spec §14): every JSON output says which build made it and
//! from which scenario; `--version` names the commit. Nothing here depends
//! on the commit's value: it is whatever git said at build time, or null
//! outside a checkout.

use serde_json::Value;
use std::process::Command;

mod common;
use common::{ok, temp_dir};

/// `sha256sum` of some bytes (coreutils, independent of the sha2 crate).
fn sha256sum(bytes: &[u8]) -> String {
    let dir = temp_dir("sha");
    let path = dir.join("bytes");
    std::fs::write(&path, bytes).unwrap();
    let out = Command::new("sha256sum")
        .arg(&path)
        .output()
        .expect("sha256sum runs");
    String::from_utf8(out.stdout)
        .unwrap()
        .split_whitespace()
        .next()
        .unwrap()
        .to_string()
}

fn check_build(v: &Value, what: &str) -> Value {
    let f = &v["fuzzynav"];
    assert_eq!(f["version"], env!("CARGO_PKG_VERSION"), "{what}");
    match &f["commit"] {
        Value::Null => {}
        Value::String(c) => assert!(
            c.len() == 40 && c.bytes().all(|b| b.is_ascii_hexdigit()),
            "{what}: {c}"
        ),
        other => panic!("{what}: commit {other}"),
    }
    f.clone()
}

/// The provenance keys come first in the printed text (serde_json's `Value`
/// sorts keys, so this looks at the bytes).
fn check_first_keys(out: &str, what: &str) {
    assert!(
        out.starts_with("{\n  \"fuzzynav\": {\n    \"version\": "),
        "{what}"
    );
    let end = out.find("\n  },\n").expect("the fuzzynav object closes");
    assert!(
        out[end..].starts_with("\n  },\n  \"scenario_sha256\": \""),
        "{what}"
    );
}

#[test]
fn every_json_output_names_the_build_and_the_scenarios_hash() {
    let dir = temp_dir("all");
    let show = ok(&["show", "paper-dynamic"]);
    let want = sha256sum(show.as_bytes());
    // The same document with other spacing hashes the same: the hash is of
    // the document as `show` prints it.
    let doc: Value = serde_json::from_str(&show).unwrap();
    let file = dir.join("compact.json");
    std::fs::write(&file, doc.to_string()).unwrap();
    let f = file.to_str().unwrap();
    let tuned = dir.join("tuned.json");
    let shard = dir.join("shard.json");
    std::fs::write(
        &shard,
        ok(&[
            "batch",
            "--scenario",
            f,
            "--episodes",
            "2",
            "--shard",
            "1/1",
        ]),
    )
    .unwrap();
    let outputs = [
        ("run", ok(&["run", f])),
        ("batch", ok(&["batch", "--scenario", f, "--episodes", "2"])),
        ("merge", ok(&["merge", shard.to_str().unwrap()])),
        (
            "tune",
            ok(&[
                "tune",
                f,
                "--seed",
                "1",
                "--episodes",
                "2",
                "--budget",
                "2",
                "--out",
                tuned.to_str().unwrap(),
            ]),
        ),
        (
            "sweep",
            ok(&[
                "sweep",
                f,
                "--set",
                "saturation.boundary=0.4",
                "--seed",
                "1",
                "--episodes",
                "2",
            ]),
        ),
    ];
    let mut builds = Vec::new();
    for (what, out) in &outputs {
        let v: Value = serde_json::from_str(out).unwrap();
        builds.push(check_build(&v, what));
        check_first_keys(out, what);
        assert_eq!(v["scenario_sha256"], want.as_str(), "{what}");
    }
    assert!(builds.windows(2).all(|w| w[0] == w[1]), "one build");
    // The shard carries it too, and merge prints the batch's bytes.
    assert_eq!(outputs[1].1, outputs[2].1);

    // --version names the same commit.
    let out = Command::new(common::BIN).arg("--version").output().unwrap();
    let line = String::from_utf8(out.stdout).unwrap();
    let version = env!("CARGO_PKG_VERSION");
    match &builds[0]["commit"] {
        Value::String(c) => assert_eq!(line, format!("fuzzynav {version} (commit {c})\n")),
        _ => assert_eq!(
            line,
            format!("fuzzynav {version} (commit unknown: not built from a git checkout)\n")
        ),
    }
}

#[test]
fn the_tuned_scenario_is_named_after_its_start() {
    let dir = temp_dir("tuned");
    let out = dir.join("t.json");
    ok(&[
        "tune",
        "crossing",
        "--seed",
        "1",
        "--episodes",
        "2",
        "--budget",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(s["name"], "crossing-tuned");
}

#[test]
fn the_licences_and_the_citation_are_at_the_top() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mit = std::fs::read_to_string(root.join("LICENSE-MIT")).unwrap();
    assert!(mit.contains("Permission is hereby granted, free of charge"));
    let apache = std::fs::read_to_string(root.join("LICENSE-APACHE")).unwrap();
    assert!(apache.contains("Apache License") && apache.contains("Version 2.0, January 2004"));
    let cff = std::fs::read_to_string(root.join("CITATION.cff")).unwrap();
    assert!(cff.starts_with("cff-version: 1.2.0"));
    assert!(cff.contains(&format!("version: {}", env!("CARGO_PKG_VERSION"))));
    let workspace = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    assert!(workspace.contains("license = \"MIT OR Apache-2.0\""));
}
