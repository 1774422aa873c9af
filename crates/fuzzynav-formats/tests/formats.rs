//! The formats' contract (spec §10): golden files per shape, round trips
//! and both FLL dialects alike. Evaluations against MATLAB's and fuzzylite's
//! formulas are in `evaluations.rs`, refusals and warnings in `refusals.rs`.

use fuzzynav::scenario::preset;
use fuzzynav::{FuzzySet, Membership, Scenario};
use fuzzynav_formats::model::{Constant, Model, Rule, Set, Variable};
use fuzzynav_formats::{export, import_into, Format};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, PI, SQRT_2};

mod common;
use common::{base, data, import, read, refused, Lcg};

fn set(label: &str, shape: Membership) -> Set {
    Set {
        label: label.into(),
        shape,
    }
}

fn constant(label: &str, value: f64) -> Constant {
    Constant {
        label: label.into(),
        value,
    }
}

fn model(name: &str, sets: Vec<Set>, consequents: Vec<Constant>, rules: Vec<Rule>) -> Model {
    let n = sets.len();
    Model {
        name: name.into(),
        input: Variable {
            name: "e".into(),
            range: (-FRAC_PI_2, FRAC_PI_2),
            lock: None,
        },
        output: Variable {
            name: "omega".into(),
            range: (-0.3, 0.3),
            lock: None,
        },
        sets,
        consequents,
        rules,
        set_lines: vec![0; n],
    }
}

/// "Set i → consequent i, weight 1" for every i.
fn identity(n: usize) -> Vec<Rule> {
    rules(&(0..n).map(|i| (i, i, 1.0)).collect::<Vec<_>>())
}

/// The core's shapes, one line each in the tables below.
fn gaussian(center: f64, width: f64) -> Membership {
    Membership::Gaussian { center, width }
}

fn triangle(a: f64, b: f64, c: f64) -> Membership {
    Membership::Triangle { a, b, c }
}

fn trapezoid(a: f64, b: f64, c: f64, d: f64) -> Membership {
    Membership::Trapezoid { a, b, c, d }
}

fn bell(center: f64, width: f64, slope: f64) -> Membership {
    Membership::Bell {
        center,
        width,
        slope,
    }
}

/// Rules from rows `(set, consequent, weight)`.
fn rules(rows: &[(usize, usize, f64)]) -> Vec<Rule> {
    rows.iter()
        .map(|&(set, consequent, weight)| Rule {
            set,
            consequent,
            weight,
        })
        .collect()
}

/// One controller per shape (and the rules a rule table can express), the
/// golden files' content: a row a shape, its sets, its constants and its
/// rules.
fn golden_models() -> Vec<(&'static str, Model)> {
    let h = FRAC_PI_2;
    vec![
        (
            "gaussian",
            model(
                "gaussian",
                vec![
                    set("N", gaussian(-FRAC_PI_3, PI / 12.0)),
                    set("Z", gaussian(0.0, 0.3)),
                    set("P", gaussian(FRAC_PI_3, PI / 12.0)),
                ],
                vec![constant("N", -0.3), constant("Z", 0.0), constant("P", 0.3)],
                identity(3),
            ),
        ),
        (
            "triangle",
            model(
                "triangle",
                vec![
                    // a = b: a left shoulder, μ(a) = 1.
                    set("N", triangle(-h, -h, 0.0)),
                    set("Z", triangle(-0.5, 0.0, 0.5)),
                    set("P", triangle(0.0, h, h)),
                ],
                vec![
                    constant("y1", -0.25),
                    constant("y2", 0.25),
                    constant("y3", 0.0),
                ],
                rules(&[(0, 0, 1.0), (1, 2, 0.5), (2, 1, 1.0)]),
            ),
        ),
        (
            "trapezoid",
            model(
                "trapezoid",
                vec![
                    set("N", trapezoid(-2.0, -h, -0.7, -0.1)),
                    set("Z", trapezoid(-0.4, -0.1, 0.1, 0.4)),
                    set("P", trapezoid(0.1, 0.7, h, 2.0)),
                ],
                vec![constant("N", -0.2), constant("Z", 0.0), constant("P", 0.2)],
                identity(3),
            ),
        ),
        (
            "bell",
            model(
                "bell",
                vec![
                    set("N", bell(-1.0, 0.4, 2.5)),
                    set("Z", bell(0.0, 0.25, 1.0)),
                    set("P", bell(1.0, 0.4, 2.5)),
                ],
                vec![
                    constant("y1", -0.3),
                    constant("y2", 0.0),
                    constant("y3", 0.3),
                ],
                rules(&[
                    (0, 0, 0.75),
                    (1, 1, 1.0),
                    (2, 2, 0.75),
                    // A second rule to the same consequent: Σ over rules.
                    (1, 2, 0.125),
                ]),
            ),
        ),
    ]
}

