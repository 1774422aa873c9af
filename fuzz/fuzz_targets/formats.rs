//! Fuzz target: arbitrary bytes → both controller-file parsers (MATLAB .fis,
//! fuzzylite .fll) and, for what they accept, their writers.
//!
//! Whatever the input, nothing may panic, and:
//! - every refusal is one line naming a line number ≥ 1 that exists (at most
//!   one past the file's last line);
//! - every model a parser accepts prints (in its own format and in the other)
//!   as a file that parses again to the same sets, constants and rules (a
//!   Gaussian width within one ulp: σ·√2 cannot reach every double), and
//!   printing that again gives the same bytes;
//! - every file `import_into` accepts gives a valid scenario whose export
//!   imports back, and whose controller evaluates to a finite ω within
//!   ±omega_max across [−π/2, π/2].
#![no_main]

use fuzzynav::scenario::preset;
use fuzzynav_formats::model::{Model, Membership};
use fuzzynav_formats::{export, import_into, Format};
use libfuzzer_sys::fuzz_target;

fn ulps(a: f64, b: f64) -> u64 {
    (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
}

fn same_shape(a: &Membership, b: &Membership) -> bool {
    match (a, b) {
        (Membership::Gaussian { center: c1, width: w1 }, Membership::Gaussian { center: c2, width: w2 }) => {
            c1 == c2 && ulps(*w1, *w2) <= 1
        }
        _ => a == b,
    }
}

fn same_model(a: &Model, b: &Model) -> bool {
    a.sets.len() == b.sets.len()
        && a.sets.iter().zip(&b.sets).all(|(x, y)| same_shape(&x.shape, &y.shape))
        && a.consequents.iter().map(|c| c.value).eq(b.consequents.iter().map(|c| c.value))
        && a.rules == b.rules
        && a.input.range == b.input.range
        && a.output.range == b.output.range
}

fn check_error(e: &fuzzynav_formats::Error, lines: usize) {
    let s = e.to_string();
    assert!(!s.contains('\n') && !s.contains('\r'), "multi-line error: {s:?}");
    assert!(e.line >= 1 && e.line <= lines + 1, "line {} of {lines}: {s}", e.line);
}

fuzz_target!(|data: &[u8]| {
    let lines = 1 + data.iter().filter(|&&b| b == b'\n' || b == b'\r').count();
    if let Ok(text) = std::str::from_utf8(data) {
        for f in [Format::Fis, Format::Fll] {
            match f.parse(text) {
                Err(e) => check_error(&e, lines),
                Ok((m, _)) => {
                    for g in [Format::Fis, Format::Fll] {
                        let t1 = g.write(&m);
                        let (m1, w1) = g.parse(&t1).unwrap_or_else(|e| panic!("own {g:?} output refused: {e}\n{t1}"));
                        assert!(w1.is_empty(), "{w1:?}");
                        assert!(same_model(&m, &m1), "{g:?} round trip changed the model:\n{t1}");
                        let t2 = g.write(&m1);
                        let (m2, _) = g.parse(&t2).expect("second round");
                        assert_eq!(g.write(&m2), t2, "{g:?} output is not a fixed point");
                    }
                }
            }
        }
    }
    let base = preset("paper-static").expect("preset");
    for name in ["x.fis", "x.fll", "x"] {
        match import_into(data, name, &base) {
            Err(e) => check_error(&e, lines),
            Ok(imp) => {
                imp.scenario.validate().expect("imported scenario validates");
                for f in [Format::Fis, Format::Fll] {
                    let t = export(&imp.scenario, f);
                    let back = import_into(t.as_bytes(), &format!("y.{}", f.extension()), &base)
                        .unwrap_or_else(|e| panic!("own export refused: {e}\n{t}"));
                    assert_eq!(export(&back.scenario, f), t, "export is not a fixed point");
                }
                let c = imp.scenario.controller(fuzzynav::ControllerKind::Fuzzy);
                let w = imp.scenario.robot.omega_max;
                for k in 0..=64 {
                    let e = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / 64.0;
                    let o = c.omega(e, w);
                    assert!(o.is_finite() && o.abs() <= w, "ω({e}) = {o}");
                }
            }
        }
    }
});
