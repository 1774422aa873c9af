//! fuzzylite's terms (every one but `Function`), with pyfuzzylite 8.0.6's
//! formulas written in the same order of operations, so the results agree
//! to the last bit wherever the transcendental functions do.
//!
//! A membership at a NaN input is NaN (pyfuzzylite multiplies by a NaN
//! mask), except for `Constant` and `Linear`, which ignore x.

use crate::math;

/// A term's shape and parameters, in fuzzylite's parameter order.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Left, top, right.
    Triangle(f64, f64, f64),
    /// Bottom-left, top-left, top-right, bottom-right.
    Trapezoid(f64, f64, f64, f64),
    /// Start, end.
    Rectangle(f64, f64),
    /// Mean, standard deviation.
    Gaussian(f64, f64),
    /// Mean A, σ A, mean B, σ B.
    GaussianProduct(f64, f64, f64, f64),
    /// Centre, width, slope.
    Bell(f64, f64, f64),
    /// Bottom-left, top-left, top-right, bottom-right.
    PiShape(f64, f64, f64, f64),
    /// Start, end.
    SShape(f64, f64),
    /// Start, end.
    ZShape(f64, f64),
    /// Inflection, slope.
    Sigmoid(f64, f64),
    /// Left, rising, falling, right.
    SigmoidDifference(f64, f64, f64, f64),
    /// Left, rising, falling, right.
    SigmoidProduct(f64, f64, f64, f64),
    /// Start, end.
    Ramp(f64, f64),
    /// Centre, width.
    Cosine(f64, f64),
    /// Inflection, end.
    Concave(f64, f64),
    /// Centre, width.
    Spike(f64, f64),
    /// Start, direction.
    Binary(f64, f64),
    /// Start, end (a quarter circle).
    Arc(f64, f64),
    /// Start, end (half an ellipse).
    SemiEllipse(f64, f64),
    /// Abscissae (non-decreasing) and ordinates, interpolated linearly.
    Discrete(Vec<f64>, Vec<f64>),
    /// A constant value (Takagi–Sugeno).
    Constant(f64),
    /// Coefficients of the inputs, then an optional constant (Takagi–Sugeno).
    Linear(Vec<f64>),
}

/// A named term: its shape and its height (1 unless written).
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// The name rules refer to.
    pub name: String,
    /// The shape.
    pub shape: Shape,
    /// The height the shape is scaled by (fuzzylite's optional last parameter).
    pub height: f64,
}

/// What a weighted defuzzifier does with a term's activation degree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `Constant` or `Linear`: evaluated (Takagi–Sugeno).
    TakagiSugeno,
    /// Monotonic: inverted at the degree (Tsukamoto).
    Tsukamoto,
    /// Any other: its membership at the degree (fuzzylite's `Automatic`).
    Automatic,
}

/// The names fuzzylite's factory knows, with the number of parameters each
/// takes before the optional height (`None`: any number).
pub const NAMES: &[(&str, Option<usize>)] = &[
    ("Triangle", Some(3)),
    ("Trapezoid", Some(4)),
    ("Rectangle", Some(2)),
    ("Gaussian", Some(2)),
    ("GaussianProduct", Some(4)),
    ("Bell", Some(3)),
    ("PiShape", Some(4)),
    ("SShape", Some(2)),
    ("ZShape", Some(2)),
    ("Sigmoid", Some(2)),
    ("SigmoidDifference", Some(4)),
    ("SigmoidProduct", Some(4)),
    ("Ramp", Some(2)),
    ("Cosine", Some(2)),
    ("Concave", Some(2)),
    ("Spike", Some(2)),
    ("Binary", Some(2)),
    ("Arc", Some(2)),
    ("SemiEllipse", Some(2)),
    ("Discrete", None),
    ("Constant", Some(1)),
    ("Linear", None),
];

/// numpy's `minimum`: NaN if either is NaN.
pub(crate) fn nmin(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else if a < b {
        a
    } else {
        b
    }
}

/// numpy's `maximum`: NaN if either is NaN.
pub(crate) fn nmax(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else if a > b {
        a
    } else {
        b
    }
}

