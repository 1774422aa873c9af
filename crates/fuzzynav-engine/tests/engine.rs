//! The engine on its own: term formulas and operators at points worked out
//! by hand, inference on small systems whose answer is known in closed
//! form, the state an output keeps between evaluations, and the readers'
//! refusals (each naming its line and the feature).

use fuzzynav_engine::{fis, fll, Engine, Hedge, SNorm, TNorm, Term};

fn fixture(name: &str) -> String {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name);
    std::fs::read_to_string(p).unwrap()
}

fn eval(e: &mut Engine, x: &[f64]) -> Vec<f64> {
    for (i, &v) in x.iter().enumerate() {
        e.set_input(i, v);
    }
    e.process();
    (0..e.outputs.len()).map(|o| e.output(o)).collect()
}

fn term(class: &str, p: &[f64]) -> Term {
    Term::from_fuzzylite("t", class, p).unwrap()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12
}

#[test]
fn terms_match_their_formulas_at_chosen_points() {
    let cases: &[(&str, &[f64], f64, f64)] = &[
        ("Triangle", &[0.0, 1.0, 3.0], 2.0, 0.5),
        ("Triangle", &[0.0, 1.0, 3.0, 0.5], 0.5, 0.25),
        ("Trapezoid", &[0.0, 1.0, 2.0, 4.0], 3.0, 0.5),
        ("Rectangle", &[2.0, 1.0], 1.5, 1.0),
        ("Gaussian", &[1.0, 2.0], 3.0, (-0.5f64).exp()),
        ("Bell", &[0.0, 2.0, 1.5], 2.0, 0.5),
        ("SShape", &[0.0, 2.0], 0.5, 2.0 * 0.25 * 0.25),
        ("ZShape", &[0.0, 2.0], 1.5, 2.0 * 0.25 * 0.25),
        ("Sigmoid", &[1.0, 3.0], 1.0, 0.5),
        ("Ramp", &[4.0, 2.0], 3.0, 0.5),
        ("Cosine", &[0.0, 2.0], 0.5, 0.5),
        ("Concave", &[1.0, 2.0], 1.0, 0.5),
        ("Spike", &[0.0, 10.0], 1.0, (-1.0f64).exp()),
        ("Binary", &[1.0, 5.0], 1.0, 1.0),
        ("Binary", &[1.0, 5.0], 0.9, 0.0),
        ("Discrete", &[0.0, 0.0, 2.0, 1.0], 0.5, 0.25),
        ("Discrete", &[0.0, 0.0, 2.0, 1.0], 9.0, 1.0),
        ("SemiEllipse", &[0.0, 2.0], 1.0, 1.0),
        ("Arc", &[0.0, 1.0], 1.0, 1.0),
        ("PiShape", &[0.0, 1.0, 2.0, 3.0], 1.5, 1.0),
        ("GaussianProduct", &[0.0, 1.0, 2.0, 1.0], 1.0, 1.0),
        ("SigmoidDifference", &[0.0, 1000.0, 1000.0, 2.0], 1.0, 1.0),
        ("SigmoidProduct", &[0.0, 1000.0, -1000.0, 2.0], 1.0, 1.0),
    ];
    for &(class, p, x, want) in cases {
        let got = term(class, p).membership(x, &[]);
        assert!(close(got, want), "{class}{p:?} at {x}: {got}, want {want}");
    }
    // A NaN input gives NaN, except for the terms that ignore x.
    assert!(term("Triangle", &[0.0, 1.0, 2.0])
        .membership(f64::NAN, &[])
        .is_nan());
    assert_eq!(term("Constant", &[0.25]).membership(f64::NAN, &[]), 0.25);
    // Linear: coefficients times inputs, plus the optional constant.
    assert!(close(
        term("Linear", &[2.0, -1.0, 0.5]).membership(0.0, &[1.0, 3.0]),
        -0.5
    ));
    // A ramp with equal ends is NaN, as in pyfuzzylite.
    assert!(term("Ramp", &[1.0, 1.0]).membership(0.0, &[]).is_nan());
}

#[test]
fn monotonic_terms_invert_their_membership() {
    for (class, p) in [
        ("Ramp", vec![1.0, 3.0]),
        ("Ramp", vec![3.0, 1.0, 0.8]),
        ("Sigmoid", vec![2.0, 4.0]),
        ("SShape", vec![1.0, 3.0]),
        ("ZShape", vec![1.0, 3.0]),
        ("Concave", vec![1.0, 3.0]),
        ("Arc", vec![1.0, 3.0]),
    ] {
        let t = term(class, &p);
        let h = t.height;
        for y in [0.1, 0.3, 0.5, 0.7, 0.9] {
            let x = t.tsukamoto(y * h).unwrap();
            let back = t.membership(x, &[]);
            assert!(
                (back - y * h).abs() < 1e-9,
                "{class}{p:?}: μ(z({y})) = {back}"
            );
        }
    }
    assert!(term("Triangle", &[0.0, 1.0, 2.0]).tsukamoto(0.5).is_none());
}

