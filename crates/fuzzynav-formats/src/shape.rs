//! The one table of input shapes both formats share: each of the core's
//! membership functions, its name in MATLAB's FIS and in fuzzylite's FLL,
//! how many parameters it takes and the order each format writes them in.
//!
//! Both readers look a name up here and both writers print from here, so a
//! shape added or a parameter order corrected is right in both formats at
//! once. Parameters are held in fuzzylite's order (which is the core's own:
//! centre first, a Gaussian's σ rather than our width); MATLAB's is a
//! permutation of it.

use crate::model::Membership;
use crate::{Error, Format};
use std::f64::consts::SQRT_2;

/// How one format spells a shape.
pub(crate) struct Spelling {
    /// The name as the reader compares it (the FIS reader lowercases first).
    pub name: &'static str,
    /// For each parameter in the file's order, its place in fuzzylite's order.
    order: &'static [usize],
}

/// One of the core's shapes as the files write it.
pub(crate) struct Shape {
    /// MATLAB's spelling (`gaussmf`, `[σ c]`).
    fis: Spelling,
    /// fuzzylite's spelling (`Gaussian`, `c σ`).
    fll: Spelling,
    /// How many parameters it takes (fuzzylite may add a height after them).
    pub arity: usize,
    /// The core's shape from the parameters in fuzzylite's order.
    build: fn(&[f64]) -> Membership,
}

/// Gaussian: MATLAB `gaussmf [σ c]`, fuzzylite `Gaussian c σ`. Our width is
/// σ·√2 (the paper's Eq. 8 has no factor 2 under the square).
const GAUSSIAN: Shape = Shape {
    fis: Spelling {
        name: "gaussmf",
        order: &[1, 0],
    },
    fll: Spelling {
        name: "Gaussian",
        order: &[0, 1],
    },
    arity: 2,
    build: |p| Membership::Gaussian {
        center: p[0],
        width: p[1] * SQRT_2,
    },
};

/// Triangle: `a b c` in both formats.
const TRIANGLE: Shape = Shape {
    fis: Spelling {
        name: "trimf",
        order: &[0, 1, 2],
    },
    fll: Spelling {
        name: "Triangle",
        order: &[0, 1, 2],
    },
    arity: 3,
    build: |p| Membership::Triangle {
        a: p[0],
        b: p[1],
        c: p[2],
    },
};

/// Trapezoid: `a b c d` in both formats.
const TRAPEZOID: Shape = Shape {
    fis: Spelling {
        name: "trapmf",
        order: &[0, 1, 2, 3],
    },
    fll: Spelling {
        name: "Trapezoid",
        order: &[0, 1, 2, 3],
    },
    arity: 4,
    build: |p| Membership::Trapezoid {
        a: p[0],
        b: p[1],
        c: p[2],
        d: p[3],
    },
};

/// Generalised bell: MATLAB `gbellmf [a b c]` (width, slope, centre),
/// fuzzylite `Bell center width slope`.
const BELL: Shape = Shape {
    fis: Spelling {
        name: "gbellmf",
        order: &[1, 2, 0],
    },
    fll: Spelling {
        name: "Bell",
        order: &[0, 1, 2],
    },
    arity: 3,
    build: |p| Membership::Bell {
        center: p[0],
        width: p[1],
        slope: p[2],
    },
};

/// Every shape, in the order the refusals list them.
const SHAPES: [&Shape; 4] = [&GAUSSIAN, &TRIANGLE, &TRAPEZOID, &BELL];

impl Shape {
    /// How `format` spells this shape.
    pub fn spelling(&self, format: Format) -> &Spelling {
        match format {
            Format::Fis => &self.fis,
            Format::Fll => &self.fll,
        }
    }