/// The writers print exactly the golden files, and the parsers read them
/// back to the same model. `FUZZYNAV_BLESS=1` rewrites the files.
#[test]
fn golden_files_per_shape() {
    for (name, m) in golden_models() {
        for f in [Format::Fis, Format::Fll] {
            let file = format!("golden/{name}.{}", f.extension());
            let text = f.write(&m);
            if std::env::var_os("FUZZYNAV_BLESS").is_some() {
                std::fs::write(data(&file), &text).unwrap();
            }
            let golden = String::from_utf8(read(&file)).unwrap();
            assert_eq!(text, golden, "{file}: the writer's output changed");
            let (back, warnings) = f.parse(&golden).unwrap_or_else(|e| panic!("{file}: {e}"));
            assert!(warnings.is_empty(), "{file}: {warnings:?}");
            assert_eq!(back.sets, m.sets, "{file}");
            assert_eq!(back.consequents, m.consequents, "{file}");
            assert_eq!(back.rules, m.rules, "{file}");
            assert_eq!(back.input.range, m.input.range, "{file}");
        }
    }
}

/// Gaussians are written with σ = width/√2 (MATLAB: `[σ c]`, fuzzylite:
/// `c σ`).
#[test]
fn gaussian_sigma_is_width_over_sqrt2() {
    let fis = String::from_utf8(read("golden/gaussian.fis")).unwrap();
    let sigma = (PI / 12.0) / SQRT_2;
    assert!(
        fis.contains(&format!("MF1='N':'gaussmf',[{sigma} {}]", -FRAC_PI_3)),
        "{fis}"
    );
    let fll = String::from_utf8(read("golden/gaussian.fll")).unwrap();
    assert!(
        fll.contains(&format!("term: N Gaussian {} {sigma}", -FRAC_PI_3)),
        "{fll}"
    );
}

/// The playground's export of each golden file's controller is the golden
/// file itself, byte for byte: the goldens are what the playground writes.
#[test]
fn golden_files_are_the_playgrounds_exports() {
    for (name, _) in golden_models() {
        for f in [Format::Fis, Format::Fll] {
            let file = format!("golden/{name}.{}", f.extension());
            let mut into = base();
            into.name = name.into();
            let got =
                import_into(&read(&file), &file, &into).unwrap_or_else(|e| panic!("{file}: {e}"));
            assert!(got.warnings.is_empty(), "{file}: {:?}", got.warnings);
            assert_eq!(
                export(&got.scenario, f),
                String::from_utf8(read(&file)).unwrap(),
                "{file}"
            );
            // Shapes or explicit rules make it a version 2 document.
            assert_eq!(
                got.scenario.version,
                if name == "gaussian" { 1 } else { 2 },
                "{file}"
            );
        }
    }
}

fn random_membership(rng: &mut Lcg, wide: bool) -> Membership {
    let c = (rng.next() - 0.5) * 4.0;
    let w = 1e-3 + rng.next() * if wide { 1e3 } else { 1.0 };
    let mut v = [
        c,
        c + rng.next(),
        c + 2.0 * rng.next(),
        c + 3.0 * rng.next(),
    ];
    v.sort_by(f64::total_cmp);
    match (rng.next() * 4.0) as u32 {
        0 => Membership::Gaussian {
            center: c,
            width: w,
        },
        1 => Membership::Triangle {
            a: v[0],
            b: v[1],
            c: v[3],
        },
        2 => Membership::Trapezoid {
            a: v[0],
            b: v[1],
            c: v[2],
            d: v[3],
        },
        _ => Membership::Bell {
            center: c,
            width: w,
            slope: 0.1 + rng.next() * 10.0,
        },
    }
}

fn same_width(a: f64, b: f64) -> bool {
    (a.to_bits() as i64 - b.to_bits() as i64).abs() <= 1
}

