//! The formats' contract (spec §10): golden files per shape, round trips,
//! evaluations against formulas written here from MATLAB's and fuzzylite's
//! definitions (not the engine's), both FLL dialects alike, and hostile
//! files refused with their line.

use fuzzynav::scenario::preset;
use fuzzynav::{FuzzySet, Membership, Scenario};
use fuzzynav_formats::model::{Constant, Model, Rule, Set, Variable};
use fuzzynav_formats::{export, import_into, Format};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, PI, SQRT_2};
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn read(name: &str) -> Vec<u8> {
    std::fs::read(data(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn base() -> Scenario {
    preset("paper-static").expect("preset")
}

fn import(bytes: &[u8], name: &str) -> Result<fuzzynav_formats::Imported, String> {
    import_into(bytes, name, &base()).map_err(|e| e.to_string())
}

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

/// Pseudo-random controllers (a fixed LCG, so failures reproduce).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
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

/// Evaluations of the non-Gaussian golden files against MATLAB's and
/// fuzzylite's definitions (trimf, trapmf, gbellmf; Σwμz/Σwμ over rules),
/// with the numbers as the files print them.
#[test]
fn evaluations_of_every_shape_match_the_definitions() {
    fn tri(x: f64, a: f64, b: f64, c: f64) -> f64 {
        if x < a || x > c {
            0.0
        } else if x == b {
            1.0
        } else if x < b {
            (x - a) / (b - a)
        } else {
            (c - x) / (c - b)
        }
    }
    fn trap(x: f64, a: f64, b: f64, c: f64, d: f64) -> f64 {
        if x < a || x > d {
            0.0
        } else if x < b {
            (x - a) / (b - a)
        } else if x <= c {
            1.0
        } else {
            (d - x) / (d - c)
        }
    }
    // MATLAB's gbellmf(x, [a b c]): width a, slope b, centre c.
    fn gbell(x: f64, a: f64, b: f64, c: f64) -> f64 {
        1.0 / (1.0 + ((x - c) / a).abs().powf(2.0 * b))
    }
    let avg = |terms: &[(f64, f64)]| {
        let den: f64 = terms.iter().map(|t| t.0).sum();
        terms.iter().map(|t| t.0 * t.1).sum::<f64>() / den
    };
    let h = FRAC_PI_2;
    for k in 0..=400 {
        let e = -h + PI * k as f64 / 400.0;
        let cases: [(&str, f64); 3] = [
            (
                "triangle",
                avg(&[
                    (tri(e, -h, -h, 0.0), -0.25),
                    (0.5 * tri(e, -0.5, 0.0, 0.5), 0.0),
                    (tri(e, 0.0, h, h), 0.25),
                ]),
            ),
            (
                "trapezoid",
                avg(&[
                    (trap(e, -2.0, -h, -0.7, -0.1), -0.2),
                    (trap(e, -0.4, -0.1, 0.1, 0.4), 0.0),
                    (trap(e, 0.1, 0.7, h, 2.0), 0.2),
                ]),
            ),
            (
                "bell",
                avg(&[
                    (0.75 * gbell(e, 0.4, 2.5, -1.0), -0.3),
                    (gbell(e, 0.25, 1.0, 0.0), 0.0),
                    (0.75 * gbell(e, 0.4, 2.5, 1.0), 0.3),
                    (0.125 * gbell(e, 0.25, 1.0, 0.0), 0.3),
                ]),
            ),
        ];
        for (name, want) in cases {
            if !want.is_finite() {
                continue; // no rule fires: the playground's fallback, not Eq. 9
            }
            for f in ["fis", "fll"] {
                let file = format!("golden/{name}.{f}");
                let s = import(&read(&file), &file).unwrap().scenario;
                let got = s.fuzzy.output(e);
                assert!(
                    (got - want).abs() <= 1e-12,
                    "{file} at e = {e}: engine {got}, formula {want}"
                );
            }
        }
    }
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

/// MATLAB's gaussmf, `exp(−(x − c)²/(2σ²))`, with σ and c as written in the
/// file, and the weighted average Σwμz/Σwμ: written from MATLAB's
/// documentation, not from the engine.
fn matlab_sugeno(e: f64, mfs: &[(f64, f64)], z: &[f64]) -> f64 {
    let mut num = 0.0;
    let mut den = 0.0;
    for ((sigma, c), z) in mfs.iter().zip(z) {
        let mu = (-(e - c) * (e - c) / (2.0 * sigma * sigma)).exp();
        num += mu * z;
        den += mu;
    }
    num / den
}

#[test]
// The numbers are the file's, as written (1.0472, not π/3).
#[allow(clippy::approx_constant)]
fn evaluations_match_matlab_formula() {
    let imported = import(&read("matlab-style.fis"), "matlab-style.fis").unwrap();
    let f = &imported.scenario.fuzzy;
    let mfs = [(0.4, -1.0472), (0.25, 0.0), (0.4, 1.0472)];
    let z = [-0.25, 0.0, 0.25];
    for k in 0..=200 {
        let e = -FRAC_PI_2 + PI * k as f64 / 200.0;
        let want = matlab_sugeno(e, &mfs, &z);
        let got = f.output(e);
        assert!(
            (got - want).abs() <= 1e-12,
            "e = {e}: engine {got}, formula {want}"
        );
    }
    // One point by hand: at e = 0 only symmetry matters, ω = 0.
    assert_eq!(f.output(0.0).abs(), 0.0);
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

#[test]
fn input_range_other_than_half_pi_warns_and_is_not_rescaled() {
    let src = String::from_utf8(read("fuzzylite6.fll"))
        .unwrap()
        .replace("range: -1.571 1.571", "range: 0 10");
    let got = import(src.as_bytes(), "x.fll").unwrap();
    assert_eq!(got.warnings.len(), 1, "{:?}", got.warnings);
    let w = got.warnings[0].to_string();
    assert!(
        w.contains("[0, 10] is not [−π/2, π/2]") && w.contains("unscaled"),
        "{w}"
    );
    assert_eq!(got.scenario.fuzzy.sets[0].membership.center(), -1.047);
    // ±1.5708 (4 decimals) is the playground's range: no warning.
    let ok = import(&read("matlab-style.fis"), "m.fis").unwrap();
    assert!(ok.warnings.is_empty(), "{:?}", ok.warnings);
}

#[test]
fn lock_previous_and_default_warn() {
    let src = String::from_utf8(read("fuzzylite6.fll"))
        .unwrap()
        .replace("lock-previous: false", "lock-previous: true")
        .replace("default: nan", "default: 0");
    let got = import(src.as_bytes(), "x.fll").unwrap();
    let w: Vec<String> = got.warnings.iter().map(|w| w.to_string()).collect();
    assert!(
        w.iter().any(|w| w.starts_with("20: default: 0 is ignored")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|w| w.starts_with("21: lock-previous: true is ignored")),
        "{w:?}"
    );
}

/// Every refusal is one line `LINE: reason`: `src`, imported as `name`, is
/// refused at `line` with `needle` in the reason. `case` names the case in
/// a failure.
fn refused(case: &str, src: &[u8], name: &str, line: usize, needle: &str) {
    let e = match import(src, name) {
        Ok(_) => panic!("{case}: accepted, expected `{line}: …{needle}…`"),
        Err(e) => e,
    };
    assert!(!e.contains('\n'), "{case}: {e}");
    assert!(
        e.starts_with(&format!("{line}: ")),
        "{case}: `{e}` should start with line {line}"
    );
    assert!(e.contains(needle), "{case}: `{e}` should say `{needle}`");
}

fn fis_with(from: &str, to: &str) -> Vec<u8> {
    let src = String::from_utf8(read("fuzzylite-export.fis")).unwrap();
    assert!(src.contains(from), "{from}");
    src.replacen(from, to, 1).into_bytes()
}

fn fll_with(from: &str, to: &str) -> Vec<u8> {
    let src = String::from_utf8(read("fuzzylite6.fll")).unwrap();
    assert!(src.contains(from), "{from}");
    src.replacen(from, to, 1).into_bytes()
}

/// A hostile file made from a good one: the text replaced (its first
/// occurrence), what replaces it, the line the refusal must name and words it
/// must contain.
type Edit = (&'static str, &'static str, usize, &'static str);

/// FIS files made from `fuzzylite-export.fis`, and their refusals. Both
/// tables keep one row a line (no rustfmt), so that they read as tables.
#[rustfmt::skip]
const HOSTILE_FIS: &[Edit] = &[
    ("MF1='N':'gaussmf',[0.400 -1.047]", "MF1='N':'gaussmf',[NaN -1.047]", 23, "NaN"),
    ("MF1='N':'gaussmf',[0.400 -1.047]", "MF1='N':'gaussmf',[Inf -1.047]", 23, "finite"),
    ("MF1='N':'gaussmf',[0.400 -1.047]", "MF1='N':'gaussmf',[-0.4 -1.047]", 23, "σ must be > 0"),
    ("NumMFs=3\nMF1='N'", "NumMFs=1000000000\nMF1='N'", 22, "NumMFs 1000000000 is out of range"),
    ("NumRules=3", "NumRules=1e12", 11, "NumRules 1e12 is out of range"),
    ("NumRules=3", "NumRules=4", 11, "NumRules=4 but [Rules] lists 3"),
    ("NumInputs=1", "NumInputs=2", 9, "NumInputs=2 is unsupported"),
    ("NumOutputs=1", "NumOutputs=3", 10, "NumOutputs=3 is unsupported"),
    ("[Output1]", "[Input2]", 27, "only one input"),
    ("[Rules]", "[Output2]", 39, "only one output"),
    ("Type='sugeno'", "Type='mamdani'", 7, "mamdani"),
    ("DefuzzMethod='wtaver'", "DefuzzMethod='wtsum'", 16, "wtsum"),
    ("DefuzzMethod='wtaver'", "DefuzzMethod='centroid'", 16, "only 'wtaver'"),
    ("MF2='zero':'constant',[0.000]", "MF2='zero':'linear',[0.5 0.000]", 36, "'linear' consequents"),
    ("MF2='Z':'gaussmf',[0.250 0.000]", "MF2='Z':'sigmf',[2 0]", 24, "'sigmf' is unsupported"),
    ("MF2='Z':'gaussmf',[0.250 0.000]", "MF2='Z':'trimf',[1 0 2]", 24, "a ≤ b ≤ c"),
    ("MF2='Z':'gaussmf',[0.250 0.000]", "MF2='Z':'gaussmf',[0.250]", 24, "takes 2 parameters"),
    ("MF2='Z':'gaussmf',[0.250 0.000]", "MF2='Z' gaussmf 0.25 0", 24, "expected a membership function"),
    ("2.000 , 2.000 (1.000) : 1", "-2.000 , 2.000 (1.000) : 1", 41, "`not`"),
    ("2.000 , 2.000 (1.000) : 1", "2.300 , 2.000 (1.000) : 1", 41, "hedge"),
    ("2.000 , 2.000 (1.000) : 1", "0 , 2.000 (1.000) : 1", 41, "rule input index 0"),
    ("2.000 , 2.000 (1.000) : 1", "2 1 , 2 (1) : 1", 41, "2 antecedents"),
    ("2.000 , 2.000 (1.000) : 1", "2, 2 1 (1) : 1", 41, "2 consequents"),
    ("2.000 , 2.000 (1.000) : 1", "4, 2 (1) : 1", 41, "[Input1] has 3 MFs"),
    ("2.000 , 2.000 (1.000) : 1", "2, 2 (1.5) : 1", 41, "outside [0, 1]"),
    ("2.000 , 2.000 (1.000) : 1", "2, 2 (1) : 3", 41, "connective"),
    ("2.000 , 2.000 (1.000) : 1", "2 2 1 1", 41, "expected a rule like"),
    ("2.000 , 2.000 (1.000) : 1", "If (e is Z) and (e is N) then (omega is zero) (1)", 41, "`and`/`or`"),
    ("2.000 , 2.000 (1.000) : 1", "If (e is not Z) then (omega is zero) (1)", 41, "`not`"),
    ("Version=6.0\nNumInputs", "Colour=blue\nNumInputs", 8, "unknown key Colour"),
    ("Enabled=1\nName='e'", "Enabled=0\nName='e'", 19, "Enabled=0"),
    ("Name='fl-style'", "Name='fl-style'\n[System]", 7, "appears twice"),
    ("[System]", "Name='x'\n[System]", 5, "before the first section"),
    ("MF3='P':'gaussmf',[0.400 1.047]", "MF4='P':'gaussmf',[0.400 1.047]", 25, "MF4 without MF3"),
];

/// FLL files made from `fuzzylite6.fll`, and their refusals.
#[rustfmt::skip]
const HOSTILE_FLL: &[Edit] = &[
    ("term: N Gaussian -1.047 0.400", "term: N Gaussian nan 0.400", 11, "NaN"),
    ("term: N Gaussian -1.047 0.400", "term: N Sigmoid -1.047 0.400", 11, "Sigmoid is unsupported"),
    ("term: N Gaussian -1.047 0.400", "term: N Gaussian -1.047 0.400 0.5", 11, "height 0.5"),
    ("term: zero Constant 0.000", "term: zero Linear 0.5 0", 23, "Linear consequents"),
    ("term: zero Constant 0.000", "term: zero Function sin(e)", 23, "Function consequents"),
    ("OutputVariable: omega", "InputVariable: e2\nOutputVariable: omega", 14, "a second InputVariable"),
    ("RuleBlock: mamdani", "OutputVariable: w2\nRuleBlock: mamdani", 25, "a second OutputVariable"),
    ("defuzzifier: WeightedAverage TakagiSugeno", "defuzzifier: Centroid 100", 19, "Centroid 100 is unsupported"),
    ("defuzzifier: WeightedAverage TakagiSugeno", "defuzzifier: WeightedSum", 19, "WeightedSum"),
    ("rule: if e is Z then", "rule: if e is very Z then", 32, "hedge `very`"),
    ("rule: if e is Z then", "rule: if e is not Z then", 32, "hedge `not`"),
    ("rule: if e is Z then", "rule: if e is Z or e is N then", 32, "`or`"),
    ("rule: if e is Z then", "rule: if e is Q then", 32, "input term `Q`, which is not defined"),
    ("rule: if e is Z then omega is zero", "rule: if e is Z then omega is zero with 2", 32, "outside [0, 1]"),
    ("rule: if e is Z then omega is zero", "rule: if e is Z then omega is zero and w2 is x", 32, "`and`"),
    ("  activation: General", "  activation: Highest 2", 30, "Highest 2 is unsupported"),
    ("enabled: true\n  range: -1.571", "enabled: false\n  range: -1.571", 8, "enabled: false"),
    ("lock-range: false", "lock-range: maybe", 10, "true or false"),
    ("lock-range: false", "colour: blue", 10, "unknown key `colour`"),
    ("  term: P Gaussian 1.047 0.400", "  term P Gaussian 1.047 0.400", 13, "expected `key: value`"),
    // Maximum aggregation is harmless until two rules share a consequent.
    ("rule: if e is Z then omega is zero", "rule: if e is Z then omega is left", 18, "aggregation Maximum with two rules sharing the consequent `left`"),
];

#[test]
fn hostile_files_are_refused_with_their_line() {
    let mut long_line = b"[System]\nName='".to_vec();
    long_line.extend(std::iter::repeat(b'a').take(100_000));
    // Files that no edit of a good one makes: (bytes, name, line, words).
    let raw: Vec<(Vec<u8>, &str, usize, &str)> = vec![
        (b"".to_vec(), "x.fis", 1, "empty"),
        (b"\n  \n% only a comment\n".to_vec(), "x.fis", 1, "empty"),
        (b"".to_vec(), "x.fll", 1, "empty"),
        (b"".to_vec(), "x.txt", 1, "empty"),
        (
            b"[System]\nName='a\0b'\n".to_vec(),
            "x.fis",
            2,
            "binary data",
        ),
        (
            b"Engine: x\n\xff\xfe\x00\x01".to_vec(),
            "x.fll",
            2,
            "not UTF-8",
        ),
        (long_line, "x.fis", 2, "line of 100006 characters"),
        (b"hello world\n".to_vec(), "x.txt", 1, "neither a FIS file"),
    ];
    for (i, (bytes, name, line, needle)) in raw.iter().enumerate() {
        refused(&format!("raw row {i} ({name})"), bytes, name, *line, needle);
    }
    let mut long = b"[System]\nName='".to_vec();
    long.extend(std::iter::repeat(b'a').take(2 << 20));
    // The whole file is too large: no line is to blame, so none is named.
    assert_eq!(
        import(&long, "x.fis").unwrap_err(),
        "the file is larger than 1 MiB (1048576 bytes): not a controller file"
    );
    for (i, &(from, to, line, needle)) in HOSTILE_FIS.iter().enumerate() {
        let case = format!("HOSTILE_FIS row {i} (`{from}` → `{to}`)");
        refused(&case, &fis_with(from, to), "x.fis", line, needle);
    }
    for (i, &(from, to, line, needle)) in HOSTILE_FLL.iter().enumerate() {
        let case = format!("HOSTILE_FLL row {i} (`{from}` → `{to}`)");
        refused(&case, &fll_with(from, to), "x.fll", line, needle);
    }
}

/// No error message is ever more than one line, whatever the input.
#[test]
fn random_bytes_never_panic() {
    let seeds: Vec<Vec<u8>> = vec![
        read("fuzzylite-export.fis"),
        read("fuzzylite6.fll"),
        read("matlab-style.fis"),
    ];
    let mut rng = Lcg(1);
    for k in 0..3000 {
        let mut b = seeds[k % seeds.len()].clone();
        for _ in 0..1 + (rng.next() * 8.0) as usize {
            let i = (rng.next() * b.len() as f64) as usize % b.len();
            match (rng.next() * 3.0) as u32 {
                0 => b[i] = (rng.next() * 256.0) as u8,
                1 => {
                    b.remove(i);
                }
                _ => b.insert(i, b" ,:()[]=.-01e#%\n'"[(rng.next() * 17.0) as usize % 17]),
            }
        }
        let name = if k % 2 == 0 { "x.fis" } else { "x.fll" };
        if let Err(e) = import(&b, name) {
            assert!(
                !e.contains('\n') && e.split(':').next().unwrap().parse::<usize>().is_ok(),
                "{e}"
            );
        }
    }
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

/// Detection: the extension decides; without one, the first line does.
#[test]
fn format_detection() {
    assert!(import(&read("fuzzylite6.fll"), "controller").is_ok());
    assert!(import(&read("matlab-style.fis"), "controller.txt").is_ok());
    assert!(import(&read("fuzzylite6.fll"), "CONTROLLER.FLL").is_ok());
    // A name that says FIS wins over FLL content: refused, not tried both ways.
    refused(
        "FLL text named .fis",
        &read("fuzzylite6.fll"),
        "x.fis",
        4,
        "text before the first section",
    );
}

/// A clamp the file asks for that the playground does not do is said.
#[test]
fn lock_range_that_acts_warns() {
    let src = String::from_utf8(read("fuzzylite6.fll")).unwrap();
    // Input clamp to [-1.571, 1.571] ⊇ [−π/2, π/2] and output clamp around
    // every consequent: nothing to say.
    let quiet = src.replacen("lock-range: false", "lock-range: true", 2);
    assert!(import(quiet.as_bytes(), "q.fll")
        .unwrap()
        .warnings
        .is_empty());
    let loud = quiet
        .replace("range: -1.571 1.571", "range: -1 1")
        .replace("range: -0.300 0.300", "range: -0.2 0.2");
    let w: Vec<String> = import(loud.as_bytes(), "l.fll")
        .unwrap()
        .warnings
        .iter()
        .map(|w| w.to_string())
        .collect();
    assert!(
        w.iter()
            .any(|w| w.starts_with("10: the file clamps e to its range [-1, 1]")),
        "{w:?}"
    );
    assert!(
        w.iter()
            .any(|w| w.starts_with("17: the file clamps ω to its range [-0.2, 0.2]")),
        "{w:?}"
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
