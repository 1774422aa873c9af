//! Controllers: the map from heading error e to angular velocity ω (spec §3).
//!
//! Every controller sees the same planner output; they differ only here.

use crate::check::Checker;
use crate::fuzzy::{Explanation, FuzzyController, FuzzyEngine};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// The controllers a scenario can run, one robot each.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum ControllerKind {
    /// The paper's zero-order Sugeno controller (§3.C, Eqs. 8–9).
    Fuzzy,
    /// Savkin & Wang's bang-bang law, `ω = ω_max · sign(e)` (the paper's Eq. 10).
    Sign,
    /// The classical boundary-layer fix for chattering,
    /// `ω = ω_max · clamp(e / b, −1, 1)`.
    Saturation,
}

impl ControllerKind {
    /// Every kind, in display order.
    pub const ALL: [ControllerKind; 3] = [Self::Fuzzy, Self::Sign, Self::Saturation];

    /// The name used in JSON, the CLI and the page.
    pub fn name(self) -> &'static str {
        match self {
            Self::Fuzzy => "fuzzy",
            Self::Sign => "sign",
            Self::Saturation => "saturation",
        }
    }
}

impl std::fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A controller ready to evaluate: its kind and the parameters it needs.
#[derive(Clone, Debug, PartialEq)]
pub enum Controller {
    /// Sugeno fuzzy controller, compiled ([`Controller::fuzzy`]).
    Fuzzy(FuzzyEngine),
    /// Bang-bang sign law.
    Sign,
    /// Linear inside the boundary layer `|e| < boundary`, saturated outside.
    Saturation {
        /// Boundary-layer half-width b, radians (> 0).
        boundary: f64,
    },
    /// A fuzzy controller the general engine runs, reading any of the
    /// signals (spec §16; only with the `engine` feature).
    #[cfg(feature = "engine")]
    General(Box<crate::general::GeneralLaw>),
}

/// Clamps a heading error to the fuzzy input universe [−π/2, π/2]: the
/// input clamp of every law that reads e alone, written here once (the
/// fuzzy module computes on the clamped e it is given).
#[inline]
pub fn clamp_error(e: f64) -> f64 {
    e.clamp(-FRAC_PI_2, FRAC_PI_2)
}

/// Clamps a law's ω to ±`omega_max`: the output clamp of every law, the
/// general one's and the rule viewer's account included, written here once.
#[inline]
fn clamp_omega(w: f64, omega_max: f64) -> f64 {
    w.clamp(-omega_max, omega_max)
}

impl Controller {
    /// The fuzzy controller of a document, compiled for evaluation.
    pub fn fuzzy(f: &FuzzyController) -> Controller {
        Controller::Fuzzy(f.compile())
    }

    /// The kind of this controller.
    pub fn kind(&self) -> ControllerKind {
        match self {
            Controller::Fuzzy(_) => ControllerKind::Fuzzy,
            Controller::Sign => ControllerKind::Sign,
            Controller::Saturation { .. } => ControllerKind::Saturation,
            #[cfg(feature = "engine")]
            Controller::General(_) => ControllerKind::Fuzzy,
        }
    }

    /// ω for heading error `e`: e is clamped to [−π/2, π/2], ω to ±`omega_max`.
    ///
    /// A general controller (spec §16) reads `e` unclamped, its other
    /// signals as 0, on a copy of its state: this is its curve over e, for
    /// plots and `eval`; a robot steps it with [`Controller::command`].
    #[inline]
    pub fn omega(&self, e: f64, omega_max: f64) -> f64 {
        #[cfg(feature = "engine")]
        if let Controller::General(_) = self {
            let s = crate::signals::Signals {
                heading_error: e,
                ..Default::default()
            };
            return self.peek(&s, omega_max);
        }
        let e = clamp_error(e);
        let w = match self {
            Controller::Fuzzy(f) => f.output(e),
            Controller::Sign => {
                if e > 0.0 {
                    omega_max
                } else if e < 0.0 {
                    -omega_max
                } else {
                    0.0
                }
            }
            Controller::Saturation { boundary } => omega_max * (e / boundary).clamp(-1.0, 1.0),
            #[cfg(feature = "engine")]
            Controller::General(_) => unreachable!("answered above"),
        };
        clamp_omega(w, omega_max)
    }