/// `b` as 0 or 1, as numpy multiplies a boolean.
fn bit(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

impl Term {
    /// Builds a term from a fuzzylite class name and its parameters as
    /// written (with the optional trailing height), or says what is wrong.
    pub fn from_fuzzylite(name: &str, class: &str, p: &[f64]) -> Result<Term, String> {
        let Some(&(_, required)) = NAMES.iter().find(|(n, _)| *n == class) else {
            if class == "Function" {
                return Err("the term type Function (formulas) is not supported".into());
            }
            return Err(format!("unknown term type \"{class}\""));
        };
        let mut height = 1.0;
        let v: Vec<f64> = match required {
            Some(1) => {
                // Constant takes no height.
                if p.len() != 1 {
                    return Err(format!("{class} expects 1 parameter, got {}", p.len()));
                }
                p.to_vec()
            }
            Some(n) => {
                if p.len() == n + 1 {
                    height = p[n];
                    p[..n].to_vec()
                } else if p.len() == n {
                    p.to_vec()
                } else {
                    return Err(format!(
                        "{class} expects {n} parameters (or {} with the height), got {}",
                        n + 1,
                        p.len()
                    ));
                }
            }
            None => p.to_vec(),
        };
        let shape = match class {
            "Triangle" => Shape::Triangle(v[0], v[1], v[2]),
            "Trapezoid" => Shape::Trapezoid(v[0], v[1], v[2], v[3]),
            "Rectangle" => Shape::Rectangle(v[0], v[1]),
            "Gaussian" => Shape::Gaussian(v[0], v[1]),
            "GaussianProduct" => Shape::GaussianProduct(v[0], v[1], v[2], v[3]),
            "Bell" => Shape::Bell(v[0], v[1], v[2]),
            "PiShape" => Shape::PiShape(v[0], v[1], v[2], v[3]),
            "SShape" => Shape::SShape(v[0], v[1]),
            "ZShape" => Shape::ZShape(v[0], v[1]),
            "Sigmoid" => Shape::Sigmoid(v[0], v[1]),
            "SigmoidDifference" => Shape::SigmoidDifference(v[0], v[1], v[2], v[3]),
            "SigmoidProduct" => Shape::SigmoidProduct(v[0], v[1], v[2], v[3]),
            "Ramp" => Shape::Ramp(v[0], v[1]),
            "Cosine" => Shape::Cosine(v[0], v[1]),
            "Concave" => Shape::Concave(v[0], v[1]),
            "Spike" => Shape::Spike(v[0], v[1]),
            "Binary" => Shape::Binary(v[0], v[1]),
            "Arc" => Shape::Arc(v[0], v[1]),
            "SemiEllipse" => Shape::SemiEllipse(v[0], v[1]),
            "Constant" => Shape::Constant(v[0]),
            "Linear" => Shape::Linear(v),
            "Discrete" => {
                // An odd count ends with the height, as fuzzylite reads it.
                let mut v = v;
                if v.len() % 2 == 1 {
                    height = v.pop().unwrap_or(1.0);
                }
                if v.is_empty() {
                    return Err("Discrete needs at least one x y pair".into());
                }
                let xs: Vec<f64> = v.iter().step_by(2).copied().collect();
                let ys: Vec<f64> = v.iter().skip(1).step_by(2).copied().collect();
                if xs
                    .windows(2)
                    .any(|w| w[0].partial_cmp(&w[1]).map_or(true, |o| o.is_gt()))
                {
                    return Err(
                        "Discrete needs its x values in non-decreasing order (interpolation is undefined otherwise)"
                            .into(),
                    );
                }
                Shape::Discrete(xs, ys)
            }
            _ => unreachable!("every name of NAMES has an arm"),
        };
        Ok(Term {
            name: name.to_string(),
            shape,
            height,
        })
    }

    /// The fuzzylite class name.
    pub fn class(&self) -> &'static str {
        match self.shape {
            Shape::Triangle(..) => "Triangle",
            Shape::Trapezoid(..) => "Trapezoid",
            Shape::Rectangle(..) => "Rectangle",
            Shape::Gaussian(..) => "Gaussian",
            Shape::GaussianProduct(..) => "GaussianProduct",
            Shape::Bell(..) => "Bell",
            Shape::PiShape(..) => "PiShape",
            Shape::SShape(..) => "SShape",
            Shape::ZShape(..) => "ZShape",
            Shape::Sigmoid(..) => "Sigmoid",
            Shape::SigmoidDifference(..) => "SigmoidDifference",
            Shape::SigmoidProduct(..) => "SigmoidProduct",
            Shape::Ramp(..) => "Ramp",
            Shape::Cosine(..) => "Cosine",
            Shape::Concave(..) => "Concave",
            Shape::Spike(..) => "Spike",
            Shape::Binary(..) => "Binary",
            Shape::Arc(..) => "Arc",
            Shape::SemiEllipse(..) => "SemiEllipse",
            Shape::Discrete(..) => "Discrete",
            Shape::Constant(..) => "Constant",
            Shape::Linear(..) => "Linear",
        }
    }

    /// How a weighted defuzzifier of type `Automatic` treats this term.
    pub fn kind(&self) -> Kind {
        match self.shape {
            Shape::Constant(_) | Shape::Linear(_) => Kind::TakagiSugeno,
            Shape::Arc(..)
            | Shape::Concave(..)
            | Shape::Ramp(..)
            | Shape::Sigmoid(..)
            | Shape::SShape(..)
            | Shape::ZShape(..) => Kind::Tsukamoto,
            _ => Kind::Automatic,
        }
    }

    /// The membership at `x`; `inputs` are the engine's input values, which
    /// only `Linear` reads.
    pub fn membership(&self, x: f64, inputs: &[f64]) -> f64 {
        let h = self.height;
        // pyfuzzylite writes `height * where(isnan(x), nan, 1) * shape`.
        let hm = if x.is_nan() { f64::NAN } else { h };
        match self.shape {
            Shape::Triangle(a, b, c) => {
                let v = if x < a || x > c {
                    0.0
                } else if x == b
                    || (a == f64::NEG_INFINITY && x < b)
                    || (c == f64::INFINITY && x > b)
                {
                    1.0
                } else if x < b {
                    (x - a) / (b - a)
                } else if x > b {
                    (c - x) / (c - b)
                } else {
                    f64::NAN
                };
                hm * v
            }
            Shape::Trapezoid(a, b, c, d) => {
                let v = if x < a || x > d {
                    0.0
                } else if (b <= x && x <= c)
                    || (a == f64::NEG_INFINITY && x < b)
                    || (d == f64::INFINITY && x > c)
                {
                    1.0
                } else if x < b {
                    (x - a) / (b - a)
                } else if x > c {
                    (d - x) / (d - c)
                } else {
                    f64::NAN
                };
                hm * v
            }
            Shape::Rectangle(s, e) => {
                let (s, e) = (s.min(e), s.max(e));
                hm * bit(s <= x && x <= e)
            }
            Shape::Gaussian(m, sd) => hm * gaussian(x, m, sd),
            Shape::GaussianProduct(ma, sa, mb, sb) => {
                let a = if x < ma { gaussian(x, ma, sa) } else { 1.0 };
                let b = if x > mb { gaussian(x, mb, sb) } else { 1.0 };
                hm * a * b
            }
            Shape::Bell(c, w, s) => hm * (1.0 / (1.0 + math::pow(((x - c) / w).abs(), 2.0 * s))),
            Shape::PiShape(a, b, c, d) => {
                let s = hmask(x) * s_shape(x, a, b);
                let z = hmask(x) * z_shape(x, c, d);
                hm * s * z
            }
            Shape::SShape(s, e) => hm * s_shape(x, s, e),
            Shape::ZShape(s, e) => hm * z_shape(x, s, e),
            Shape::Sigmoid(i, s) => hm / (1.0 + math::exp(-s * (x - i))),
            Shape::SigmoidDifference(l, r, f, rt) => {
                let a = hmask(x) / (1.0 + math::exp(-r * (x - l)));
                let b = hmask(x) / (1.0 + math::exp(-f * (x - rt)));
                hm * (a - b).abs()
            }
            Shape::SigmoidProduct(l, r, f, rt) => {
                let a = hmask(x) / (1.0 + math::exp(-r * (x - l)));
                let b = hmask(x) / (1.0 + math::exp(-f * (x - rt)));
                hm * (a * b)
            }
            Shape::Ramp(s, e) => {
                let inc = s < e;
                let dec = s > e;
                let mask = if x.is_nan() || inc == dec {
                    f64::NAN
                } else {
                    h
                };
                let v = if inc && e > x && x > s {
                    (x - s) / (e - s)
                } else if dec && e < x && x < s {
                    (s - x) / (s - e)
                } else {
                    bit((inc && x >= e) || (dec && x <= e))
                };
                mask * v
            }
            Shape::Cosine(c, w) => {
                let within = x >= c - 0.5 * w && x <= c + 0.5 * w;
                let v = if x.is_finite() && within {
                    0.5 * (1.0 + math::cos(2.0 / w * std::f64::consts::PI * (x - c)))
                } else {
                    0.0
                };
                hm * v
            }
            Shape::Concave(i, e) => {
                let v = if i <= e && x < e {
                    (e - i) / (2.0 * e - i - x)
                } else if i >= e && x > e {
                    (i - e) / (i - 2.0 * e + x)
                } else {
                    1.0
                };
                hm * v
            }
            Shape::Spike(c, w) => hm * math::exp(-(10.0 / w * (x - c)).abs()),
            Shape::Binary(s, d) => {
                let right = d > s && x >= s;
                let left = d < s && x <= s;
                hm * bit(right || left)
            }
            Shape::Arc(s, e) => {
                let r = e - s;
                let c = s + r;
                let left = s > e;
                let right = s < e;
                let v = if (left && c <= x && x <= s) || (right && s <= x && x <= c) {
                    (r * r - (x - c) * (x - c)).sqrt() / r.abs()
                } else {
                    bit((left && x < e) || (right && x > e))
                };
                hm * v
            }
            Shape::SemiEllipse(s, e) => {
                let (s, e) = (s.min(e), s.max(e));
                let r = (e - s) / 2.0;
                let c = s + r;
                let v = if x >= s && x <= e {
                    (r * r - (x - c) * (x - c)).sqrt() / r
                } else {
                    0.0
                };
                hm * v
            }
            Shape::Discrete(ref xs, ref ys) => h * interp(x, xs, ys),
            Shape::Constant(v) => v,
            Shape::Linear(ref k) => {
                let n = inputs.len();
                let mut y = 0.0;
                for (ki, xi) in k.iter().zip(inputs) {
                    y += ki * xi;
                }
                let constant = if k.len() > n { k[k.len() - 1] } else { 0.0 };
                y + constant
            }
        }
    }

    /// The abscissa at which a monotonic term reaches `y` (Tsukamoto), or
    /// `None` for a term that is not monotonic.
    pub fn tsukamoto(&self, y: f64) -> Option<f64> {
        let h = self.height;
        Some(match self.shape {
            Shape::Arc(s, e) => {
                let r = e - s;
                let c = s + r;
                let sign = if s < e { -1.0 } else { 1.0 };
                let t = y * r / h;
                c + sign * (r * r - t * t).sqrt()
            }
            Shape::Concave(i, e) => h * (i - e) / y + 2.0 * e - i,
            Shape::Ramp(s, e) => s + (e - s) * y / h,
            Shape::Sigmoid(i, s) => i + math::log(h / y - 1.0) / -s,
            Shape::SShape(s, e) => {
                if y <= h / 2.0 {
                    s + (e - s) * (y / (2.0 * h)).sqrt()
                } else {
                    e - (e - s) * ((h - y) / (2.0 * h)).sqrt()
                }
            }
            Shape::ZShape(s, e) => {
                if y <= h / 2.0 {
                    e - (e - s) * (y / (2.0 * h)).sqrt()
                } else {
                    s + (e - s) * ((h - y) / (2.0 * h)).sqrt()
                }
            }
            _ => return None,
        })
    }
}

