//! Membership functions μ(e) of the input sets (spec §8), and the geometry
//! the page's editor needs to draw and drag them (handles), so that the page
//! itself knows no shape formula.

use crate::math::{exp, ln, pow};
use serde::Serialize;

/// The shapes a set can take, by their JSON names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum Shape {
    /// `exp(−((e − center)/width)²)`, the paper's Eq. 8 (the default).
    Gaussian,
    /// Piecewise linear `a ≤ b ≤ c` (MATLAB `trimf`, fuzzylite `Triangle`).
    Triangle,
    /// Piecewise linear `a ≤ b ≤ c ≤ d` (MATLAB `trapmf`, fuzzylite `Trapezoid`).
    Trapezoid,
    /// Generalised bell `1 / (1 + |(e − center)/width|^(2·slope))`
    /// (MATLAB `gbellmf`, fuzzylite `Bell`).
    Bell,
}

impl Shape {
    /// Every shape, in the order the page's selector lists them.
    pub const ALL: [Shape; 4] = [
        Shape::Gaussian,
        Shape::Triangle,
        Shape::Trapezoid,
        Shape::Bell,
    ];

    /// The JSON name (`"gaussian"`, …).
    pub fn name(self) -> &'static str {
        match self {
            Shape::Gaussian => "gaussian",
            Shape::Triangle => "triangle",
            Shape::Trapezoid => "trapezoid",
            Shape::Bell => "bell",
        }
    }

    /// The shape with this JSON name, if the project knows it.
    pub fn from_name(name: &str) -> Option<Shape> {
        Shape::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The shape's parameters, in the document's (and the files') order.
    pub fn params(self) -> &'static [&'static str] {
        match self {
            Shape::Gaussian => &["center", "width"],
            Shape::Triangle => &["a", "b", "c"],
            Shape::Trapezoid => &["a", "b", "c", "d"],
            Shape::Bell => &["center", "width", "slope"],
        }
    }
}

/// A membership function. The JSON form is flat, `{"shape": "triangle",
/// "a": …, "b": …, "c": …}` beside the set's label, with `shape` absent for a
/// Gaussian (see [`super::FuzzySet`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Membership {
    /// `exp(−((e − center)/width)²)` (Eq. 8, no factor 2: MATLAB's and
    /// fuzzylite's σ is `width / √2`).
    Gaussian {
        /// Centre, radians.
        center: f64,
        /// Width, radians (> 0).
        width: f64,
    },
    /// 0 outside [a, c], 1 at b, linear in between.
    Triangle {
        /// Left foot.
        a: f64,
        /// Peak.
        b: f64,
        /// Right foot.
        c: f64,
    },
    /// 0 outside [a, d], 1 on [b, c], linear in between.
    Trapezoid {
        /// Left foot.
        a: f64,
        /// Left shoulder.
        b: f64,
        /// Right shoulder.
        c: f64,
        /// Right foot.
        d: f64,
    },
    /// `1 / (1 + |(e − center)/width|^(2·slope))`: μ = ½ at center ± width.
    Bell {
        /// Centre, radians.
        center: f64,
        /// Half-width at μ = ½, radians (> 0).
        width: f64,
        /// Steepness (> 0); the flank's slope at μ = ½ is `slope / (2·width)`.
        slope: f64,
    },
}

/// What dragging a handle changes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum HandleKind {
    /// Moves the whole set.
    Center,
    /// Changes the spread about the centre.
    Width,
    /// Changes a bell's steepness.
    Slope,
    /// Moves one vertex of a triangle or trapezoid.
    Vertex,
}

/// One draggable point of a set on the membership plot.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Handle {
    /// What dragging it changes.
    pub kind: HandleKind,
    /// The parameter it sets (`"b"`, `"width"`, …), for tooltips.
    pub param: &'static str,
    /// Abscissa, radians.
    pub e: f64,
    /// Ordinate μ, on the curve.
    pub mu: f64,
}

/// The bell's slope handle sits where μ = 0.9 on the left flank, i.e. at
/// `|z| = 9^(−1/(2·slope))`: always between the centre and the half-height,
/// so it stays on screen whenever the set does.
const BELL_SLOPE_MU: f64 = 0.9;

/// Smallest width or slope a drag can produce: a drag never makes a set invalid.
pub const MIN_DRAG: f64 = 0.005;

/// `√(ln 2)`: a Gaussian's μ is ½ at `center ± √(ln 2)·width`.
const SQRT_LN2: f64 = 0.832_554_611_157_697_7;

impl Membership {
    /// The set's shape.
    pub fn shape(&self) -> Shape {
        match self {
            Membership::Gaussian { .. } => Shape::Gaussian,
            Membership::Triangle { .. } => Shape::Triangle,
            Membership::Trapezoid { .. } => Shape::Trapezoid,
            Membership::Bell { .. } => Shape::Bell,
        }
    }