    /// The rule viewer's account of the ω [`Controller::omega`] gives at
    /// heading error `e`, with the same clamps (so its `omega` is that ω bit
    /// for bit); `None` for a law that has no rules to show.
    pub fn explain(&self, e: f64, omega_max: f64) -> Option<Explanation> {
        match self {
            Controller::Fuzzy(f) => Some(f.explain(e, omega_max)),
            _ => None,
        }
    }

    /// The robot's ω at one step, from the signals the world computed
    /// (spec §16): the paper's laws read e alone ([`Controller::omega`],
    /// the same arithmetic), a general controller every signal it binds.
    /// A general controller's NaN (no rule fired, no default) steers
    /// straight, ω = 0, as a robot cannot turn at an undefined rate; its ω
    /// is clamped to ±`omega_max` like every law's.
    #[inline]
    pub fn command(&mut self, s: &crate::signals::Signals, omega_max: f64) -> f64 {
        match self {
            #[cfg(feature = "engine")]
            Controller::General(g) => {
                let w = g.command(s);
                if w.is_nan() {
                    0.0
                } else {
                    clamp_omega(w, omega_max)
                }
            }
            _ => self.omega(s.heading_error, omega_max),
        }
    }

    /// What [`Controller::command`] would answer, leaving this controller's
    /// state alone (a general controller answers on a copy, so the step it
    /// really takes later starts from the same state).
    pub fn peek(&self, s: &crate::signals::Signals, omega_max: f64) -> f64 {
        match self {
            #[cfg(feature = "engine")]
            Controller::General(_) => self.clone().command(s, omega_max),
            _ => self.omega(s.heading_error, omega_max),
        }
    }
}

// The rule viewer's entry points are methods of the fuzzy document and its
// engine, but they live here, beside the clamps they apply, so that the
// fuzzy module stays a leaf that knows nothing of robots or their limits.
impl FuzzyController {
    /// How the controller turns heading error `e` into ω, for the rule
    /// viewer: `e` is clamped and ω computed exactly as the simulation does
    /// ([`FuzzyEngine::explain`]).
    pub fn explain(&self, e: f64, omega_max: f64) -> Explanation {
        self.compile().explain(e, omega_max)
    }
}

impl FuzzyEngine {
    /// The rule viewer's account of one evaluation at `e`, inside the
    /// clamps every law runs in (e to [−π/2, π/2], ω to ±`omega_max`), so
    /// its `omega` is exactly what [`Controller::omega`] gives.
    pub fn explain(&self, e: f64, omega_max: f64) -> Explanation {
        let mut x = self.explanation(clamp_error(e));
        x.omega = clamp_omega(x.omega, omega_max);
        x
    }
}

impl ControllerKind {
    /// The kind named `name` in documents (`"fuzzy"`, `"sign"`,
    /// `"saturation"`), if any.
    pub fn from_name(name: &str) -> Option<ControllerKind> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }
}

/// Limits of a document's `controllers` list (spec §12).
pub mod limits {
    /// Most controllers (robots) in one document.
    pub const MAX_CONTROLLERS: usize = 8;
    /// Longest controller name, in characters.
    pub const MAX_CONTROLLER_NAME: usize = 40;
    /// Longest `fll` text of a controller, in bytes (the formats' 1 MiB
    /// file limit would let one robot's controller dwarf the scenario).
    pub const MAX_FLL_BYTES: usize = 256 * 1024;
    /// Largest saturation boundary b, radians (0 < b ≤ π): a heading error is
    /// never larger than π, so a wider linear band would be meaningless.
    pub const MAX_BOUNDARY: f64 = std::f64::consts::PI;
}

/// Whether `name` is a valid controller name: 1 to
/// [`limits::MAX_CONTROLLER_NAME`] characters of `a–z 0–9 - _ .`.
pub fn valid_name(name: &str) -> bool {
    (1..=limits::MAX_CONTROLLER_NAME).contains(&name.len())
        && name
            .bytes()
            .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b"-_.".contains(&b))
}