    /// The core's shape from the first [`Shape::arity`] parameters as
    /// `format` writes them (the caller has checked their number), or a
    /// refusal at `line` saying, after `what: `, why they make no valid set.
    pub fn read(
        &self,
        format: Format,
        params: &[f64],
        line: usize,
        what: &str,
    ) -> Result<Membership, Error> {
        let mut p = [0.0; 4];
        for (&k, &v) in self.spelling(format).order.iter().zip(params) {
            p[k] = v;
        }
        let shape = (self.build)(&p);
        match crate::model::problem(&shape) {
            Some(problem) => Err(Error::new(line, format!("{what}: {problem}"))),
            None => Ok(shape),
        }
    }
}

/// The shape `format` names `name`, or a refusal at `line`: `what` (the
/// name as the reader's messages say it) is unsupported, and the names that
/// are supported.
pub(crate) fn named(
    format: Format,
    name: &str,
    line: usize,
    what: &str,
) -> Result<&'static Shape, Error> {
    SHAPES
        .into_iter()
        .find(|s| s.spelling(format).name == name)
        .ok_or_else(|| {
            let names: Vec<&str> = SHAPES.iter().map(|s| s.spelling(format).name).collect();
            Error::new(
                line,
                format!("{what} is unsupported (supported: {})", names.join(", ")),
            )
        })
}

/// A shape as `format` writes it: its name and its parameters in the file's
/// order (a Gaussian's σ from [`sigma_of`]).
pub(crate) fn written(format: Format, shape: &Membership) -> (&'static str, Vec<f64>) {
    let (row, p) = match *shape {
        Membership::Gaussian { center, width } => (&GAUSSIAN, vec![center, sigma_of(width)]),
        Membership::Triangle { a, b, c } => (&TRIANGLE, vec![a, b, c]),
        Membership::Trapezoid { a, b, c, d } => (&TRAPEZOID, vec![a, b, c, d]),
        Membership::Bell {
            center,
            width,
            slope,
        } => (&BELL, vec![center, width, slope]),
    };
    let spelling = row.spelling(format);
    (
        spelling.name,
        spelling.order.iter().map(|&k| p[k]).collect(),
    )
}

/// σ = width/√2, chosen among the nearest doubles so that reading it back
/// (σ·√2) gives `width` exactly whenever such a σ exists: an exported
/// controller then imports bit for bit.
pub fn sigma_of(width: f64) -> f64 {
    let s = width / SQRT_2;
    if s * SQRT_2 == width {
        return s;
    }
    for c in [
        next_toward(s, f64::INFINITY),
        next_toward(s, f64::NEG_INFINITY),
    ] {
        if c * SQRT_2 == width {
            return c;
        }
    }
    s
}

/// The adjacent double in the direction of `to` (finite positive inputs).
fn next_toward(x: f64, to: f64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    let bits = x.to_bits();
    let up = (to > x) == (x > 0.0);
    f64::from_bits(if up { bits + 1 } else { bits - 1 })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each format's order is a permutation of the shape's parameters, and
    /// what a writer prints its reader reads back to the same shape.
    #[test]
    fn orders_are_permutations_and_round_trip() {
        let shapes = [
            Membership::Gaussian {
                center: 0.25,
                width: 0.5,
            },
            Membership::Triangle {
                a: -1.0,
                b: 0.0,
                c: 2.0,
            },
            Membership::Trapezoid {
                a: -2.0,
                b: -1.0,
                c: 1.0,
                d: 3.0,
            },
            Membership::Bell {
                center: 0.5,
                width: 0.3,
                slope: 2.0,
            },
        ];
        for row in SHAPES {
            for format in [Format::Fis, Format::Fll] {
                let mut order = row.spelling(format).order.to_vec();
                order.sort_unstable();
                assert_eq!(order, (0..row.arity).collect::<Vec<_>>(), "{format:?}");
            }
        }
        for shape in shapes {
            for format in [Format::Fis, Format::Fll] {
                let (name, params) = written(format, &shape);
                let row = named(format, name, 1, name).expect("a name the writer prints");
                assert_eq!(params.len(), row.arity, "{name}");
                assert_eq!(row.read(format, &params, 1, name), Ok(shape), "{name}");
            }
        }
    }
}