#[test]
fn norms_have_their_identities_and_numpy_nan() {
    for (name, t) in TNorm::ALL {
        for a in [0.0, 0.3, 0.7, 1.0] {
            assert!(close(t.compute(a, 1.0), a), "{name}({a}, 1)");
            assert!(close(t.compute(a, 0.0), 0.0), "{name}({a}, 0)");
        }
    }
    for (name, s) in SNorm::ALL {
        for a in [0.0, 0.3, 0.7] {
            assert!(close(s.compute(a, 0.0), a), "{name}({a}, 0)");
        }
    }
    assert!(close(SNorm::AlgebraicSum.compute(0.5, 0.5), 0.75));
    assert!(close(TNorm::EinsteinProduct.compute(0.5, 0.5), 0.25 / 1.25));
    // numpy's minimum and maximum propagate NaN (f64::min would not).
    assert!(TNorm::Minimum.compute(f64::NAN, 0.5).is_nan());
    assert!(SNorm::Maximum.compute(0.5, f64::NAN).is_nan());
    assert_eq!(Hedge::Very.apply(0.5), 0.25);
    assert_eq!(Hedge::Not.apply(0.25), 0.75);
    assert_eq!(Hedge::Any.apply(f64::NAN), 1.0);
    assert!(close(Hedge::Extremely.apply(0.75), 1.0 - 2.0 * 0.0625));
    assert!(close(Hedge::Seldom.apply(0.5), 0.5));
}

const ONE_RULE: &str = "
Engine: one
InputVariable: x
  range: 0 1
  term: all Rectangle -1 2
OutputVariable: y
  range: 0 2
  aggregation: Maximum
  defuzzifier: DEFUZZ
  term: tri Triangle 0 1 2
  term: right Rectangle 1.5 2
RuleBlock:
  implication: Minimum
  rule: if x is all then y is tri
";

#[test]
fn integral_defuzzifiers_on_a_symmetric_triangle() {
    // A fully activated symmetric triangle: every defuzzifier gives its peak;
    // of 100 midpoints of [0, 2], 0.99 and 1.01 tie for the maximum.
    for (d, want, tol) in [
        ("Centroid", 1.0, 1e-12),
        ("Bisector", 1.0, 2.0e-3 + 1e-12),
        ("MeanOfMaximum 100", 1.0, 1e-12),
        ("SmallestOfMaximum 100", 0.99, 1e-12),
        ("LargestOfMaximum 100", 1.01, 1e-12),
    ] {
        let mut e = fll::parse(&ONE_RULE.replace("DEFUZZ", d)).unwrap();
        let y = eval(&mut e, &[0.5])[0];
        assert!((y - want).abs() <= tol, "{d}: {y}");
    }
    // Outside the rectangle nothing fires: NaN, as pyfuzzylite gives.
    let mut e = fll::parse(&ONE_RULE.replace("DEFUZZ", "Centroid")).unwrap();
    assert!(eval(&mut e, &[5.0])[0].is_nan());
}

#[test]
fn weighted_average_and_sum_of_two_rules() {
    let src = "
Engine: ts
InputVariable: x
  range: 0 1
  term: low Ramp 1 0
  term: high Ramp 0 1
OutputVariable: avg
  range: -1 1
  defuzzifier: WeightedAverage
  term: a Constant -1
  term: b Linear 2 0
OutputVariable: sum
  range: -1 1
  defuzzifier: WeightedSum
  term: a Constant -1
  term: b Linear 2 0
RuleBlock:
  rule: if x is low then avg is a and sum is a
  rule: if x is high then avg is b and sum is b with 0.5
";
    let mut e = fll::parse(src).unwrap();
    let x = 0.25;
    let (w1, w2) = (0.75, 0.5 * 0.25);
    let want_avg = (-w1 + w2 * 2.0 * x) / (w1 + w2);
    let want_sum = -w1 + w2 * 2.0 * x;
    let y = eval(&mut e, &[x]);
    assert!(close(y[0], want_avg), "{y:?}");
    assert!(close(y[1], want_sum), "{y:?}");
}