    /// The parameters in [`Shape::params`] order.
    pub fn params(&self) -> Vec<f64> {
        match *self {
            Membership::Gaussian { center, width } => vec![center, width],
            Membership::Triangle { a, b, c } => vec![a, b, c],
            Membership::Trapezoid { a, b, c, d } => vec![a, b, c, d],
            Membership::Bell {
                center,
                width,
                slope,
            } => vec![center, width, slope],
        }
    }

    /// The membership of `e`, in [0, 1]. Degenerate edges follow fuzzylite and
    /// MATLAB: with `a = b` the value at `a` is 1, not 0/0.
    #[inline]
    pub fn eval(&self, e: f64) -> f64 {
        match *self {
            Membership::Gaussian { center, width } => {
                let z = (e - center) / width;
                exp(-(z * z))
            }
            Membership::Triangle { a, b, c } => {
                if e < a || e > c {
                    0.0
                } else if e == b {
                    1.0
                } else if e < b {
                    (e - a) / (b - a)
                } else {
                    (c - e) / (c - b)
                }
            }
            Membership::Trapezoid { a, b, c, d } => {
                if e < a || e > d {
                    0.0
                } else if e < b {
                    (e - a) / (b - a)
                } else if e <= c {
                    1.0
                } else if e < d {
                    (d - e) / (d - c)
                } else {
                    0.0
                }
            }
            Membership::Bell {
                center,
                width,
                slope,
            } => 1.0 / (1.0 + pow(((e - center) / width).abs(), 2.0 * slope)),
        }
    }

    /// The set's centre: Gaussian and bell `center`, triangle `b`, trapezoid
    /// `(b + c) / 2`. The no-set-fires fallback uses the set nearest `e` by it.
    #[inline]
    pub fn center(&self) -> f64 {
        match *self {
            Membership::Gaussian { center, .. } | Membership::Bell { center, .. } => center,
            Membership::Triangle { b, .. } => b,
            Membership::Trapezoid { b, c, .. } => (b + c) / 2.0,
        }
    }

    /// The same set with every abscissa moved by `delta`.
    pub fn shifted(&self, delta: f64) -> Membership {
        match *self {
            Membership::Gaussian { center, width } => Membership::Gaussian {
                center: center + delta,
                width,
            },
            Membership::Triangle { a, b, c } => Membership::Triangle {
                a: a + delta,
                b: b + delta,
                c: c + delta,
            },
            Membership::Trapezoid { a, b, c, d } => Membership::Trapezoid {
                a: a + delta,
                b: b + delta,
                c: c + delta,
                d: d + delta,
            },
            Membership::Bell {
                center,
                width,
                slope,
            } => Membership::Bell {
                center: center + delta,
                width,
                slope,
            },
        }
    }

    /// The same set with its spread multiplied by `factor` (> 0) about
    /// [`Self::center`]; a bell keeps its slope.
    pub fn scaled(&self, factor: f64) -> Membership {
        let m = self.center();
        let s = |x: f64| m + (x - m) * factor;
        match *self {
            Membership::Gaussian { center, width } => Membership::Gaussian {
                center,
                width: width * factor,
            },
            Membership::Triangle { a, b, c } => Membership::Triangle {
                a: s(a),
                b,
                c: s(c),
            },
            Membership::Trapezoid { a, b, c, d } => Membership::Trapezoid {
                a: s(a),
                b: s(b),
                c: s(c),
                d: s(d),
            },
            Membership::Bell {
                center,
                width,
                slope,
            } => Membership::Bell {
                center,
                width: width * factor,
                slope,
            },
        }
    }

    /// Half the width at μ = ½ (for a symmetric set; the mean of both sides
    /// otherwise): what [`Self::with_shape`] keeps when it changes the shape.
    pub fn half_width(&self) -> f64 {
        match *self {
            Membership::Gaussian { width, .. } => SQRT_LN2 * width,
            Membership::Triangle { a, c, .. } => (c - a) / 4.0,
            Membership::Trapezoid { a, b, c, d } => ((d - a) + (c - b)) / 4.0,
            Membership::Bell { width, .. } => width,
        }
    }

    /// A symmetric set of `shape` with this centre and half-width at μ = ½
    /// (the page's shape selector): a Gaussian becomes the triangle, trapezoid
    /// or bell that crosses ½ at the same two points.
    pub fn with_shape(&self, shape: Shape) -> Membership {
        if shape == self.shape() {
            return *self;
        }
        Membership::symmetric(shape, self.center(), self.half_width().max(MIN_DRAG))
    }

    /// A symmetric set of `shape` centred at `center` whose μ is ½ at
    /// `center ± half` (the trapezoid's top is as wide as half its base is).
    pub fn symmetric(shape: Shape, center: f64, half: f64) -> Membership {
        match shape {
            Shape::Gaussian => Membership::Gaussian {
                center,
                width: half / SQRT_LN2,
            },
            Shape::Triangle => Membership::Triangle {
                a: center - 2.0 * half,
                b: center,
                c: center + 2.0 * half,
            },
            Shape::Trapezoid => Membership::Trapezoid {
                a: center - 1.5 * half,
                b: center - 0.5 * half,
                c: center + 0.5 * half,
                d: center + 1.5 * half,
            },
            Shape::Bell => Membership::Bell {
                center,
                width: half,
                slope: 2.0,
            },
        }
    }

