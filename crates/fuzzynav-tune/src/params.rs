//! The search space: which numbers of the fuzzy controller the tuner moves,
//! and how a point of the optimiser's space becomes a valid controller.
//!
//! **This is the one module that reads or writes a fuzzy set's parameters**
//! (its centre and width). The core's set type is about to become a
//! `Membership` enum (`/work/notes/SCHEMA.md`: `center()`, `shifted(δ)`,
//! `scaled(f)`); [`center_of`], [`with_center`], [`width_of`] and
//! [`with_width`] are written against today's `FuzzySet { center, width }`
//! and are all that needs adapting then: moving a centre becomes
//! `shifted(new − center())`, a width factor becomes `scaled(f)`.
//!
//! The optimiser works in a normalised space `x ∈ ℝᵈ` whose origin is the
//! start controller: consequent `y = y₀ + x·ω_max/2`, centre
//! `c = c₀ + x·π/12`, width `w = w₀·exp(x/2)` (log scale, so a width never
//! reaches 0). Decoding then repairs the point into the validator's bounds:
//! consequents are clamped to ±ω_max (beyond it the ω clamp makes them
//! indistinguishable), centres to the input universe [−π/2, π/2] and put back
//! in ascending order (the sets keep their labels, NL stays leftmost), widths
//! to [w₀/20, π]. A start controller whose consequents rise with the sets
//! (every sensible steering law: the larger the error to the left, the
//! harder the turn left; spec §3's default) keeps them rising: the decoded
//! consequents are put back in ascending order too. Without this the search
//! finds controllers that barely turn at |e| = π/2, which look smooth on the
//! training fields and collide on others (docs/tuner.md). With `symmetric`, only the sets at and right of the middle
//! are free and the left half mirrors them (ω odd in e: y₋ᵢ = −yᵢ,
//! c₋ᵢ = −cᵢ, w₋ᵢ = wᵢ); a middle set keeps centre 0 and consequent 0.

use fuzzynav::math::exp;
use fuzzynav::{FuzzyController, FuzzySet, Membership, ScenarioError};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};

/// Which parameters the tuner searches.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum ParamKind {
    /// The rule consequents y_i (the default): the shape of the control
    /// curve between fixed sets.
    #[default]
    Consequents,
    /// The sets' centres.
    Centers,
    /// The sets' widths.
    Widths,
    /// Consequents, centres and widths together.
    All,
}

impl ParamKind {
    /// Every kind, in the order the CLI lists them.
    pub const ALL: [ParamKind; 4] = [
        ParamKind::Consequents,
        ParamKind::Centers,
        ParamKind::Widths,
        ParamKind::All,
    ];

    /// The name used on the CLI, in JSON and on the page.
    pub fn name(self) -> &'static str {
        match self {
            ParamKind::Consequents => "consequents",
            ParamKind::Centers => "centers",
            ParamKind::Widths => "widths",
            ParamKind::All => "all",
        }
    }

    /// The kind called `name`, if any.
    pub fn parse(name: &str) -> Option<ParamKind> {
        ParamKind::ALL.into_iter().find(|k| k.name() == name)
    }

    fn has(self, what: Part) -> bool {
        match self {
            ParamKind::All => true,
            ParamKind::Consequents => what == Part::Consequent,
            ParamKind::Centers => what == Part::Center,
            ParamKind::Widths => what == Part::Width,
        }
    }
}

/// One kind of number in the controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    Consequent,
    Center,
    Width,
}

/// One coordinate of the search space: a part of set `index` (and, with
/// symmetry, of its mirror).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Coord {
    part: Part,
    index: usize,
    mirror: Option<usize>,
}

/// The centre of a set ([`Membership::center`]).
pub fn center_of(s: &FuzzySet) -> f64 {
    s.membership.center()
}

/// A set moved so its centre is `c`: a Gaussian's or bell's `center` is set
/// to `c` exactly; a triangle or trapezoid is shifted whole.
pub fn with_center(s: &FuzzySet, c: f64) -> FuzzySet {
    let membership = match s.membership {
        Membership::Gaussian { width, .. } => Membership::Gaussian { center: c, width },
        Membership::Bell { width, slope, .. } => Membership::Bell {
            center: c,
            width,
            slope,
        },
        m => m.shifted(c - m.center()),
    };
    FuzzySet {
        membership,
        ..s.clone()
    }
}

