//! The search space of a general fuzzy controller (spec §16): every numeric
//! parameter of its terms (inputs' and outputs') and every rule weight.
//!
//! **Why a space of its own.** The paper's space ([`crate::Space`]) knows
//! what a set's centre and width are; a general controller may have any of
//! fuzzylite's terms, so this space classes each parameter by what it does
//! (a position on the variable's axis, a width or slope, or something fixed)
//! and moves it accordingly. The origin is the start controller:
//! - a **position** p moves by x·span/8 (span: the variable's range, 1 if
//!   unbounded) and stays within the range widened by half a span each side;
//!   the positions of an ordered term (Triangle, Trapezoid, Rectangle,
//!   PiShape, SShape, ZShape, SemiEllipse, a Discrete's abscissae) are put
//!   back in ascending order, so the term stays well formed;
//! - a **width or slope** w ≠ 0 becomes w·exp(x/2) (log scale: it keeps its
//!   sign and never reaches 0; a 0 moves by x·span/8);
//! - a rule **weight** moves by x/4 within [0, 1];
//! - a term's height, a Binary's direction and a Discrete's ordinates stay.
//!
//! A point decodes to FLL text (`fuzzynav_engine::write::fll`), which is
//! what the scenario stores and the batch runs.

use fuzzynav::general::GeneralLaw;
use fuzzynav::ScenarioError;
use fuzzynav_engine::term::Shape;
use fuzzynav_engine::{Engine, Term};

/// What a term's parameter is, for moving it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Role {
    Position,
    Width,
    Fixed,
}

/// The roles of a term's parameters, in [`Term::parameters`] order, and
/// whether its positions must stay in ascending order.
fn roles(t: &Term) -> (Vec<Role>, bool) {
    use Role::{Fixed as F, Position as P, Width as W};
    match &t.shape {
        Shape::Triangle(..) => (vec![P, P, P], true),
        Shape::Trapezoid(..) | Shape::PiShape(..) => (vec![P, P, P, P], true),
        Shape::Rectangle(..) | Shape::SShape(..) | Shape::ZShape(..) | Shape::SemiEllipse(..) => {
            (vec![P, P], true)
        }
        Shape::Gaussian(..) | Shape::Cosine(..) | Shape::Spike(..) | Shape::Sigmoid(..) => {
            (vec![P, W], false)
        }
        Shape::GaussianProduct(..) => (vec![P, W, P, W], false),
        Shape::Bell(..) => (vec![P, W, W], false),
        Shape::SigmoidDifference(..) | Shape::SigmoidProduct(..) => (vec![P, W, W, P], false),
        Shape::Ramp(..) | Shape::Concave(..) | Shape::Arc(..) => (vec![P, P], false),
        Shape::Binary(..) => (vec![P, F], false),
        Shape::Discrete(xs, _) => (xs.iter().flat_map(|_| [P, F]).collect(), true),
        Shape::Constant(_) => (vec![P], false),
        Shape::Linear(v) => (vec![W; v.len()], false),
    }
}

/// One free number: where it is and how it moves.
#[derive(Clone, Debug)]
enum Slot {
    /// Parameter `param` of term `term` of variable `var` (inputs first,
    /// then outputs).
    Term {
        var: usize,
        term: usize,
        param: usize,
        role: Role,
        span: f64,
        lo: f64,
        hi: f64,
    },
    /// The weight of rule `rule` of block `block`.
    Weight { block: usize, rule: usize },
}

/// The search space of one general controller.
#[derive(Clone, Debug)]
pub struct GeneralSpace {
    text: String,
    engine: Engine,
    slots: Vec<Slot>,
}

fn var_of(e: &Engine, v: usize) -> &fuzzynav_engine::Variable {
    if v < e.inputs.len() {
        &e.inputs[v].var
    } else {
        &e.outputs[v - e.inputs.len()].var
    }
}

fn var_of_mut(e: &mut Engine, v: usize) -> &mut fuzzynav_engine::Variable {
    let n = e.inputs.len();
    if v < n {
        &mut e.inputs[v].var
    } else {
        &mut e.outputs[v - n].var
    }
}

