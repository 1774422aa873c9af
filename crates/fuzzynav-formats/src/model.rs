//! The files' common meaning: one input, one output, constant consequents,
//! weighted rules with one antecedent each.
//!
//! Both parsers produce a [`Model`] and both writers print one, so FIS and FLL
//! agree by construction; only `core.rs` knows how a model maps onto the
//! simulation core's controller. Abscissae are in the file's units (radians
//! for e) and Gaussians carry *our* width, `σ·√2`, already.

use fuzzynav::format_number as num;

/// A controller as the files describe it.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// The engine's or system's name (informative only).
    pub name: String,
    /// The input variable's name and range.
    pub input: Variable,
    /// The output variable's name and range.
    pub output: Variable,
    /// The input terms, in file order.
    pub sets: Vec<Set>,
    /// The output's constant terms, in file order.
    pub consequents: Vec<Constant>,
    /// The rules, in file order.
    pub rules: Vec<Rule>,
    /// Line of each set's definition (1-based; 0 when built, not parsed), for
    /// error messages about that set found after parsing.
    pub set_lines: Vec<usize>,
}

/// A variable's name and `[min, max]` range.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Its name as written in the file.
    pub name: String,
    /// `(min, max)`.
    pub range: (f64, f64),
    /// The line that turns the tools' clamp to the range on (fuzzylite's
    /// `lock-range: true`, `LockRange=1`), if one does.
    pub lock: Option<usize>,
}

/// One input term.
#[derive(Clone, Debug, PartialEq)]
pub struct Set {
    /// The term's name.
    pub label: String,
    /// Its membership function.
    pub shape: Membership,
}

/// A membership function: the core's own [`Membership`], so the readers
/// produce and the writers print exactly what a scenario holds.
pub use fuzzynav::Membership;

/// One constant output term.
#[derive(Clone, Debug, PartialEq)]
pub struct Constant {
    /// The term's name.
    pub label: String,
    /// Its value, rad/s.
    pub value: f64,
}

/// `if input is sets[set] then output is consequents[consequent] with weight`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rule {
    /// Index into [`Model::sets`].
    pub set: usize,
    /// Index into [`Model::consequents`].
    pub consequent: usize,
    /// In [0, 1].
    pub weight: f64,
}

/// Why these parameters are not a valid set, if they are not. Every
/// parameter must be finite; the orderings are those of spec §8 (equal
/// vertices allowed: degenerate edges follow fuzzylite, μ = 1 there).
pub fn problem(shape: &Membership) -> Option<String> {
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    match *shape {
        Membership::Gaussian { center, width } => {
            if !finite(&[center, width]) {
                Some("parameters must be finite".into())
            } else if width <= 0.0 {
                Some(format!(
                    "the Gaussian's σ must be > 0, got {}",
                    num(width / std::f64::consts::SQRT_2)
                ))
            } else {
                None
            }
        }
        Membership::Triangle { a, b, c } => {
            if !finite(&[a, b, c]) {
                Some("parameters must be finite".into())
            } else if !(a <= b && b <= c) {
                Some(format!(
                    "the triangle needs a ≤ b ≤ c, got {} {} {}",
                    num(a),
                    num(b),
                    num(c)
                ))
            } else {
                None
            }
        }
        Membership::Trapezoid { a, b, c, d } => {
            if !finite(&[a, b, c, d]) {
                Some("parameters must be finite".into())
            } else if !(a <= b && b <= c && c <= d) {
                Some(format!(
                    "the trapezoid needs a ≤ b ≤ c ≤ d, got {} {} {} {}",
                    num(a),
                    num(b),
                    num(c),
                    num(d)
                ))
            } else {
                None
            }
        }
        Membership::Bell {
            center,
            width,
            slope,
        } => {
            if !finite(&[center, width, slope]) {
                Some("parameters must be finite".into())
            } else if width <= 0.0 || slope <= 0.0 {
                Some(format!(
                    "the bell needs width > 0 and slope > 0, got width {width}, slope {slope}"
                ))
            } else {
                None
            }
        }
    }
}

impl Model {
    /// Whether the rules are exactly "set i → consequent i, weight 1" for
    /// every i, the core's implicit rule base (a document without `rules`).
    pub fn rules_are_identity(&self) -> bool {
        self.sets.len() == self.consequents.len()
            && self.rules.len() == self.sets.len()
            && self
                .rules
                .iter()
                .enumerate()
                .all(|(i, r)| r.set == i && r.consequent == i && r.weight == 1.0)
    }
}