/// The width of a set: a Gaussian's or bell's `width`, a triangle's or
/// trapezoid's half-width at μ = ½ ([`Membership::half_width`]).
pub fn width_of(s: &FuzzySet) -> Option<f64> {
    match s.membership {
        Membership::Gaussian { width, .. } | Membership::Bell { width, .. } => Some(width),
        m => Some(m.half_width()),
    }
}

/// A set with width `w`: set exactly for a Gaussian or bell, by scaling the
/// vertices about the centre for a triangle or trapezoid.
pub fn with_width(s: &FuzzySet, w: f64) -> FuzzySet {
    let membership = match s.membership {
        Membership::Gaussian { center, .. } => Membership::Gaussian { center, width: w },
        Membership::Bell { center, slope, .. } => Membership::Bell {
            center,
            width: w,
            slope,
        },
        m => m.scaled(w / m.half_width()),
    };
    FuzzySet {
        membership,
        ..s.clone()
    }
}

/// Largest relative difference still read as "mirrored" by `--symmetric`
/// (the default sets are exactly symmetric; a hand-typed file may be a few
/// ulps off).
const SYMMETRY_TOLERANCE: f64 = 1e-9;

/// Scale of one unit of a consequent coordinate, as a share of ω_max.
const CONSEQUENT_STEP: f64 = 0.5;
/// Scale of one unit of a centre coordinate, radians.
const CENTER_STEP: f64 = PI / 12.0;
/// Scale of one unit of a log-width coordinate.
const LOG_WIDTH_STEP: f64 = 0.5;
/// Narrowest width allowed, as a share of the start width.
const MIN_WIDTH_SHARE: f64 = 0.05;
/// Widest width allowed, radians: wider than the whole input universe.
const MAX_WIDTH: f64 = PI;

/// Why `f` is not mirrored about e = 0 (set i the mirror image of set
/// m − 1 − i, consequents opposite, a middle set centred on 0 with
/// consequent 0), or `None` if it is.
fn mirror_fault(f: &FuzzyController) -> Option<String> {
    let m = f.sets.len();
    for i in 0..m / 2 {
        let j = m - 1 - i;
        let (a, b) = (&f.sets[i], &f.sets[j]);
        let mirrored = close(center_of(a), -center_of(b))
            && match (width_of(a), width_of(b)) {
                (Some(x), Some(y)) => close(x, y),
                (None, None) => true,
                _ => false,
            }
            && match (f.consequents.get(i), f.consequents.get(j)) {
                (Some(&x), Some(&y)) => close(x, -y),
                _ => false,
            };
        if !mirrored {
            return Some(format!(
                "needs a controller mirrored about e = 0, but fuzzy.sets[{i}] and fuzzy.sets[{j}] (or their consequents) are not mirror images"
            ));
        }
    }
    if m % 2 == 1 {
        let mid = m / 2;
        let y = f.consequents.get(mid).copied().unwrap_or(0.0);
        if center_of(&f.sets[mid]).abs() > SYMMETRY_TOLERANCE || y.abs() > SYMMETRY_TOLERANCE {
            return Some(format!(
                "needs the middle set fuzzy.sets[{mid}] centred on 0 with consequent 0"
            ));
        }
    }
    None
}

/// Whether `f` is mirrored about e = 0, as `symmetric` requires: ω is then
/// odd in e.
pub fn is_mirrored(f: &FuzzyController) -> bool {
    mirror_fault(f).is_none()
}

/// The space searched: the start controller and the coordinates that move.
#[derive(Clone, Debug, PartialEq)]
pub struct Space {
    start: FuzzyController,
    omega_max: f64,
    kind: ParamKind,
    symmetric: bool,
    monotone: bool,
    coords: Vec<Coord>,
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= SYMMETRY_TOLERANCE * (1.0 + a.abs().max(b.abs()))
}