/// Scenario → FIS/FLL → scenario is the identity for every preset and for
/// 600 random controllers of every shape, half with explicit weighted rules:
/// bit for bit, except a Gaussian width that no σ = width/√2 can reproduce,
/// which comes back within one ulp; and the re-imported scenario exports
/// the very same file.
#[test]
fn scenario_round_trips() {
    let mut docs: Vec<Scenario> = fuzzynav::scenario::PRESETS
        .iter()
        .map(|(n, _)| preset(n).unwrap())
        .collect();
    let mut rng = Lcg(9);
    for k in 0..600 {
        let mut s = base();
        let n = 1 + (rng.next() * 32.0) as usize;
        s.fuzzy.sets = (0..n)
            .map(|i| FuzzySet {
                label: format!("s{i}"),
                membership: random_membership(&mut rng, k % 2 == 0),
            })
            .collect();
        if k % 2 == 0 {
            s.fuzzy.consequents = (0..n).map(|_| (rng.next() - 0.5) * 0.6).collect();
        } else {
            let m = 1 + (rng.next() * 32.0) as usize;
            s.fuzzy.consequents = (0..m).map(|_| (rng.next() - 0.5) * 0.6).collect();
            let r = 1 + (rng.next() * 64.0) as usize;
            s.fuzzy.rules = Some(
                (0..r)
                    .map(|_| fuzzynav::Rule {
                        set: (rng.next() * n as f64) as usize,
                        consequent: (rng.next() * m as f64) as usize,
                        weight: if rng.next() < 0.5 { 1.0 } else { rng.next() },
                    })
                    .collect(),
            );
        }
        s.raise_version();
        s.validate()
            .unwrap_or_else(|e| panic!("random controller {k}: {e}"));
        docs.push(s);
    }
    let (mut exact, mut gaussians) = (0usize, 0usize);
    for s in &docs {
        for f in [Format::Fis, Format::Fll] {
            let text = export(s, f);
            let back = import_into(text.as_bytes(), &format!("x.{}", f.extension()), s)
                .unwrap_or_else(|e| panic!("{}: {e}\n{text}", s.name));
            let (a, b) = (&back.scenario.fuzzy, &s.fuzzy);
            assert_eq!(a.consequents, b.consequents, "{} via {f:?}", s.name);
            assert_eq!(a.rules, b.rules, "{} via {f:?}", s.name);
            assert_eq!(back.scenario.version, s.version);
            for (x, y) in a.sets.iter().zip(&b.sets) {
                assert_eq!(x.label, y.label);
                match (x.membership, y.membership) {
                    (
                        Membership::Gaussian {
                            center: c1,
                            width: w1,
                        },
                        Membership::Gaussian {
                            center: c2,
                            width: w2,
                        },
                    ) => {
                        // σ·√2 cannot reach every double (√2 > 1 spreads a
                        // binade): when no σ gives the width back, one ulp.
                        assert_eq!(c1, c2);
                        assert!(
                            same_width(w1, w2),
                            "{} via {f:?}: width {w2} became {w1}",
                            s.name
                        );
                        exact += usize::from(w1 == w2);
                        gaussians += 1;
                    }
                    (p, q) => assert_eq!(p, q, "{} via {f:?}", s.name),
                }
            }
            assert!(back.warnings.is_empty(), "{:?}", back.warnings);
            assert_eq!(export(&back.scenario, f), text);
        }
    }
    eprintln!("Gaussian widths back bit for bit: {exact} of {gaussians}");
    assert!(exact * 10 > gaussians * 6, "{exact} of {gaussians}");
}

/// FIS → scenario → FIS (and FLL likewise): a file not in our writer's
/// layout reads to a scenario whose export reads to the same scenario.
#[test]
fn file_round_trips() {
    for name in [
        "matlab-style.fis",
        "fuzzylite-export.fis",
        "fuzzylite5.fll",
        "fuzzylite6.fll",
    ] {
        let first = import(&read(name), name).unwrap_or_else(|e| panic!("{name}: {e}"));
        for f in [Format::Fis, Format::Fll] {
            let text = export(&first.scenario, f);
            let again = import_into(
                text.as_bytes(),
                &format!("x.{}", f.extension()),
                &first.scenario,
            )
            .unwrap();
            assert_eq!(
                again.scenario.fuzzy, first.scenario.fuzzy,
                "{name} via {f:?}"
            );
        }
    }
}

/// Both dialects and both formats of the same controller read alike.
#[test]
fn dialects_read_alike() {
    let a = import(&read("fuzzylite5.fll"), "fuzzylite5.fll")
        .unwrap()
        .scenario
        .fuzzy;
    let b = import(&read("fuzzylite6.fll"), "fuzzylite6.fll")
        .unwrap()
        .scenario
        .fuzzy;
    let c = import(&read("fuzzylite-export.fis"), "fuzzylite-export.fis")
        .unwrap()
        .scenario
        .fuzzy;
    assert_eq!(a, b);
    // FIS labels the same sets the same way; the numbers are the same text.
    assert_eq!(a, c);
}