/// A controller written as an object in a version-3 document (spec §12):
/// its own name, its kind, and optionally its own parameters, which
/// override the document's top-level `fuzzy` / `saturation` for it alone.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct NamedController {
    /// The robot's name in every output (1–40 characters of `a–z 0–9 - _ .`,
    /// unique in the list).
    pub name: String,
    /// Which law it runs.
    pub kind: ControllerKind,
    /// Its own fuzzy controller (kind `fuzzy` only); absent: the document's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fuzzy: Option<FuzzyController>,
    /// Its own boundary layer b, radians (kind `saturation` only); absent:
    /// the document's `saturation.boundary`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub boundary: Option<f64>,
    /// A fuzzy controller of any shape, as fuzzylite's FLL text, run by the
    /// general engine with its inputs bound by name to the world's signals
    /// (kind `fuzzy` only, instead of `fuzzy`; spec §16).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fll: Option<String>,
}

/// One entry of a document's `controllers`: a kind's name (`"fuzzy"`, what
/// every version-1 and -2 document says: named after its kind, with the
/// document's parameters) or an object (version 3).
///
/// It serializes as it was written, so a document keeps its bytes.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(untagged)]
pub enum ControllerEntry {
    /// A string: `{ "name": K, "kind": K }` with the top-level parameters.
    Kind(ControllerKind),
    /// An object with its own name and, optionally, parameters.
    Named(NamedController),
}

impl From<ControllerKind> for ControllerEntry {
    fn from(k: ControllerKind) -> Self {
        ControllerEntry::Kind(k)
    }
}

impl ControllerEntry {
    /// The robot's name in every output.
    pub fn name(&self) -> &str {
        match self {
            ControllerEntry::Kind(k) => k.name(),
            ControllerEntry::Named(n) => &n.name,
        }
    }

    /// The law it runs.
    pub fn kind(&self) -> ControllerKind {
        match self {
            ControllerEntry::Kind(k) => *k,
            ControllerEntry::Named(n) => n.kind,
        }
    }

    /// Its own fuzzy controller, if it has one.
    pub fn own_fuzzy(&self) -> Option<&FuzzyController> {
        match self {
            ControllerEntry::Named(n) => n.fuzzy.as_ref(),
            ControllerEntry::Kind(_) => None,
        }
    }

    /// Its FLL text, if the general engine runs it (spec §16).
    pub fn own_fll(&self) -> Option<&str> {
        match self {
            ControllerEntry::Named(n) => n.fll.as_deref(),
            ControllerEntry::Kind(_) => None,
        }
    }

    /// Its own saturation boundary, if it has one.
    pub fn own_boundary(&self) -> Option<f64> {
        match self {
            ControllerEntry::Named(n) => n.boundary,
            ControllerEntry::Kind(_) => None,
        }
    }
}

impl<'de> Deserialize<'de> for ControllerEntry {
    /// A string reads as a kind (with serde's "unknown variant" error, as
    /// before objects existed), a map as a [`NamedController`], so errors
    /// keep naming the field inside the object.
    fn deserialize<D: serde::Deserializer<'de>>(de: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = ControllerEntry;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a controller kind (\"fuzzy\", \"sign\", \"saturation\") or an object {name, kind, …}")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<ControllerEntry, E> {
                use serde::de::IntoDeserializer;
                ControllerKind::deserialize(v.into_deserializer()).map(ControllerEntry::Kind)
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                map: A,
            ) -> Result<ControllerEntry, A::Error> {
                NamedController::deserialize(serde::de::value::MapAccessDeserializer::new(map))
                    .map(ControllerEntry::Named)
            }
        }
        de.deserialize_any(V)
    }
}

/// Whether outputs give each robot's `kind` beside its name: when some
/// controller is written as an object, so names may differ from kinds.
/// When every entry is a string its name is its kind, and leaving `kind` out
/// keeps version-1 and -2 documents' outputs byte for byte. It depends on
/// the list alone, so `merge` of a batch's shards decides as the batch did.
pub fn shows_kinds(controllers: &[ControllerEntry]) -> bool {
    controllers
        .iter()
        .any(|e| matches!(e, ControllerEntry::Named(_)))
}