impl Space {
    /// The space of `kind` parameters of `start` (ω clamped to ±`omega_max`).
    ///
    /// Errors name the CLI flag (`params`, `symmetric`) in their path: a
    /// controller without the parameters asked for, centres out of order when
    /// they are to be searched, or `symmetric` on a controller that is not
    /// mirrored about e = 0.
    pub fn new(
        start: &FuzzyController,
        omega_max: f64,
        kind: ParamKind,
        symmetric: bool,
    ) -> Result<Space, ScenarioError> {
        let m = start.sets.len();
        let fail = |path: &str, message: String| ScenarioError {
            path: path.to_string(),
            message,
        };
        if kind.has(Part::Width) {
            if let Some(i) = start.sets.iter().position(|s| width_of(s).is_none()) {
                return Err(fail(
                    "params",
                    format!("{}: fuzzy.sets[{i}] has no width to tune", kind.name()),
                ));
            }
        }
        if kind.has(Part::Center) {
            for i in 1..m {
                if center_of(&start.sets[i]) < center_of(&start.sets[i - 1]) {
                    return Err(fail(
                        "params",
                        format!(
                            "{}: the centres must be in ascending order to be tuned, but fuzzy.sets[{i}] is left of fuzzy.sets[{}]",
                            kind.name(),
                            i - 1
                        ),
                    ));
                }
            }
        }
        if kind.has(Part::Consequent) && start.consequents.len() != m {
            return Err(fail(
                "params",
                format!(
                    "{}: needs one consequent per set ({m}), the controller has {}",
                    kind.name(),
                    start.consequents.len()
                ),
            ));
        }
        if symmetric {
            if let Some(message) = mirror_fault(start) {
                return Err(fail("symmetric", message));
            }
        }
        let mut coords = Vec::new();
        for part in [Part::Consequent, Part::Center, Part::Width] {
            if !kind.has(part) {
                continue;
            }
            for index in 0..m {
                let mirror = (m - 1 - index != index).then_some(m - 1 - index);
                if symmetric {
                    // The right half is free; the left half mirrors it.
                    if index < m / 2 {
                        continue;
                    }
                    if mirror.is_none() && part != Part::Width {
                        continue; // the middle set: centre 0, consequent 0
                    }
                    coords.push(Coord {
                        part,
                        index,
                        mirror,
                    });
                } else {
                    coords.push(Coord {
                        part,
                        index,
                        mirror: None,
                    });
                }
            }
        }
        if coords.is_empty() {
            return Err(fail(
                "params",
                format!(
                    "{}: the controller has no such parameter to tune",
                    kind.name()
                ),
            ));
        }
        let monotone = start.consequents.windows(2).all(|w| w[0] <= w[1]);
        Ok(Space {
            start: start.clone(),
            omega_max,
            kind,
            symmetric,
            monotone,
            coords,
        })
    }

    /// Number of coordinates d.
    pub fn dim(&self) -> usize {
        self.coords.len()
    }

    /// Which parameters are searched.
    pub fn kind(&self) -> ParamKind {
        self.kind
    }

    /// Whether the consequents are kept in ascending order (the start's are).
    pub fn monotone(&self) -> bool {
        self.monotone
    }

    /// Whether ω is kept odd in e.
    pub fn symmetric(&self) -> bool {
        self.symmetric
    }

    /// The start controller (the origin of the space), unchanged.
    pub fn start(&self) -> &FuzzyController {
        &self.start
    }

