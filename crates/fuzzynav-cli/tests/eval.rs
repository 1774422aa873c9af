//! `fuzzynav eval` (spec §16), through the real binary: CSV in on stdin,
//! CSV out on stdout, one `error: …` line and exit status 1 on bad input.

use std::process::Output;

mod common;
use common::ok;

fn fixture(name: &str) -> String {
    common::crate_file("../fuzzynav-engine/tests/fixtures", name)
}

fn eval(file: &str, stdin: &str) -> Output {
    common::with_stdin(&["eval", file], stdin)
}

fn text(b: &[u8]) -> String {
    String::from_utf8(b.to_vec()).unwrap()
}

#[test]
fn an_fll_file_is_evaluated_row_by_row_with_the_inputs_in_any_order() {
    let out = eval(
        &fixture("hybrid.fll"),
        "food,ignored,service\n5,0,5\n\n9,0,10\nnan,nan,nan\n",
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    let rows: Vec<&str> = s.lines().collect();
    assert_eq!(rows[0], "mTip,tsTip,mood");
    assert_eq!(rows.len(), 4, "{s}");
    // A good service, fair food: the Takagi-Sugeno tip is nearly "average".
    let first: Vec<f64> = rows[1].split(',').map(|v| v.parse().unwrap()).collect();
    assert!((first[1] - 15.0).abs() < 0.1, "{s}");
    let high: Vec<f64> = rows[2].split(',').map(|v| v.parse().unwrap()).collect();
    assert!(high[0] > first[0], "a better service tips more: {s}");
    // NaN inputs: nothing fires, and NaN is spelled `nan`.
    assert_eq!(rows[3], "nan,nan,nan");
}

#[test]
fn a_fis_file_and_a_scenario_evaluate_too() {
    let out = eval(&fixture("sugeno.fis"), "e,d\n0,1\n");
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stdout).starts_with("omega\n"));
    // A scenario: its fuzzy controller as its robot runs it (e → omega),
    // the same numbers as `surface`'s fuzzy column.
    let surface = ok(&[
        "surface",
        "paper-static",
        "--from",
        "-2",
        "--to",
        "2",
        "--samples",
        "5",
    ]);
    let mut csv = String::from("e\n");
    let mut want = Vec::new();
    for l in surface.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        csv.push_str(f[0]);
        csv.push('\n');
        want.push(f[1].parse::<f64>().unwrap());
    }
    let out = eval("paper-static", &csv);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    let got: Vec<f64> = s.lines().skip(1).map(|v| v.parse().unwrap()).collect();
    assert_eq!(s.lines().next(), Some("omega"));
    assert_eq!(got, want);
}

#[test]
fn bad_input_is_refused_in_one_line_naming_it() {
    let f = fixture("hybrid.fll");
    for (stdin, want) in [
        ("service,food\n1,2\n", "does not name input \"ignored\""),
        ("service,food,ignored,tip\n", "\"tip\" is not an input"),
        ("service,food,service\n", "named twice"),
        (
            "service,food,ignored\n1,2\n",
            "stdin line 2: expected 3 values, got 2",
        ),
        (
            "service,food,ignored\n1,x,2\n",
            "stdin line 2: food: expected a number",
        ),
        ("", "stdin is empty"),
    ] {
        let out = eval(&f, stdin);
        assert_eq!(out.status.code(), Some(1), "{stdin:?}");
        let e = text(&out.stderr);
        assert_eq!(e.lines().count(), 1, "{e}");
        assert!(
            e.starts_with("error: ") && e.contains(want),
            "{stdin:?}: {e}"
        );
    }
    // A file it cannot run: `error: LINE: …` naming the feature.
    let dir = std::env::temp_dir().join(format!("fuzzynav-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join("function.fll");
    let src = std::fs::read_to_string(&f).unwrap().replacen(
        "  term: poor Gaussian 0.0 1.5",
        "  term: poor Function 1 - x",
        1,
    );
    let line = src.lines().position(|l| l.contains("Function")).unwrap() + 1;
    std::fs::write(&p, src).unwrap();
    let out = eval(p.to_str().unwrap(), "service\n");
    assert_eq!(out.status.code(), Some(1));
    let e = text(&out.stderr);
    assert!(
        e.starts_with(&format!("error: {line}: term poor: the term type Function")),
        "{e}"
    );
}