#[test]
fn lock_previous_default_and_lock_range_apply_in_order() {
    let src = "
Engine: state
InputVariable: x
  range: 0 1
  lock-range: true
  term: some Triangle 0 0.5 1
OutputVariable: kept
  range: 0 1
  lock-previous: true
  defuzzifier: WeightedAverage
  term: c Linear 1 0
OutputVariable: fallback
  range: 0 1
  default: 0.25
  defuzzifier: WeightedAverage
  term: c Linear 1 0
RuleBlock:
  rule: if x is some then kept is c and fallback is c
";
    let mut e = fll::parse(src).unwrap();
    let first = eval(&mut e, &[0.4]);
    assert!(close(first[0], 0.4) && close(first[1], 0.4), "{first:?}");
    // NaN in: nothing fires; lock-previous keeps 0.4, the default gives 0.25.
    assert_eq!(eval(&mut e, &[f64::NAN]), vec![first[0], 0.25]);
    // 7 is clipped to the range's 1, where the triangle is 0: NaN again.
    assert_eq!(eval(&mut e, &[7.0]), vec![first[0], 0.25]);
}

#[test]
fn activation_methods_choose_their_rules() {
    let base = "
Engine: act
InputVariable: x
  range: 0 1
  term: a Triangle -1 0 1
  term: b Triangle 0 1 2
OutputVariable: y
  range: 0 10
  defuzzifier: WeightedAverage
  term: one Constant 1
  term: nine Constant 9
RuleBlock:
  activation: ACT
  rule: if x is a then y is one
  rule: if x is b then y is nine
";
    let run = |act: &str| {
        let mut e = fll::parse(&base.replace("ACT", act)).unwrap();
        eval(&mut e, &[0.25])[0]
    };
    // Degrees: a 0.75, b 0.25.
    assert!(close(run("General"), (0.75 + 0.25 * 9.0) / 1.0));
    assert_eq!(run("First 1 0"), 1.0);
    assert_eq!(run("Last 1 0"), 9.0);
    assert_eq!(run("Highest 1"), 1.0);
    assert_eq!(run("Lowest 1"), 9.0);
    assert_eq!(run("Threshold < 0.5"), 9.0);
    assert!(close(run("Proportional"), run("General")));
}

#[test]
fn the_fis_and_its_fll_twin_are_the_same_engine() {
    for stem in ["mamdani", "sugeno"] {
        let mut a = fis::parse(&fixture(&format!("{stem}.fis"))).unwrap();
        let mut b = fll::parse(&fixture(&format!("{stem}.fll"))).unwrap();
        for i in 0..=20 {
            let x = [-1.6 + 0.16 * i as f64, 4.0 - 0.2 * i as f64];
            let (ya, yb) = (eval(&mut a, &x), eval(&mut b, &x));
            for (p, q) in ya.iter().zip(&yb) {
                assert!(
                    p == q || (p.is_nan() && q.is_nan()),
                    "{stem} at {x:?}: {ya:?} vs {yb:?}"
                );
            }
        }
    }
}

fn refusal(r: Result<Engine, fuzzynav_engine::Error>) -> String {
    r.map(|_| ()).unwrap_err().to_string()
}

#[test]
fn fll_refusals_name_the_line_and_the_feature() {
    let ok = fixture("hybrid.fll");
    let cases: &[(&str, &str, &str)] = &[
        (
            "  term: poor Gaussian 0.0 1.5",
            "  term: f Function sin(x)",
            "Function",
        ),
        ("  lock-range: true", "  lock-range: yes", "true or false"),
        (
            "  aggregation: Maximum",
            "  aggregation: Maximal",
            "unknown S-norm",
        ),
        (
            "  defuzzifier: Centroid 300",
            "  defuzzifier: Centroid 1.5",
            "whole number",
        ),
        (
            "  activation: General",
            "  activation: Sometimes",
            "unknown activation",
        ),
        (
            "  conjunction: AlgebraicProduct",
            "  conjunction: none",
            "no conjunction",
        ),
        (
            "  implication: Minimum",
            "  implication: none",
            "no implication",
        ),
        (
            "then mTip is average",
            "then mTip is lavish",
            "no such term",
        ),
        ("  enabled: true", "  colour: blue", "not a key"),
    ];
    for &(from, to, want) in cases {
        let src = ok.replacen(from, to, 1);
        assert_ne!(src, ok, "{from} is in the fixture");
        let line = src.lines().position(|l| l == to || l.contains(to)).unwrap() + 1;
        let msg = refusal(fll::parse(&src));
        assert!(msg.contains(want), "{to}: {msg}");
        // The line of the refused feature (a rule's own line for rule checks).
        let at: usize = msg.split(':').next().unwrap().parse().unwrap();
        if !["no conjunction", "no implication"].contains(&want) {
            assert_eq!(at, line, "{to}: {msg}");
        }
    }
    let mixed = "
Engine: m
InputVariable: x
  range: 0 1
  term: a Triangle 0 0.5 1
OutputVariable: y
  range: 0 1
  defuzzifier: WeightedAverage
  term: c Constant 1
  term: r Ramp 0 1
RuleBlock:
  rule: if x is a then y is c
  rule: if x is a then y is r
";
    assert!(refusal(fll::parse(mixed)).starts_with("13: output y mixes"));
    let tsu = mixed.replace("WeightedAverage", "WeightedAverage Tsukamoto");
    assert!(refusal(fll::parse(&tsu)).contains("not monotonic"));
    let linear = mixed.replace("term: c Constant 1", "term: c Linear 1 2 3");
    assert!(refusal(fll::parse(&linear)).starts_with("9: Linear term c has 3 coefficients"));
}

