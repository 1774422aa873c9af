//! The fuzzy editor's view of a general fuzzy controller (spec §16): its
//! variables, terms and rules described as plain data, a variable's terms
//! sampled for the plot, each rule's firing at given inputs for the rule
//! viewer, and one term parameter set in the FLL text. Only in the whole
//! module (feature `lazy`), which has the general engine.
//!
//! Like the rest of this crate it only moves values across: membership,
//! firing and the text edit are the engine's (`Term::membership`,
//! `Engine::process_explained`, `fuzzynav_engine::edit`). Each function
//! takes the controller's FLL text (a controller object's `fll`) and reads
//! it as the robot's law does (`GeneralLaw::compile`).

use super::{js_error, to_js};
use fuzzynav::general::{binding, GeneralLaw};
use fuzzynav_engine::edit;
use fuzzynav_engine::term::Kind;
use fuzzynav_engine::{Engine, SNorm, TNorm, Term, Variable};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// A term as the editor shows it.
#[derive(Serialize, Debug, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "GeneralTerm"))]
pub struct TermView {
    pub name: String,
    /// fuzzylite's class (`Triangle`, `ZShape`, …).
    pub class: String,
    /// Its parameters in fuzzylite's order, without the height.
    pub params: Vec<f64>,
    /// Their names (`edit::parameter_names`).
    pub names: Vec<String>,
    /// Which are points on the variable's axis (`edit::positions`): the
    /// plot's draggable handles.
    pub positions: Vec<bool>,
    pub height: f64,
    /// Whether it is a membership function to plot (not a Takagi–Sugeno
    /// `Constant`/`Linear`, whose "membership" is the output's value).
    pub plot: bool,
}

/// A variable as the editor shows it.
#[derive(Serialize, Debug, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "GeneralVariable"))]
pub struct VariableView {
    pub name: String,
    pub min: f64,
    pub max: f64,
    /// An input's signal (index into `[e, de, d, g]`); null for an output.
    pub signal: Option<usize>,
    /// An output's defuzzifier integrates its terms (a Mamdani output).
    pub integral: bool,
    pub terms: Vec<TermView>,
}

/// A rule as the rule viewer shows it.
#[derive(Serialize, Debug, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "GeneralRule"))]
pub struct RuleView {
    /// As written in the file (its `and`/`or`, parentheses, hedges such as
    /// `not` and `very`, and `with WEIGHT`).
    pub text: String,
    pub weight: f64,
}

/// A rule block.
#[derive(Serialize, Debug, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "GeneralBlock"))]
pub struct BlockView {
    pub name: String,
    pub enabled: bool,
    /// fuzzylite's names of its `and` and `or` (null: none).
    pub conjunction: Option<String>,
    pub disjunction: Option<String>,
    /// Its activation method, e.g. `General`.
    pub activation: String,
    pub rules: Vec<RuleView>,
}

/// What `generalDescribe` returns.
#[derive(Serialize, Debug, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "GeneralDescription"))]
pub struct Description {
    pub name: String,
    pub inputs: Vec<VariableView>,
    pub outputs: Vec<VariableView>,
    /// The index of the output that is ω.
    pub omega: usize,
    pub blocks: Vec<BlockView>,
}

fn compile(fll: &str) -> Result<GeneralLaw, String> {
    GeneralLaw::compile(fll).map_err(|m| format!("the controller {m}"))
}

fn terms(v: &Variable, inputs: &[&str]) -> Vec<TermView> {
    v.terms
        .iter()
        .map(|t: &Term| TermView {
            name: t.name.clone(),
            class: t.class().to_string(),
            params: t.parameters(),
            names: edit::parameter_names(t, inputs),
            positions: edit::positions(t),
            height: t.height,
            plot: t.kind() != Kind::TakagiSugeno,
        })
        .collect()
}

fn input_names(e: &Engine) -> Vec<&str> {
    e.inputs.iter().map(|v| v.var.name.as_str()).collect()
}

/// The controller's variables, terms and rules ([`Description`]).
pub fn describe(fll: &str) -> Result<Description, String> {
    let law = compile(fll)?;
    let e = law.engine();
    let names = input_names(e);
    let tnorm = |t: Option<TNorm>| t.map(|t| t.name().to_string());
    let snorm = |s: Option<SNorm>| s.map(|s| s.name().to_string());
    Ok(Description {
        name: e.name.clone(),
        inputs: e
            .inputs
            .iter()
            .map(|v| VariableView {
                name: v.var.name.clone(),
                min: v.var.minimum,
                max: v.var.maximum,
                signal: binding(&v.var.name),
                integral: false,
                terms: terms(&v.var, &names),
            })
            .collect(),
        outputs: e
            .outputs
            .iter()
            .map(|o| VariableView {
                name: o.var.name.clone(),
                min: o.var.minimum,
                max: o.var.maximum,
                signal: None,
                integral: o.defuzzifier.is_integral(),
                terms: terms(&o.var, &names),
            })
            .collect(),
        omega: law.omega_output(),
        blocks: e
            .blocks
            .iter()
            .map(|b| BlockView {
                name: b.name.clone(),
                enabled: b.enabled,
                conjunction: tnorm(b.conjunction),
                disjunction: snorm(b.disjunction),
                activation: format!("{:?}", b.activation),
                rules: b
                    .rules
                    .iter()
                    .map(|r| RuleView {
                        text: r.text.clone(),
                        weight: r.weight,
                    })
                    .collect(),
            })
            .collect(),
    })
}

