//! The FLL writer: every fixture, read from FLL or FIS, written and read
//! again, is the same engine (the same text when written once more, the
//! same outputs bit for bit on a grid of inputs); and what FLL cannot say
//! without changing the meaning is refused.

use fuzzynav_engine::{parse, write, Engine};

fn fixtures() -> Vec<(String, String)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
    let mut out: Vec<(String, String)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| matches!(p.extension().and_then(|x| x.to_str()), Some("fll" | "fis")))
        .map(|p| {
            let name = p.file_name().unwrap().to_str().unwrap().to_string();
            (name, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    out.sort();
    out
}

/// Outputs at points spread over each input's range (and outside it, and
/// NaN), evaluated in order by one engine so `lock-previous` is exercised.
fn outputs(e: &mut Engine) -> Vec<u64> {
    let mut out = Vec::new();
    for k in 0..40 {
        for i in 0..e.inputs.len() {
            let v = &e.inputs[i].var;
            let (lo, hi) = (v.minimum, v.maximum);
            let x = if k == 39 {
                f64::NAN
            } else {
                lo + (hi - lo) * ((k * 7 + i * 3) % 41) as f64 / 37.0 - (hi - lo) * 0.05
            };
            e.set_input(i, x);
        }
        e.process();
        out.extend((0..e.outputs.len()).map(|o| e.output(o).to_bits()));
    }
    out
}

#[test]
fn every_fixture_round_trips_through_fll() {
    let all = fixtures();
    assert!(all.len() >= 10, "fixtures found: {}", all.len());
    for (name, text) in all {
        let mut first = parse(&name, &text).unwrap();
        let written = write::fll(&first).unwrap_or_else(|m| panic!("{name}: {m}"));
        let mut again = parse("again.fll", &written).unwrap_or_else(|e| {
            panic!("{name}: the written FLL does not read back: {e}\n{written}")
        });
        assert_eq!(write::fll(&again).unwrap(), written, "{name}");
        assert_eq!(outputs(&mut first), outputs(&mut again), "{name}");
    }
}

#[test]
fn numbers_are_written_to_read_back_exactly() {
    for x in [
        0.1,
        -0.3,
        1.0,
        1e-7,
        1e300,
        f64::MIN_POSITIVE,
        std::f64::consts::PI,
    ] {
        assert_eq!(write::number(x).parse::<f64>().unwrap(), x);
    }
    assert_eq!(write::number(2.0), "2");
    assert_eq!(write::number(f64::NAN), "nan");
    assert_eq!(write::number(f64::NEG_INFINITY), "-inf");
}

#[test]
fn repeated_names_are_refused_not_merged() {
    // A FIS may give two terms one name (its rules use indices); FLL's rules
    // would then find only the last, so writing it would change the engine.
    let fis = "[System]\nName='d'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=2\n\
AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n\
[Input1]\nName='e'\nRange=[-1 1]\nNumMFs=2\nMF1='a':'trimf',[-1 -1 0]\nMF2='a':'trimf',[0 1 1]\n\
[Output1]\nName='w'\nRange=[-1 1]\nNumMFs=2\nMF1='n':'trimf',[-1 -1 0]\nMF2='p':'trimf',[0 1 1]\n\
[Rules]\n1, 1 (1) : 1\n2, 2 (1) : 1\n";
    let e = parse("d.fis", fis).unwrap();
    let m = write::fll(&e).unwrap_err();
    assert!(m.contains("two terms named a"), "{m}");
}

#[test]
fn parameters_are_read_and_replaced_in_fuzzylite_order() {
    let e = parse("x.fll", "Engine: x\nInputVariable: e\n  range: -1 1\n  term: a Triangle -1 0 1 0.5\n  term: d Discrete 0 0 1 1\nOutputVariable: w\n  range: -1 1\n  defuzzifier: WeightedAverage\n  term: z Constant 0.25\nRuleBlock:\n  activation: General\n  rule: if e is a then w is z\n").unwrap();
    let a = &e.inputs[0].var.terms[0];
    assert_eq!(a.parameters(), vec![-1.0, 0.0, 1.0]);
    let b = a.with_parameters(&[-0.5, 0.0, 0.5]).unwrap();
    assert_eq!((b.parameters(), b.height), (vec![-0.5, 0.0, 0.5], 0.5));
    assert!(a.with_parameters(&[1.0]).is_err());
    assert_eq!(
        e.inputs[0].var.terms[1].parameters(),
        vec![0.0, 0.0, 1.0, 1.0]
    );
    assert_eq!(e.outputs[0].var.terms[0].parameters(), vec![0.25]);
}
