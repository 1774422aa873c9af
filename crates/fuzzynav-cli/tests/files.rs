//! `fuzzynav import` and `fuzzynav export` (spec §10), through the real
//! binary: stdout, stderr and exit statuses.

use std::process::Output;

mod common;
use common::fuzzynav;

fn data(name: &str) -> String {
    common::crate_file("../fuzzynav-formats/tests/data", name)
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

fn tmp(name: &str, bytes: &[u8]) -> String {
    let dir = std::env::temp_dir().join(format!("fuzzynav-cli-files-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p.to_string_lossy().into_owned()
}

#[test]
fn export_then_import_gives_the_scenario_back() {
    for preset in ["paper-static", "paper-dynamic", "blind-spot"] {
        let show = fuzzynav(&["show", preset]);
        for format in ["fis", "fll"] {
            let out = fuzzynav(&["export", preset, "--format", format]);
            assert!(out.status.success(), "{}", stderr(&out));
            assert!(out.stderr.is_empty());
            let file = tmp(&format!("{preset}.{format}"), &out.stdout);
            let back = fuzzynav(&["import", &file, "--into", preset]);
            assert!(back.status.success(), "{}", stderr(&back));
            assert_eq!(stdout(&back), stdout(&show), "{preset} via {format}");
        }
    }
}

#[test]
fn import_replaces_only_fuzzy_of_the_into_scenario() {
    let out = fuzzynav(&["import", &data("fuzzylite6.fll"), "--into", "paper-dynamic"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let got: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut want: serde_json::Value =
        serde_json::from_slice(&fuzzynav(&["show", "paper-dynamic"]).stdout).unwrap();
    assert_eq!(got["fuzzy"]["sets"][0]["label"], "N");
    assert_eq!(
        got["fuzzy"]["consequents"],
        serde_json::json!([-0.25, 0.0, 0.25])
    );
    want["fuzzy"] = got["fuzzy"].clone();
    assert_eq!(got, want);
    // Default --into: paper-static.
    let d = fuzzynav(&["import", &data("fuzzylite6.fll")]);
    let d: serde_json::Value = serde_json::from_slice(&d.stdout).unwrap();
    assert_eq!(d["name"], "paper-static");
}

#[test]
fn warnings_go_to_stderr_and_the_import_succeeds() {
    let text = std::fs::read_to_string(data("fuzzylite6.fll"))
        .unwrap()
        .replace("range: -1.571 1.571", "range: 0 1");
    let file = tmp("range.fll", text.as_bytes());
    let out = fuzzynav(&["import", &file]);
    assert!(out.status.success());
    let err = stderr(&out);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("warning: the input range [0, 1] is not [−π/2, π/2]"),
        "{err}"
    );
    serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap();
}

#[test]
fn bad_files_give_one_error_line_and_status_1() {
    let mamdani = std::fs::read_to_string(data("fuzzylite-export.fis"))
        .unwrap()
        .replace("'sugeno'", "'mamdani'");
    let cases: Vec<(String, &str)> = vec![
        (tmp("empty.fis", b""), "error: 1: the file is empty\n"),
        (
            tmp("mamdani.fis", mamdani.as_bytes()),
            "error: 7: Type 'mamdani' is unsupported",
        ),
        (
            tmp("bin.fll", b"Engine: x\n\x00\x01\x02"),
            "error: 2: binary data",
        ),
        (
            tmp("big.fis", &vec![b'%'; 3 << 20]),
            "error: the file is larger than 1 MiB (1048576 bytes): not a controller file\n",
        ),
        (
            "/nonexistent/x.fis".into(),
            "error: cannot read /nonexistent/x.fis",
        ),
    ];
    for (file, want) in cases {
        let out = fuzzynav(&["import", &file]);
        assert_eq!(out.status.code(), Some(1), "{file}");
        let err = stderr(&out);
        assert!(err.starts_with(want), "{file}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(out.stdout.is_empty());
    }
    let out = fuzzynav(&[
        "import",
        &data("fuzzylite6.fll"),
        "--into",
        "no-such-preset",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).starts_with("error: no-such-preset: no such file, nor a preset name"));
}

#[test]
fn bad_arguments_give_usage_and_status_2() {
    for args in [
        vec!["export", "paper-static", "--format", "xml"],
        vec!["export", "paper-static"],
        vec!["import"],
    ] {
        let out = fuzzynav(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(stderr(&out).contains("--help"), "{args:?}");
    }
    let out = fuzzynav(&["export", "nope", "--format", "fis"]);
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn help_says_how_sigma_maps() {
    let out = fuzzynav(&["import", "--help"]);
    assert!(stdout(&out).contains("width = σ·√2"));
    let out = fuzzynav(&["export", "--help"]);
    assert!(stdout(&out).contains("σ = width/√2"));
}