/// What `generalSample` returns.
#[derive(Serialize, Debug, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "GeneralSamples"))]
pub struct Samples {
    /// `n` points from the variable's minimum to its maximum.
    pub x: Vec<f64>,
    /// Each term's membership at them (empty for a term not plotted).
    pub mu: Vec<Vec<f64>>,
}

/// The terms of variable `var` (inputs first, then outputs) at `n` points
/// of its range (2 ≤ n ≤ 2000), by the engine's own `Term::membership`.
pub fn sample(fll: &str, var: usize, n: usize) -> Result<Samples, String> {
    let law = compile(fll)?;
    let e = law.engine();
    let v = edit::variable(e, var).ok_or_else(|| {
        format!(
            "var must name one of the controller's {} variables, got {var}",
            e.inputs.len() + e.outputs.len()
        )
    })?;
    if !(2..=2000).contains(&n) {
        return Err(format!("n must be from 2 to 2000, got {n}"));
    }
    if !(v.minimum.is_finite() && v.maximum.is_finite() && v.minimum < v.maximum) {
        return Err(format!(
            "the range of {} is not a finite interval: nothing to plot",
            v.name
        ));
    }
    let x: Vec<f64> = fuzzynav::scenario::grid(v.minimum, v.maximum, n).collect();
    let none = vec![f64::NAN; e.inputs.len()];
    let mu = v
        .terms
        .iter()
        .map(|t| {
            if t.kind() == Kind::TakagiSugeno {
                Vec::new()
            } else {
                x.iter().map(|&xi| t.membership(xi, &none)).collect()
            }
        })
        .collect();
    Ok(Samples { x, mu })
}

/// One rule's firing.
#[derive(Serialize, Debug, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "GeneralFiring"))]
pub struct FiringView {
    /// Weight × the antecedent's degree (NaN in a disabled block).
    pub degree: f64,
    /// Whether the block's activation method triggered it.
    pub triggered: bool,
}

/// What `generalFire` returns.
#[derive(Serialize, Debug, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "GeneralFired"))]
pub struct Fired {
    /// The inputs as the engine took them (clipped to a locked range).
    pub inputs: Vec<f64>,
    /// Per block, per rule.
    pub rules: Vec<Vec<FiringView>>,
    /// Every output's value, as the engine gives it (no clamps; NaN when
    /// nothing fired and there is no default).
    pub outputs: Vec<f64>,
}

/// The controller's rules fired at `inputs` (one value per input, in file
/// order) by a freshly compiled engine (`Engine::process_explained`).
pub fn fire(fll: &str, inputs: &[f64]) -> Result<Fired, String> {
    let law = compile(fll)?;
    let mut e = law.engine().clone();
    if inputs.len() != e.inputs.len() {
        return Err(format!(
            "inputs must hold one value per input ({}), got {}",
            e.inputs.len(),
            inputs.len()
        ));
    }
    for (i, &x) in inputs.iter().enumerate() {
        e.set_input(i, x);
    }
    let log = e.process_explained();
    Ok(Fired {
        inputs: e.inputs.iter().map(|v| v.value).collect(),
        rules: log
            .into_iter()
            .map(|b| {
                b.into_iter()
                    .map(|f| FiringView {
                        degree: f.degree,
                        triggered: f.triggered,
                    })
                    .collect()
            })
            .collect(),
        outputs: (0..e.outputs.len()).map(|o| e.output(o)).collect(),
    })
}

/// The FLL text with one term parameter set to the number written in
/// `text` (a decimal comma is read as a point; `inf`/`-inf` are fuzzylite's
/// open shoulders), only that number of the text changed
/// (`edit::set_parameter`), or one line naming the field and why not.
pub fn set_parameter(
    fll: &str,
    var: usize,
    term: usize,
    param: usize,
    text: &str,
) -> Result<String, String> {
    compile(fll)?;
    let t = text.trim();
    let t = if t.contains('.') {
        t.to_string()
    } else {
        t.replace(',', ".")
    };
    match t.parse::<f64>() {
        Ok(v) if !v.is_nan() => edit::set_parameter(fll, var, term, param, v),
        _ => {
            let why = edit::set_parameter(fll, var, term, param, f64::NAN)
                .err()
                .unwrap_or_default();
            let shown: String = text.trim().chars().take(40).collect();
            Err(format!("{why}, got \"{shown}\""))
        }
    }
}