impl GeneralSpace {
    /// The space of the controller written as `fll`. Errors (path
    /// `params`) when it cannot be written back or has nothing to move.
    pub fn new(fll: &str) -> Result<GeneralSpace, ScenarioError> {
        let fail = |message: String| ScenarioError {
            path: "params".into(),
            message,
        };
        let law = GeneralLaw::compile(fll).map_err(|m| fail(format!("the controller {m}")))?;
        let engine = law.engine().clone();
        fuzzynav_engine::write::fll(&engine)
            .map_err(|m| fail(format!("the controller cannot be tuned: {m}")))?;
        let mut slots = Vec::new();
        for v in 0..engine.inputs.len() + engine.outputs.len() {
            let var = var_of(&engine, v);
            let span = if (var.maximum - var.minimum).is_finite() && var.maximum > var.minimum {
                var.maximum - var.minimum
            } else {
                1.0
            };
            let (lo, hi) = if span == 1.0 && !(var.maximum - var.minimum).is_finite() {
                (f64::NEG_INFINITY, f64::INFINITY)
            } else {
                (var.minimum - span / 2.0, var.maximum + span / 2.0)
            };
            for (term, t) in var.terms.iter().enumerate() {
                let p = t.parameters();
                for (param, role) in roles(t).0.into_iter().enumerate() {
                    // Infinite parameters (a shoulder at -inf) stay put.
                    if role != Role::Fixed && p[param].is_finite() {
                        slots.push(Slot::Term {
                            var: v,
                            term,
                            param,
                            role,
                            span,
                            lo,
                            hi,
                        });
                    }
                }
            }
        }
        for (block, b) in engine.blocks.iter().enumerate() {
            for rule in 0..b.rules.len() {
                slots.push(Slot::Weight { block, rule });
            }
        }
        if slots.is_empty() {
            return Err(fail(
                "all: the controller has no numeric parameter to tune".into(),
            ));
        }
        Ok(GeneralSpace {
            text: fll.to_string(),
            engine,
            slots,
        })
    }

    /// Number of coordinates d.
    pub fn dim(&self) -> usize {
        self.slots.len()
    }

    /// The start controller's text, as the scenario has it.
    pub fn start(&self) -> &str {
        &self.text
    }

    /// The controller at point `x` (length [`GeneralSpace::dim`]), as FLL.
    pub fn decode(&self, x: &[f64]) -> String {
        let mut e = self.engine.clone();
        // New parameter vectors per term, filled slot by slot.
        let mut params: Vec<Vec<Vec<f64>>> = (0..e.inputs.len() + e.outputs.len())
            .map(|v| var_of(&e, v).terms.iter().map(Term::parameters).collect())
            .collect();
        for (slot, &xi) in self.slots.iter().zip(x) {
            match *slot {
                Slot::Term {
                    var,
                    term,
                    param,
                    role,
                    span,
                    lo,
                    hi,
                } => {
                    let p = &mut params[var][term][param];
                    *p = match role {
                        Role::Width if *p != 0.0 => *p * fuzzynav::math::exp(xi / 2.0),
                        _ => (*p + xi * span / 8.0).clamp(lo, hi),
                    };
                }
                Slot::Weight { block, rule } => {
                    let r = &mut e.blocks[block].rules[rule];
                    r.weight = (r.weight + xi / 4.0).clamp(0.0, 1.0);
                }
            }
        }
        for (v, terms) in params.into_iter().enumerate() {
            let var = var_of_mut(&mut e, v);
            for (t, mut p) in terms.into_iter().enumerate() {
                let (roles, ordered) = roles(&var.terms[t]);
                if ordered {
                    // Sort the positions among themselves, leaving the fixed
                    // numbers (a Discrete's ordinates) where they are.
                    let at: Vec<usize> = (0..p.len())
                        .filter(|&i| roles[i] == Role::Position)
                        .collect();
                    let mut pos: Vec<f64> = at.iter().map(|&i| p[i]).collect();
                    pos.sort_by(f64::total_cmp);
                    for (&i, v) in at.iter().zip(pos) {
                        p[i] = v;
                    }
                }
                if let Ok(nt) = var.terms[t].with_parameters(&p) {
                    var.terms[t] = nt;
                }
            }
        }
        fuzzynav_engine::write::fll(&e).expect("names were checked when the space was made")
    }
}