    /// The controller at point `x` (length [`Self::dim`]), repaired into the
    /// bounds described in the module documentation. The origin decodes to
    /// the start controller exactly.
    pub fn decode(&self, x: &[f64]) -> FuzzyController {
        let mut f = self.start.clone();
        let w = self.omega_max;
        for (coord, &v) in self.coords.iter().zip(x) {
            // A non-finite coordinate (an optimiser gone astray) stays at the start.
            let v = if v.is_finite() { v } else { 0.0 };
            let i = coord.index;
            match coord.part {
                Part::Consequent => {
                    let y = (self.start.consequents[i] + v * CONSEQUENT_STEP * w).clamp(-w, w);
                    f.consequents[i] = y;
                    if let Some(j) = coord.mirror.filter(|_| self.symmetric) {
                        f.consequents[j] = -y;
                    }
                }
                Part::Center => {
                    let lo = if self.symmetric { 0.0 } else { -FRAC_PI_2 };
                    let c0 = center_of(&self.start.sets[i]);
                    let c = (c0 + v * CENTER_STEP).clamp(lo, FRAC_PI_2);
                    f.sets[i] = with_center(&f.sets[i], c);
                    if let Some(j) = coord.mirror.filter(|_| self.symmetric) {
                        f.sets[j] = with_center(&f.sets[j], -c);
                    }
                }
                Part::Width => {
                    let w0 = width_of(&self.start.sets[i]).unwrap_or(1.0);
                    let width = if v == 0.0 {
                        w0
                    } else {
                        (w0 * exp(v * LOG_WIDTH_STEP))
                            .clamp(w0 * MIN_WIDTH_SHARE, MAX_WIDTH.max(w0))
                    };
                    f.sets[i] = with_width(&f.sets[i], width);
                    if let Some(j) = coord.mirror.filter(|_| self.symmetric) {
                        f.sets[j] = with_width(&f.sets[j], width);
                    }
                }
            }
        }
        if self.monotone && self.kind.has(Part::Consequent) {
            // A rising controller stays rising (the start is sorted, so the
            // origin still decodes to it exactly).
            f.consequents.sort_by(f64::total_cmp);
        }
        if self.kind.has(Part::Center) {
            // Set order: centres ascending, labels and widths staying in place.
            let mut centers: Vec<f64> = f.sets.iter().map(center_of).collect();
            centers.sort_by(f64::total_cmp);
            for (s, c) in f.sets.iter_mut().zip(centers) {
                *s = with_center(s, c);
            }
        }
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_origin_is_the_start_controller() {
        let start = FuzzyController::default();
        for kind in ParamKind::ALL {
            for symmetric in [false, true] {
                let s = Space::new(&start, 0.3, kind, symmetric).unwrap();
                assert_eq!(s.decode(&vec![0.0; s.dim()]), start, "{kind:?} {symmetric}");
            }
        }
        let s = Space::new(&start, 0.3, ParamKind::All, false).unwrap();
        assert_eq!(s.dim(), 21);
        let s = Space::new(&start, 0.3, ParamKind::All, true).unwrap();
        assert_eq!(s.dim(), 3 + 3 + 4);
    }

    #[test]
    fn symmetric_points_give_odd_controllers_in_bounds() {
        let start = FuzzyController::default();
        let s = Space::new(&start, 0.3, ParamKind::All, true).unwrap();
        let x: Vec<f64> = (0..s.dim()).map(|k| (k as f64 * 1.7).sin() * 3.0).collect();
        let f = s.decode(&x);
        for e in [-1.5, -0.7, -0.2, 0.1, 0.4, 1.2] {
            let a = f.output(e);
            let b = f.output(-e);
            assert!((a + b).abs() < 1e-12, "ω({e}) = {a}, ω(−e) = {b}");
        }
        for w in f.sets.windows(2) {
            assert!(center_of(&w[0]) <= center_of(&w[1]));
        }
        assert!(f.consequents.iter().all(|y| y.abs() <= 0.3));
        assert!(f
            .sets
            .iter()
            .all(|s| width_of(s).unwrap() > 0.0 && center_of(s).abs() <= FRAC_PI_2));
    }

    #[test]
    fn unfit_controllers_are_refused_naming_the_flag() {
        let mut lopsided = FuzzyController::default();
        lopsided.consequents[0] = -0.25;
        let e = Space::new(&lopsided, 0.3, ParamKind::Consequents, true).unwrap_err();
        assert_eq!(e.path, "symmetric");
        assert!(Space::new(&lopsided, 0.3, ParamKind::Consequents, false).is_ok());
        let mut shuffled = FuzzyController::default();
        shuffled.sets.swap(0, 1);
        let e = Space::new(&shuffled, 0.3, ParamKind::Centers, false).unwrap_err();
        assert_eq!(e.path, "params");
        assert!(e.message.contains("ascending"), "{e}");
        let one = FuzzyController {
            sets: vec![FuzzySet::gaussian("Z", 0.0, 0.5)],
            consequents: vec![0.0],
            rules: None,
        };
        // One set centred on 0, symmetric: nothing but its width can move.
        let e = Space::new(&one, 0.3, ParamKind::Consequents, true).unwrap_err();
        assert_eq!(e.path, "params");
        assert_eq!(
            Space::new(&one, 0.3, ParamKind::Widths, true)
                .unwrap()
                .dim(),
            1
        );
    }

    #[test]
    fn kinds_parse_by_name() {
        for k in ParamKind::ALL {
            assert_eq!(ParamKind::parse(k.name()), Some(k));
        }
        assert_eq!(ParamKind::parse("slopes"), None);
    }
}
