//! The fuzzy controller as a document (spec §3 and §8): input sets of several
//! shapes, constant consequents and optional explicit weighted rules, their
//! limits and validation, and the compiled evaluator ([`FuzzyEngine`]) the
//! simulation runs.
//!
//! The document types ([`FuzzyController`], [`FuzzySet`], [`Membership`],
//! [`Rule`]) are plain data that the page edits between any two steps; the
//! engine is built from them once per edit and keeps the paper's all-Gaussian,
//! rule-less controller on today's fast path, bit for bit.

use crate::check::{Checker, ScenarioError};
use serde::de::Error as _;
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_6, PI};

mod engine;
mod membership;

pub use engine::{Explanation, FuzzyEngine};
pub use membership::{Handle, HandleKind, Membership, Shape, MIN_DRAG};

/// Bounds on a fuzzy controller, enforced by [`FuzzyController::validate`].
pub mod limits {
    /// Most input sets.
    pub const MAX_SETS: usize = 32;
    /// Most consequents (with explicit rules; without, one per set).
    pub const MAX_CONSEQUENTS: usize = 32;
    /// Most explicit rules: every set to every consequent.
    pub const MAX_RULES: usize = MAX_SETS * MAX_CONSEQUENTS;
    /// Largest |abscissa| of a set (centre, vertex) and largest width, radians;
    /// also the largest |consequent|, rad/s. The input universe is only
    /// [−π/2, π/2]; the bound just keeps every number far from overflow.
    pub const MAX_ABSCISSA: f64 = 1e6;
    /// Largest bell slope: beyond it the bell is a step at any plotted scale.
    pub const MAX_SLOPE: f64 = 1000.0;
    /// Longest label, in characters.
    pub const MAX_LABEL_CHARS: usize = 200;
    /// How far beyond ±π/2 an abscissa may lie and still count as on the
    /// input universe's edge: fuzzylite prints 3 decimals (±1.571) and
    /// MATLAB users type 4 (±1.5708); both are within half a unit of the
    /// third decimal. The import reads such a range as the universe, and the
    /// editor does not flag such a centre as outside it.
    pub const UNIVERSE_TOLERANCE: f64 = 5e-4;
}

/// One input set A_i: a label and its membership function.
///
/// JSON: `{"label": "T", "shape": "triangle", "a": -0.5, "b": 0, "c": 0.5}`;
/// without `shape` (or with `"gaussian"`), `{"label", "center", "width"}`.
/// A parameter of another shape (a Gaussian's `a`) is an error naming the set.
#[derive(Clone, Debug, PartialEq)]
pub struct FuzzySet {
    /// Linguistic label, for display only (e.g. "NL").
    pub label: String,
    /// The membership function.
    pub membership: Membership,
}

impl FuzzySet {
    /// A Gaussian set, the paper's only shape.
    pub fn gaussian(label: impl Into<String>, center: f64, width: f64) -> FuzzySet {
        FuzzySet {
            label: label.into(),
            membership: Membership::Gaussian { center, width },
        }
    }
}

/// The JSON form of a set, every shape's parameters optional, so that one
/// pass reads any shape and the conversion says which parameter is wrong.
///
/// It is also the core of the set's TypeScript type (feature `ts`,
/// [`FuzzySetTs`]): [`FuzzySet`]'s hand-written `Serialize` is beyond
/// ts-rs, and every set it writes is one of these (its shape's parameters
/// present, the others absent).
#[derive(Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(optional_fields))]
#[serde(deny_unknown_fields)]
struct RawSet {
    label: String,
    #[cfg_attr(feature = "ts", ts(as = "Option<Shape>"))]
    shape: Option<String>,
    center: Option<f64>,
    width: Option<f64>,
    slope: Option<f64>,
    a: Option<f64>,
    b: Option<f64>,
    c: Option<f64>,
    d: Option<f64>,
}