/// [`describe`] for the page.
#[wasm_bindgen(js_name = generalDescribe, unchecked_return_type = "GeneralDescription")]
pub fn general_describe(fll: &str) -> Result<JsValue, JsError> {
    to_js(&describe(fll).map_err(js_error)?)
}

/// [`sample`] for the page.
#[wasm_bindgen(js_name = generalSample, unchecked_return_type = "GeneralSamples")]
pub fn general_sample(fll: &str, var: usize, n: usize) -> Result<JsValue, JsError> {
    to_js(&sample(fll, var, n).map_err(js_error)?)
}

/// [`fire`] for the page.
#[wasm_bindgen(js_name = generalFire, unchecked_return_type = "GeneralFired")]
pub fn general_fire(fll: &str, inputs: Vec<f64>) -> Result<JsValue, JsError> {
    to_js(&fire(fll, &inputs).map_err(js_error)?)
}

/// [`set_parameter`] for the page: the new FLL text.
#[wasm_bindgen(js_name = generalSetParameter)]
pub fn general_set_parameter(
    fll: &str,
    var: usize,
    term: usize,
    param: usize,
    text: &str,
) -> Result<String, JsError> {
    set_parameter(fll, var, term, param, text).map_err(js_error)
}

// Native only: the wasm suites (wasm-pack test) run wasm_bindgen_test tests.
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    const PD: &str = include_str!("../../fuzzynav/src/scenario/mamdani-pd.fll");

    #[test]
    fn describe_lists_inputs_outputs_terms_and_rules_as_written() {
        let d = describe(PD).unwrap();
        let names: Vec<&str> = d.inputs.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["e", "de"]);
        assert_eq!(d.inputs[1].signal, Some(1));
        assert_eq!(d.outputs[0].name, "omega");
        assert!(d.outputs[0].integral);
        assert_eq!(d.omega, 0);
        let n = &d.inputs[1].terms[0];
        assert_eq!(
            (n.class.as_str(), &n.params[..]),
            ("ZShape", &[-0.6, 0.0][..])
        );
        assert_eq!(n.names, ["start", "end"]);
        assert_eq!(n.positions, [true, true]);
        assert_eq!(d.blocks[0].conjunction.as_deref(), Some("Minimum"));
        assert_eq!(
            d.blocks[0].rules[1].text,
            "if e is NS and de is N then omega is NB"
        );
        assert_eq!(d.blocks[0].activation, "General");
    }

    #[test]
    fn samples_are_the_engines_memberships() {
        let s = sample(PD, 1, 5).unwrap();
        assert_eq!(s.x, [-2.0, -1.0, 0.0, 1.0, 2.0]);
        // de's Z is Triangle -0.4 0 0.4: 1 at 0, 0 at ±1.
        assert_eq!(s.mu[1], [0.0, 0.0, 1.0, 0.0, 0.0]);
        assert!(sample(PD, 3, 5)
            .unwrap_err()
            .starts_with("var must name one of the controller's 3"));
        assert!(sample(PD, 0, 1).is_err());
    }

    #[test]
    fn firing_is_weight_times_min_or_max_and_outputs_are_the_engines() {
        let src = PD.replace(
            "rule: if e is NB then omega is NB",
            "rule: if e is NB or de is very N then omega is NB with 0.5",
        );
        let f = fire(&src, &[-0.5, -0.3]).unwrap();
        // NB ZShape -0.8 -0.3 at -0.5 is 2·((−0.3+0.5)/0.5)² = 0.32 (its lower half);
        // N ZShape -0.6 0 at -0.3 is 0.5, very: 0.25; or: max; weight 0.5.
        let want = 0.5 * f64::max(0.32, 0.25);
        assert!(
            (f.rules[0][0].degree - want).abs() < 1e-12,
            "{:?}",
            f.rules[0][0]
        );
        let mut e = fuzzynav_engine::fll::parse(&src).unwrap();
        e.set_input(0, -0.5);
        e.set_input(1, -0.3);
        e.process();
        assert_eq!(f.outputs[0].to_bits(), e.output(0).to_bits());
        assert!(fire(&src, &[0.0]).is_err());
        // A locked range clips the inputs.
        assert_eq!(fire(PD, &[5.0, -9.0]).unwrap().inputs, [PD_E_MAX, -2.0]);
    }
    const PD_E_MAX: f64 = std::f64::consts::FRAC_PI_2;

    #[test]
    fn set_parameter_reads_the_typed_text_and_names_the_field() {
        let out = set_parameter(PD, 1, 0, 1, " 0,25 ").unwrap();
        assert!(out.contains("  term: N ZShape -0.6 0.25\n"));
        assert_eq!(
            set_parameter(PD, 1, 0, 1, "abc").unwrap_err(),
            "term N of de: end must be a number, got \"abc\""
        );
        assert_eq!(
            set_parameter(PD, 1, 0, 1, "").unwrap_err(),
            "term N of de: end must be a number, got \"\""
        );
        assert!(set_parameter(PD, 1, 0, 0, "-inf").is_ok());
        assert!(set_parameter("Engine: x", 0, 0, 0, "1").is_err());
    }
}