/// MATLAB's verbose and symbolic rule texts read like the indexed form.
#[test]
fn verbose_and_symbolic_rules_read_like_indexed_ones() {
    let indexed = import(&read("fuzzylite-export.fis"), "a.fis")
        .unwrap()
        .scenario;
    let src = String::from_utf8(read("fuzzylite-export.fis")).unwrap();
    let verbose = src
        .replace(
            "1.000 , 1.000 (1.000) : 1",
            "If (e is N) then (omega is left) (1)",
        )
        .replace("2.000 , 2.000 (1.000) : 1", "if e is Z then omega is zero")
        .replace("3.000 , 3.000 (1.000) : 1", "(e==P) => (omega=right) (1)");
    let got = import(verbose.as_bytes(), "b.fis").unwrap().scenario;
    assert_eq!(got, indexed);
    let weighted = src.replace("3.000 , 3.000 (1.000) : 1", "(e==P) => (omega=right) (0.5)");
    let got = import(weighted.as_bytes(), "c.fis").unwrap().scenario;
    assert_eq!(got.fuzzy.rules.as_ref().map(|r| r[2].weight), Some(0.5));
    refused(
        "an output MF not defined",
        src.replace("3.000 , 3.000 (1.000) : 1", "(e==P) => (omega=nowhere) (1)")
            .as_bytes(),
        "d.fis",
        42,
        "output MF \"nowhere\", which is not defined",
    );
    refused(
        "an `or` in a symbolic rule",
        src.replace(
            "3.000 , 3.000 (1.000) : 1",
            "(e==P) | (e==N) => (omega=right) (1)",
        )
        .as_bytes(),
        "d.fis",
        42,
        "`and`/`or`",
    );
}

/// Found by the `formats` fuzz target (crash-6531433c…): a set label that is
/// not a safe name (`^`) gave its implicit consequent another name on the
/// second export than on the first. Export must be a fixed point.
#[test]
fn fuzz_regression_unsafe_label_exports_stably() {
    let src = String::from_utf8(read("golden/gaussian.fis"))
        .unwrap()
        .replace("MF1='N':'gaussmf'", "MF1='^':'gaussmf'");
    let first = import(src.as_bytes(), "x.fis").unwrap().scenario;
    for f in [Format::Fis, Format::Fll] {
        let t1 = export(&first, f);
        let again = import_into(t1.as_bytes(), &format!("x.{}", f.extension()), &base())
            .unwrap()
            .scenario;
        assert_eq!(export(&again, f), t1, "{f:?}");
        assert!(t1.contains("mf1"), "{t1}");
    }
}

/// MATLAB users write ranges and parameters as multiples of π; the file
/// means the same numbers written out (the import refused `pi` before).
#[test]
fn fis_numbers_may_be_simple_multiples_of_pi() {
    let text = String::from_utf8(read("matlab-style.fis")).unwrap();
    let with_pi = text
        .replace("Range=[-1.5708 1.5708]", "Range=[-pi/2 pi/2]")
        .replace("[0.4 -1.0472]", "[0.4 -pi/3]")
        .replace("[0.4 1.0472]", "[0.4 1*pi/3]");
    let written = text
        .replace(
            "Range=[-1.5708 1.5708]",
            &format!("Range=[{} {}]", -FRAC_PI_2, FRAC_PI_2),
        )
        .replace("[0.4 -1.0472]", &format!("[0.4 {}]", -PI / 3.0))
        .replace("[0.4 1.0472]", &format!("[0.4 {}]", PI / 3.0));
    let a = import(with_pi.as_bytes(), "pi.fis").unwrap();
    let b = import(written.as_bytes(), "pi.fis").unwrap();
    assert_eq!(a.scenario.fuzzy, b.scenario.fuzzy);
    // A range of exactly ±π/2 is the universe: no range warning.
    assert!(
        a.warnings
            .iter()
            .all(|w| !w.message.contains("input range")),
        "{:?}",
        a.warnings
    );
    // Anything else than k*pi/n is still refused, naming the line.
    let bad = text.replace("Range=[-1.5708 1.5708]", "Range=[-pi/2 sqrt(2)]");
    let line = bad.lines().position(|l| l.contains("sqrt")).unwrap() + 1;
    let e = import(bad.as_bytes(), "bad.fis").unwrap_err();
    assert!(e.starts_with(&format!("{line}: ")), "{e}");
}