impl RawSet {
    fn into_set(self) -> Result<FuzzySet, String> {
        let name = self.shape.as_deref().unwrap_or("gaussian");
        let shape = Shape::from_name(name).ok_or_else(|| {
            let known: Vec<&str> = Shape::ALL.iter().map(|s| s.name()).collect();
            format!(
                "set \"{}\" has unknown shape \"{name}\" (known: {})",
                self.label,
                known.join(", ")
            )
        })?;
        let given = [
            ("center", self.center),
            ("width", self.width),
            ("slope", self.slope),
            ("a", self.a),
            ("b", self.b),
            ("c", self.c),
            ("d", self.d),
        ];
        let wanted = shape.params();
        for (key, v) in given {
            if v.is_some() && !wanted.contains(&key) {
                return Err(format!(
                    "set \"{}\" is a {name}, which has no `{key}` (it takes {})",
                    self.label,
                    wanted.join(", ")
                ));
            }
        }
        let get = |key: &str| -> Result<f64, String> {
            given
                .iter()
                .find(|(k, _)| *k == key)
                .and_then(|(_, v)| *v)
                .ok_or_else(|| {
                    format!(
                        "set \"{}\" is a {name} and needs `{key}` (it takes {})",
                        self.label,
                        wanted.join(", ")
                    )
                })
        };
        let membership = match shape {
            Shape::Gaussian => Membership::Gaussian {
                center: get("center")?,
                width: get("width")?,
            },
            Shape::Triangle => Membership::Triangle {
                a: get("a")?,
                b: get("b")?,
                c: get("c")?,
            },
            Shape::Trapezoid => Membership::Trapezoid {
                a: get("a")?,
                b: get("b")?,
                c: get("c")?,
                d: get("d")?,
            },
            Shape::Bell => Membership::Bell {
                center: get("center")?,
                width: get("width")?,
                slope: get("slope")?,
            },
        };
        Ok(FuzzySet {
            label: self.label,
            membership,
        })
    }
}

/// The set's TypeScript type (feature `ts` only): the reader's form
/// ([`RawSet`]) and, since the page reads a set's parameters by the names
/// the core gives (`setShapes`) rather than by names of its own, any field
/// by a name.
#[cfg(feature = "ts")]
#[derive(ts_rs::TS)]
#[ts(rename = "FuzzySet")]
#[allow(dead_code)]
struct FuzzySetTs {
    #[ts(flatten)]
    set: RawSet,
    #[ts(flatten)]
    by_name: std::collections::HashMap<String, ParamTs>,
}

/// A set's field read by name: its label or shape (text) or a parameter.
#[cfg(feature = "ts")]
#[derive(ts_rs::TS)]
#[ts(type = "number | string | undefined")]
#[allow(dead_code)]
struct ParamTs;

impl<'de> Deserialize<'de> for FuzzySet {
    fn deserialize<D: Deserializer<'de>>(de: D) -> Result<Self, D::Error> {
        RawSet::deserialize(de)?
            .into_set()
            .map_err(D::Error::custom)
    }
}

impl Serialize for FuzzySet {
    /// A Gaussian is written without `shape`, exactly as before shapes
    /// existed, so old readers still read it and old documents keep their bytes.
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        let shape = self.membership.shape();
        let params = self.membership.params();
        let gaussian = shape == Shape::Gaussian;
        let mut m = ser.serialize_map(Some(1 + usize::from(!gaussian) + params.len()))?;
        m.serialize_entry("label", &self.label)?;
        if !gaussian {
            m.serialize_entry("shape", shape.name())?;
        }
        for (k, v) in shape.params().iter().zip(params) {
            m.serialize_entry(k, &v)?;
        }
        m.end()
    }
}

fn one() -> f64 {
    1.0
}