const FIS: &str = "[System]
Name='t'
Type='mamdani'
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='e'
Range=[-pi/2 pi/2]
NumMFs=2
MF1='n':'trimf',[-3.14159 -1.5708 0]
MF2='p':'trimf',[0 1.5708 3.14159]

[Output1]
Name='w'
Range=[-1 1]
NumMFs=2
MF1='l':'trimf',[-2 -1 0]
MF2='r':'trimf',[0 1 2]

[Rules]
1, 2 (1) : 1
2, 1 (1) : 1
";

#[test]
fn fis_reads_pi_ranges_and_refuses_what_it_cannot_run() {
    let e = fis::parse(FIS).unwrap();
    assert_eq!(e.inputs[0].var.minimum, -std::f64::consts::FRAC_PI_2);
    assert_eq!(e.inputs[0].var.maximum, std::f64::consts::FRAC_PI_2);
    for (tok, want) in [
        ("pi", std::f64::consts::PI),
        ("-pi/2", -std::f64::consts::FRAC_PI_2),
        ("3*pi/4", 3.0 * std::f64::consts::PI / 4.0),
        ("2pi", 2.0 * std::f64::consts::PI),
    ] {
        assert_eq!(fis::pi_expression(tok), Some(want), "{tok}");
    }
    for tok in ["pie", "pi/0", "x*pi", "pi/2/3", "pi^2", "-"] {
        assert_eq!(fis::pi_expression(tok), None, "{tok}");
    }
    let cases: &[(&str, &str, &str)] = &[
        ("Range=[-pi/2 pi/2]", "Range=[-pi/2 sqrt(2)]", "k*pi/n"),
        (
            "'trimf',[0 1.5708 3.14159]",
            "'foomf',[0 1.5708 3.14159]",
            "\"foomf\" is not supported",
        ),
        (
            "AndMethod='min'",
            "AndMethod='mymin'",
            "custom MATLAB functions",
        ),
        ("2, 1 (1) : 1", "2.7, 1 (1) : 1", "no hedge has the code"),
        (
            "2, 1 (1) : 1",
            "If (e is p) then (w is l) (1)",
            "indexed form",
        ),
        ("2, 1 (1) : 1", "3, 1 (1) : 1", "refers past the 2 terms"),
        ("2, 1 (1) : 1", "0, 1 (1) : 1", "no antecedent"),
    ];
    for &(from, to, want) in cases {
        let src = FIS.replacen(from, to, 1);
        assert_ne!(src, FIS);
        let line = src.lines().position(|l| l.contains(to)).unwrap() + 1;
        let msg = refusal(fis::parse(&src));
        assert!(msg.starts_with(&format!("{line}: ")), "{to}: {msg}");
        assert!(msg.contains(want), "{to}: {msg}");
    }
}

#[test]
fn fis_drops_matlabs_zero_padding_and_ignores_aggregation_for_sugeno() {
    let padded = FIS.replace("'trimf',[0 1.5708 3.14159]", "'trimf',[0 1.5708 3.14159 0]");
    let mut a = fis::parse(&padded).unwrap();
    let mut b = fis::parse(FIS).unwrap();
    assert_eq!(eval(&mut a, &[0.5]), eval(&mut b, &[0.5]));
    let sugeno = fixture("sugeno.fis");
    let e = fis::parse(&sugeno).unwrap();
    assert_eq!(e.outputs[0].aggregation, None);
}