/// Checks a `controllers` list (spec §12): 1 to
/// [`limits::MAX_CONTROLLERS`] entries, every name valid and used once, an
/// object's own parameters only for its kind and within their bounds. The
/// document's version is the scenario validator's to check.
pub(crate) fn check_controllers(c: &mut Checker, path: &str, list: &[ControllerEntry]) {
    if list.is_empty() {
        c.fail(path, "must name at least one controller".into());
    }
    if list.len() > limits::MAX_CONTROLLERS {
        c.fail(
            path,
            format!(
                "must have at most {} entries, got {}",
                limits::MAX_CONTROLLERS,
                list.len()
            ),
        );
    }
    for (i, e) in list.iter().enumerate() {
        let first = list[..i].iter().position(|p| p.name() == e.name());
        let n = match e {
            ControllerEntry::Kind(k) => {
                if first.is_some() {
                    c.fail(&format!("{path}[{i}]"), format!("names \"{k}\" twice"));
                }
                continue;
            }
            ControllerEntry::Named(n) => n,
        };
        if !valid_name(&n.name) {
            c.fail(
                &format!("{path}[{i}].name"),
                format!(
                    "must be 1 to {} characters of a-z 0-9 - _ ., got {:?}",
                    limits::MAX_CONTROLLER_NAME,
                    n.name
                ),
            );
        } else if let Some(j) = first {
            c.fail(
                &format!("{path}[{i}].name"),
                format!("must be unique, got {:?}, the name of {path}[{j}]", n.name),
            );
        }
        if let Some(f) = &n.fuzzy {
            if n.kind == ControllerKind::Fuzzy {
                f.check(c, &format!("{path}[{i}].fuzzy"));
            } else {
                c.fail(
                    &format!("{path}[{i}].fuzzy"),
                    format!(
                        "is only for kind \"fuzzy\", this controller's kind is \"{}\"",
                        n.kind
                    ),
                );
            }
        }
        if let Some(text) = &n.fll {
            check_fll(c, &format!("{path}[{i}]"), n, text);
        }
        if let Some(b) = n.boundary {
            if n.kind == ControllerKind::Saturation {
                c.range(
                    &format!("{path}[{i}].boundary"),
                    b,
                    0.0,
                    false,
                    limits::MAX_BOUNDARY,
                );
            } else {
                c.fail(
                    &format!("{path}[{i}].boundary"),
                    format!(
                        "is only for kind \"saturation\", this controller's kind is \"{}\"",
                        n.kind
                    ),
                );
            }
        }
    }
}

/// Checks a named controller's `fll` (spec §16): kind `fuzzy`, not beside
/// its own `fuzzy`, at most [`limits::MAX_FLL_BYTES`], and, with the
/// general engine built in, a file the engine runs with every input bound.
fn check_fll(c: &mut Checker, at: &str, n: &NamedController, text: &str) {
    let path = format!("{at}.fll");
    if n.kind != ControllerKind::Fuzzy {
        c.fail(
            &path,
            format!(
                "is only for kind \"fuzzy\", this controller's kind is \"{}\"",
                n.kind
            ),
        );
    } else if n.fuzzy.is_some() {
        c.fail(
            &path,
            format!("cannot stand beside {at}.fuzzy: a controller is one or the other"),
        );
    } else if text.len() > limits::MAX_FLL_BYTES {
        c.fail(
            &path,
            format!(
                "must be at most {} bytes, got {}",
                limits::MAX_FLL_BYTES,
                text.len()
            ),
        );
    } else {
        #[cfg(feature = "engine")]
        if let Err(m) = crate::general::GeneralLaw::compile(text) {
            c.fail(&path, m);
        }
        #[cfg(not(feature = "engine"))]
        c.fail(
            &path,
            "needs the general fuzzy engine, which this build leaves out (the page loads it with its whole module)"
                .into(),
        );
    }
}

impl PartialEq<ControllerKind> for ControllerEntry {
    /// Whether this entry is the string `kind` (what every entry of a
    /// version-1 or -2 document is).
    fn eq(&self, kind: &ControllerKind) -> bool {
        matches!(self, ControllerEntry::Kind(k) if k == kind)
    }
}