/// The NaN mask alone (height 1), for the shapes built from other shapes.
fn hmask(x: f64) -> f64 {
    if x.is_nan() {
        f64::NAN
    } else {
        1.0
    }
}

/// `exp(−(x − m)²/(2σ²))`, as pyfuzzylite orders it.
fn gaussian(x: f64, m: f64, sd: f64) -> f64 {
    let d = x - m;
    1.0 * hmask(x) * math::exp(-(d * d) / (2.0 * (sd * sd)))
}

fn s_shape(x: f64, s: f64, e: f64) -> f64 {
    if x <= s {
        0.0
    } else if x <= 0.5 * (s + e) {
        let t = (x - s) / (e - s);
        2.0 * (t * t)
    } else if x < e {
        let t = (x - e) / (e - s);
        1.0 - 2.0 * (t * t)
    } else {
        1.0
    }
}

fn z_shape(x: f64, s: f64, e: f64) -> f64 {
    if x <= s {
        1.0
    } else if x < 0.5 * (s + e) {
        let t = (x - s) / (e - s);
        1.0 - 2.0 * (t * t)
    } else if x < e {
        let t = (x - e) / (e - s);
        2.0 * (t * t)
    } else {
        0.0
    }
}

/// numpy's `interp` (x values non-decreasing): the end values beyond the
/// ends, the exact ordinate at a knot, else the line through the
/// neighbours, tried from the other end if that gives NaN.
fn interp(x: f64, xs: &[f64], ys: &[f64]) -> f64 {
    let n = xs.len().min(ys.len());
    if n == 0 || x.is_nan() {
        return f64::NAN;
    }
    if x > xs[n - 1] {
        return ys[n - 1];
    }
    if x < xs[0] {
        return ys[0];
    }
    // The last knot at or before x.
    let j = xs[..n].partition_point(|&k| k <= x) - 1;
    if j == n - 1 || xs[j] == x {
        return ys[j];
    }
    let slope = (ys[j + 1] - ys[j]) / (xs[j + 1] - xs[j]);
    let mut r = slope * (x - xs[j]) + ys[j];
    if r.is_nan() {
        r = slope * (x - xs[j + 1]) + ys[j + 1];
        if r.is_nan() && ys[j] == ys[j + 1] {
            r = ys[j];
        }
    }
    r
}