/// An explicit rule: "if e is set `set` then ω is consequent `consequent`",
/// with a weight. JSON `{"if": 0, "then": 2, "weight": 1}`, weight optional (1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct Rule {
    /// Index of the input set (0-based).
    #[serde(rename = "if")]
    pub set: usize,
    /// Index of the consequent (0-based).
    #[serde(rename = "then")]
    pub consequent: usize,
    /// Weight in [0, 1].
    #[serde(default = "one")]
    pub weight: f64,
}

/// A zero-order Sugeno controller: input sets, constant consequents, and
/// optionally explicit weighted rules. This is the scenario's `fuzzy` object.
///
/// Without `rules`, rule i maps set i to consequent i with weight 1 (the
/// paper's controller, and the sets and consequents must pair up); with them,
/// `ω = Σ_r w_r μ_{if r} y_{then r} / Σ_r w_r μ_{if r}` (spec §8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct FuzzyController {
    /// The input sets A_i, 1 to [`limits::MAX_SETS`] of them.
    #[cfg_attr(feature = "ts", ts(as = "Vec<FuzzySetTs>"))]
    pub sets: Vec<FuzzySet>,
    /// The consequents y_j, rad/s.
    pub consequents: Vec<f64>,
    /// Explicit rules; `None` means rule i = set i → consequent i, weight 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rules: Option<Vec<Rule>>,
}

impl Default for FuzzyController {
    /// Our reading of the paper's Figs. 7–8, which give no numbers (spec §3):
    /// seven sets π/6 apart of width π/12, consequents −0.3…0.3 rad/s.
    fn default() -> Self {
        let labels = ["NL", "NM", "NS", "Z", "PS", "PM", "PL"];
        let centers = [
            -FRAC_PI_2, -FRAC_PI_3, -FRAC_PI_6, 0.0, FRAC_PI_6, FRAC_PI_3, FRAC_PI_2,
        ];
        FuzzyController {
            sets: labels
                .iter()
                .zip(centers)
                .map(|(l, c)| FuzzySet::gaussian(*l, c, PI / 12.0))
                .collect(),
            consequents: vec![-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3],
            rules: None,
        }
    }
}

impl FuzzyController {
    /// Membership μ_i(e) of set `i`.
    #[inline]
    pub fn membership(&self, i: usize, e: f64) -> f64 {
        self.sets[i].membership.eval(e)
    }

    /// The rules in force: the explicit ones, or set i → consequent i, weight 1.
    pub fn effective_rules(&self) -> Vec<Rule> {
        match &self.rules {
            Some(r) => r.clone(),
            None => (0..self.sets.len().min(self.consequents.len()))
                .map(|i| Rule {
                    set: i,
                    consequent: i,
                    weight: 1.0,
                })
                .collect(),
        }
    }

    /// Whether the document needs schema version 2 (a shape other than
    /// Gaussian, or explicit rules).
    pub fn needs_v2(&self) -> bool {
        self.rules.is_some()
            || self
                .sets
                .iter()
                .any(|s| s.membership.shape() != Shape::Gaussian)
    }

    /// Builds the evaluator. Cheap (one pass over sets and rules); the world
    /// builds it once per edit, not per step.
    pub fn compile(&self) -> FuzzyEngine {
        FuzzyEngine::new(self)
    }

    /// Raw Sugeno output for an already clamped `e`, before the ω clamp, with
    /// the no-set-fires fallback. Compiles on every call: loops should hold a
    /// [`FuzzyEngine`] (or the controller built from it) instead.
    pub fn output(&self, e: f64) -> f64 {
        self.compile().output(e)
    }

    /// Each set's activation μ_i(e) at `e` (already clamped), for the rule viewer.
    pub fn activations(&self, e: f64) -> Vec<f64> {
        self.sets.iter().map(|s| s.membership.eval(e)).collect()
    }

