//! fuzzylite's operators: T-norms, S-norms and hedges, written as
//! pyfuzzylite 8.0.6 writes them (numpy's `minimum`/`maximum` propagate NaN).

use crate::term::{nmax, nmin};

/// A T-norm (conjunction, implication).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TNorm {
    /// a·b.
    AlgebraicProduct,
    /// max(0, a + b − 1).
    BoundedDifference,
    /// min(a, b) if max(a, b) = 1, else 0.
    DrasticProduct,
    /// ab / (2 − (a + b − ab)).
    EinsteinProduct,
    /// ab / (a + b − ab), 0 when a + b = 0.
    HamacherProduct,
    /// min(a, b).
    Minimum,
    /// min(a, b) if a + b > 1, else 0.
    NilpotentMinimum,
}

/// An S-norm (disjunction, aggregation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SNorm {
    /// a + b − ab.
    AlgebraicSum,
    /// min(1, a + b).
    BoundedSum,
    /// max(a, b) if min(a, b) = 0, else 1.
    DrasticSum,
    /// (a + b) / (1 + ab).
    EinsteinSum,
    /// (a + b − 2ab) / (1 − ab), 1 when ab = 1.
    HamacherSum,
    /// max(a, b).
    Maximum,
    /// max(a, b) if a + b < 1, else 1.
    NilpotentMaximum,
    /// (a + b) / max(1, a + b).
    NormalizedSum,
    /// a + b.
    UnboundedSum,
}

impl TNorm {
    /// Every T-norm with its fuzzylite name.
    pub const ALL: [(&'static str, TNorm); 7] = [
        ("AlgebraicProduct", TNorm::AlgebraicProduct),
        ("BoundedDifference", TNorm::BoundedDifference),
        ("DrasticProduct", TNorm::DrasticProduct),
        ("EinsteinProduct", TNorm::EinsteinProduct),
        ("HamacherProduct", TNorm::HamacherProduct),
        ("Minimum", TNorm::Minimum),
        ("NilpotentMinimum", TNorm::NilpotentMinimum),
    ];

    /// The T-norm of that fuzzylite name.
    pub fn from_name(name: &str) -> Option<TNorm> {
        TNorm::ALL.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
    }

    /// Its name in FLL, the inverse of [`TNorm::from_name`].
    pub fn name(self) -> &'static str {
        TNorm::ALL
            .iter()
            .find(|(_, t)| *t == self)
            .map(|(n, _)| *n)
            .expect("every TNorm is in TNorm::ALL")
    }

    /// T(a, b).
    pub fn compute(self, a: f64, b: f64) -> f64 {
        match self {
            TNorm::AlgebraicProduct => a * b,
            TNorm::BoundedDifference => nmax(0.0, a + b - 1.0),
            TNorm::DrasticProduct => {
                if nmax(a, b) == 1.0 {
                    nmin(a, b)
                } else {
                    0.0
                }
            }
            TNorm::EinsteinProduct => (a * b) / (2.0 - (a + b - a * b)),
            TNorm::HamacherProduct => {
                if a + b != 0.0 {
                    (a * b) / (a + b - a * b)
                } else {
                    0.0
                }
            }
            TNorm::Minimum => nmin(a, b),
            TNorm::NilpotentMinimum => {
                if a + b > 1.0 {
                    nmin(a, b)
                } else {
                    0.0
                }
            }
        }
    }
}

impl SNorm {
    /// Every S-norm with its fuzzylite name.
    pub const ALL: [(&'static str, SNorm); 9] = [
        ("AlgebraicSum", SNorm::AlgebraicSum),
        ("BoundedSum", SNorm::BoundedSum),
        ("DrasticSum", SNorm::DrasticSum),
        ("EinsteinSum", SNorm::EinsteinSum),
        ("HamacherSum", SNorm::HamacherSum),
        ("Maximum", SNorm::Maximum),
        ("NilpotentMaximum", SNorm::NilpotentMaximum),
        ("NormalizedSum", SNorm::NormalizedSum),
        ("UnboundedSum", SNorm::UnboundedSum),
    ];

    /// The S-norm of that fuzzylite name.
    pub fn from_name(name: &str) -> Option<SNorm> {
        SNorm::ALL.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
    }

    /// Its name in FLL, the inverse of [`SNorm::from_name`].
    pub fn name(self) -> &'static str {
        SNorm::ALL
            .iter()
            .find(|(_, s)| *s == self)
            .map(|(n, _)| *n)
            .expect("every SNorm is in SNorm::ALL")
    }

    /// S(a, b).
    pub fn compute(self, a: f64, b: f64) -> f64 {
        match self {
            SNorm::AlgebraicSum => a + b - (a * b),
            SNorm::BoundedSum => nmin(1.0, a + b),
            SNorm::DrasticSum => {
                if nmin(a, b) == 0.0 {
                    nmax(a, b)
                } else {
                    1.0
                }
            }
            SNorm::EinsteinSum => (a + b) / (1.0 + a * b),
            SNorm::HamacherSum => {
                if a * b != 1.0 {
                    (a + b - 2.0 * a * b) / (1.0 - a * b)
                } else {
                    1.0
                }
            }
            SNorm::Maximum => nmax(a, b),
            SNorm::NilpotentMaximum => {
                if a + b < 1.0 {
                    nmax(a, b)
                } else {
                    1.0
                }
            }
            SNorm::NormalizedSum => (a + b) / nmax(1.0, a + b),
            SNorm::UnboundedSum => a + b,
        }
    }
}

/// A hedge, applied to a membership degree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hedge {
    /// 1 whatever the degree (the proposition then names no term).
    Any,
    /// 2x² below ½, 1 − 2(1 − x)² above.
    Extremely,
    /// 1 − x.
    Not,
    /// √(x/2) below ½, 1 − √((1 − x)/2) above.
    Seldom,
    /// √x.
    Somewhat,
    /// x².
    Very,
}

impl Hedge {
    /// The hedge of that (lower-case) name.
    pub fn from_name(name: &str) -> Option<Hedge> {
        Some(match name {
            "any" => Hedge::Any,
            "extremely" => Hedge::Extremely,
            "not" => Hedge::Not,
            "seldom" => Hedge::Seldom,
            "somewhat" => Hedge::Somewhat,
            "very" => Hedge::Very,
            _ => return None,
        })
    }

    /// The hedged degree.
    pub fn apply(self, x: f64) -> f64 {
        match self {
            Hedge::Any => 1.0,
            Hedge::Extremely => {
                if x <= 0.5 {
                    2.0 * (x * x)
                } else {
                    let t = 1.0 - x;
                    1.0 - 2.0 * (t * t)
                }
            }
            Hedge::Not => 1.0 - x,
            Hedge::Seldom => {
                if x <= 0.5 {
                    (0.5 * x).sqrt()
                } else {
                    1.0 - (0.5 * (1.0 - x)).sqrt()
                }
            }
            Hedge::Somewhat => x.sqrt(),
            Hedge::Very => x * x,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `name` and `from_name` are inverses over the FLL names, so a norm
    /// written back (write.rs, the page's description) reads as itself.
    #[test]
    fn norm_names_round_trip() {
        for (n, t) in TNorm::ALL {
            assert_eq!(t.name(), n);
            assert_eq!(TNorm::from_name(t.name()), Some(t));
        }
        for (n, s) in SNorm::ALL {
            assert_eq!(s.name(), n);
            assert_eq!(SNorm::from_name(s.name()), Some(s));
        }
    }
}