    /// The editor's handles, in the order [`Self::with_handle`] numbers them:
    /// - Gaussian: centre (μ 1), then the width at `center − width` and
    ///   `center + width` (μ = e⁻¹);
    /// - triangle: vertices a, b, c; trapezoid: a, b, c, d;
    /// - bell: centre, width at `center + width` (μ ½), slope on the left
    ///   flank where μ = 0.9.
    pub fn handles(&self) -> Vec<Handle> {
        let h = |kind, param, e, mu| Handle { kind, param, e, mu };
        match *self {
            Membership::Gaussian { center, width } => {
                let m = exp(-1.0);
                vec![
                    h(HandleKind::Center, "center", center, 1.0),
                    h(HandleKind::Width, "width", center - width, m),
                    h(HandleKind::Width, "width", center + width, m),
                ]
            }
            Membership::Triangle { a, b, c } => vec![
                h(HandleKind::Vertex, "a", a, 0.0),
                h(HandleKind::Vertex, "b", b, 1.0),
                h(HandleKind::Vertex, "c", c, 0.0),
            ],
            Membership::Trapezoid { a, b, c, d } => vec![
                h(HandleKind::Vertex, "a", a, 0.0),
                h(HandleKind::Vertex, "b", b, 1.0),
                h(HandleKind::Vertex, "c", c, 1.0),
                h(HandleKind::Vertex, "d", d, 0.0),
            ],
            Membership::Bell {
                center,
                width,
                slope,
            } => {
                // |z|^(2s) = 1/μ − 1 = 1/9 at μ = 0.9.
                let z = pow(1.0 / BELL_SLOPE_MU - 1.0, 1.0 / (2.0 * slope));
                vec![
                    h(HandleKind::Center, "center", center, 1.0),
                    h(HandleKind::Width, "width", center + width, 0.5),
                    h(
                        HandleKind::Slope,
                        "slope",
                        center - z * width,
                        BELL_SLOPE_MU,
                    ),
                ]
            }
        }
    }

    /// The set after handle `i` of [`Self::handles`] is dragged to abscissa
    /// `e`. The result keeps the shape valid: vertices cannot pass their
    /// neighbours, widths and slopes stay at least [`MIN_DRAG`] (a slope at
    /// most `max_slope`). An unknown handle index returns the set unchanged.
    pub fn with_handle(&self, i: usize, e: f64, max_slope: f64) -> Membership {
        if !e.is_finite() {
            return *self;
        }
        match (*self, i) {
            (Membership::Gaussian { width, .. }, 0) => Membership::Gaussian { center: e, width },
            (Membership::Gaussian { center, .. }, 1) => Membership::Gaussian {
                center,
                width: (center - e).max(MIN_DRAG),
            },
            (Membership::Gaussian { center, .. }, 2) => Membership::Gaussian {
                center,
                width: (e - center).max(MIN_DRAG),
            },
            // max/min rather than clamp: never panics, even on a set the
            // validator has not seen.
            (Membership::Triangle { b, c, .. }, 0) => Membership::Triangle { a: e.min(b), b, c },
            (Membership::Triangle { a, c, .. }, 1) => Membership::Triangle {
                a,
                b: e.max(a).min(c),
                c,
            },
            (Membership::Triangle { a, b, .. }, 2) => Membership::Triangle { a, b, c: e.max(b) },
            (Membership::Trapezoid { b, c, d, .. }, 0) => Membership::Trapezoid {
                a: e.min(b),
                b,
                c,
                d,
            },
            (Membership::Trapezoid { a, c, d, .. }, 1) => Membership::Trapezoid {
                a,
                b: e.max(a).min(c),
                c,
                d,
            },
            (Membership::Trapezoid { a, b, d, .. }, 2) => Membership::Trapezoid {
                a,
                b,
                c: e.max(b).min(d),
                d,
            },
            (Membership::Trapezoid { a, b, c, .. }, 3) => Membership::Trapezoid {
                a,
                b,
                c,
                d: e.max(c),
            },
            (Membership::Bell { width, slope, .. }, 0) => Membership::Bell {
                center: e,
                width,
                slope,
            },
            (Membership::Bell { center, slope, .. }, 1) => Membership::Bell {
                center,
                width: (e - center).max(MIN_DRAG),
                slope,
            },
            (
                Membership::Bell {
                    center,
                    width,
                    slope,
                },
                2,
            ) => {
                // Invert |z|^(2s) = 1/9 for s, with z the handle's distance
                // from the centre in widths, kept strictly inside (0, 1).
                let z = ((center - e) / width).clamp(1e-6, 1.0 - 1e-6);
                let s = ln(1.0 / BELL_SLOPE_MU - 1.0) / (2.0 * ln(z));
                let slope = if s.is_finite() {
                    s.min(max_slope).max(MIN_DRAG)
                } else {
                    slope
                };
                Membership::Bell {
                    center,
                    width,
                    slope,
                }
            }
            _ => *self,
        }
    }
}