    /// Checks every field against [`limits`]; errors name the path under
    /// `fuzzy`, e.g. `fuzzy.sets[2].b must be >= a (-0.5), got -0.7`.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let mut c = Checker::default();
        self.check(&mut c, "fuzzy");
        c.finish()
    }

    /// The checks of [`Self::validate`], on a shared checker, with the
    /// object's path (`fuzzy` in a scenario).
    pub(crate) fn check(&self, c: &mut Checker, path: &str) {
        use limits::*;
        let n = self.sets.len();
        if n == 0 || n > MAX_SETS {
            c.fail(
                &format!("{path}.sets"),
                format!("must have 1 to {MAX_SETS} sets, got {n}"),
            );
        }
        for (i, s) in self.sets.iter().enumerate() {
            let p = format!("{path}.sets[{i}]");
            c.text(&format!("{p}.label"), &s.label, MAX_LABEL_CHARS);
            check_membership(c, &p, &s.membership);
        }
        let m = self.consequents.len();
        match &self.rules {
            None => {
                if m != n {
                    c.fail(
                        &format!("{path}.consequents"),
                        format!("must have one value per set ({n}), got {m}"),
                    );
                }
            }
            Some(rules) => {
                if m > MAX_CONSEQUENTS {
                    c.fail(
                        &format!("{path}.consequents"),
                        format!("must have at most {MAX_CONSEQUENTS} values, got {m}"),
                    );
                }
                if rules.len() > MAX_RULES {
                    c.fail(
                        &format!("{path}.rules"),
                        format!("must have at most {MAX_RULES} rules, got {}", rules.len()),
                    );
                }
                for (r, rule) in rules.iter().enumerate() {
                    let p = format!("{path}.rules[{r}]");
                    if rule.set >= n {
                        c.fail(
                            &format!("{p}.if"),
                            format!("must be a set index below {n}, got {}", rule.set),
                        );
                    }
                    if rule.consequent >= m {
                        c.fail(
                            &format!("{p}.then"),
                            format!(
                                "must be a consequent index below {m}, got {}",
                                rule.consequent
                            ),
                        );
                    }
                    c.range(&format!("{p}.weight"), rule.weight, 0.0, true, 1.0);
                }
            }
        }
        for (i, y) in self.consequents.iter().enumerate() {
            c.within(&format!("{path}.consequents[{i}]"), *y, MAX_ABSCISSA);
        }
    }
}

/// A set's parameters: finite, within [`limits::MAX_ABSCISSA`], widths and
/// slopes positive, vertices in order (`b must be >= a (…), got …`).
fn check_membership(c: &mut Checker, p: &str, m: &Membership) {
    use limits::*;
    let ordered = |c: &mut Checker, names: &[&str], vs: &[f64]| {
        for (k, v) in names.iter().zip(vs) {
            c.within(&format!("{p}.{k}"), *v, MAX_ABSCISSA);
        }
        if c.failed() {
            return;
        }
        for j in 1..vs.len() {
            if vs[j] < vs[j - 1] {
                c.fail(
                    &format!("{p}.{}", names[j]),
                    format!(
                        "must be >= {} ({}), got {}",
                        names[j - 1],
                        crate::check::num(vs[j - 1]),
                        crate::check::num(vs[j])
                    ),
                );
            }
        }
    };
    match *m {
        Membership::Gaussian { center, width } => {
            c.within(&format!("{p}.center"), center, MAX_ABSCISSA);
            c.range(&format!("{p}.width"), width, 0.0, false, MAX_ABSCISSA);
        }
        Membership::Triangle { a, b, c: cc } => ordered(c, &["a", "b", "c"], &[a, b, cc]),
        Membership::Trapezoid { a, b, c: cc, d } => {
            ordered(c, &["a", "b", "c", "d"], &[a, b, cc, d])
        }
        Membership::Bell {
            center,
            width,
            slope,
        } => {
            c.within(&format!("{p}.center"), center, MAX_ABSCISSA);
            c.range(&format!("{p}.width"), width, 0.0, false, MAX_ABSCISSA);
            c.range(&format!("{p}.slope"), slope, 0.0, false, MAX_SLOPE);
        }
    }
}
