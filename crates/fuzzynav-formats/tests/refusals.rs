//! Files the readers refuse, with the line and the reason, or accept with a
//! warning (spec §10): hostile files as tables of rows, random bytes that
//! must never panic, and the format detection that decides which reader
//! refuses.

mod common;
use common::{import, read, refused, Lcg};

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
