//! The small drawing interface both backends implement, and the value types
//! it takes: colours, paths, strokes and text styles.
//!
//! It is deliberately narrower than a canvas: no transform stack and no
//! implicit state, so a backend writes each call as one self-contained
//! element (SVG) or sets only the context state that call needs (canvas),
//! and the same calls give the same picture on both.

use crate::metrics;

/// An sRGB colour with an opacity in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Color {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Opacity, 1 = opaque.
    pub a: f64,
}

impl Color {
    /// An opaque colour from `0xRRGGBB`.
    pub const fn hex(rgb: u32) -> Color {
        Color {
            r: (rgb >> 16) as u8,
            g: (rgb >> 8) as u8,
            b: rgb as u8,
            a: 1.0,
        }
    }

    /// The same colour at opacity `a`.
    pub const fn alpha(self, a: f64) -> Color {
        Color { a, ..self }
    }

    /// `#rrggbb`, the opacity left out.
    pub fn css_rgb(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }

    /// A CSS colour with the opacity (`#rrggbb` or `rgba(…)`).
    pub fn css(self) -> String {
        if self.a >= 1.0 {
            self.css_rgb()
        } else {
            format!(
                "rgba({},{},{},{})",
                self.r,
                self.g,
                self.b,
                crate::svg::num(self.a)
            )
        }
    }
}

/// One piece of a [`Path`], in CSS pixels with y down (canvas conventions:
/// arc angles are in radians, increasing clockwise on screen).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Seg {
    /// Starts a subpath.
    Move(f64, f64),
    /// A straight line from the current point.
    Line(f64, f64),
    /// A circular arc (joined to the current point by a line, as on a canvas).
    Arc {
        /// Centre.
        cx: f64,
        /// Centre.
        cy: f64,
        /// Radius.
        r: f64,
        /// Start angle.
        a0: f64,
        /// End angle.
        a1: f64,
        /// Counter-clockwise on screen.
        ccw: bool,
    },
    /// A whole circle as its own subpath.
    Circle(f64, f64, f64),
    /// Closes the subpath.
    Close,
}

/// A path: one or more subpaths drawn with one fill or one stroke. Many
/// shapes in one path is the cheap way to draw many obstacles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Path {
    /// The pieces in order.
    pub segs: Vec<Seg>,
}

impl Path {
    /// An empty path.
    pub fn new() -> Path {
        Path::default()
    }

    /// Whether nothing has been added.
    pub fn is_empty(&self) -> bool {
        self.segs.is_empty()
    }

    /// Starts a subpath at (x, y).
    pub fn move_to(&mut self, x: f64, y: f64) -> &mut Path {
        self.segs.push(Seg::Move(x, y));
        self
    }

    /// A line to (x, y).
    pub fn line_to(&mut self, x: f64, y: f64) -> &mut Path {
        self.segs.push(Seg::Line(x, y));
        self
    }

    /// An arc around (cx, cy) from angle a0 to a1.
    pub fn arc(&mut self, cx: f64, cy: f64, r: f64, a0: f64, a1: f64, ccw: bool) -> &mut Path {
        self.segs.push(Seg::Arc {
            cx,
            cy,
            r,
            a0,
            a1,
            ccw,
        });
        self
    }

    /// A whole circle.
    pub fn circle(&mut self, cx: f64, cy: f64, r: f64) -> &mut Path {
        self.segs.push(Seg::Circle(cx, cy, r));
        self
    }

    /// Closes the subpath.
    pub fn close(&mut self) -> &mut Path {
        self.segs.push(Seg::Close);
        self
    }

    /// An axis-aligned rectangle.
    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64) -> &mut Path {
        self.move_to(x, y)
            .line_to(x + w, y)
            .line_to(x + w, y + h)
            .line_to(x, y + h)
            .close()
    }

    /// A rectangle with rounded corners of radius `r`.
    pub fn round_rect(&mut self, x: f64, y: f64, w: f64, h: f64, r: f64) -> &mut Path {
        let r = r.min(w / 2.0).min(h / 2.0);
        let q = std::f64::consts::FRAC_PI_2;
        self.move_to(x + r, y)
            .line_to(x + w - r, y)
            .arc(x + w - r, y + r, r, -q, 0.0, false)
            .line_to(x + w, y + h - r)
            .arc(x + w - r, y + h - r, r, 0.0, q, false)
            .line_to(x + r, y + h)
            .arc(x + r, y + h - r, r, q, 2.0 * q, false)
            .line_to(x, y + r)
            .arc(x + r, y + r, r, 2.0 * q, 3.0 * q, false)
            .close()
    }
}

/// How a path is stroked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stroke<'a> {
    /// Colour and opacity.
    pub color: Color,
    /// Line width in CSS pixels.
    pub width: f64,
    /// Dash pattern (on, off, …) in CSS pixels; empty = solid.
    pub dash: &'a [f64],
    /// Round joins and caps instead of miter joins and butt caps.
    pub round: bool,
}

impl Stroke<'static> {
    /// A solid stroke with miter joins.
    pub const fn solid(color: Color, width: f64) -> Stroke<'static> {
        Stroke {
            color,
            width,
            dash: &[],
            round: false,
        }
    }
}

impl<'a> Stroke<'a> {
    /// The same stroke with a dash pattern.
    pub const fn dashed(self, dash: &'a [f64]) -> Stroke<'a> {
        Stroke { dash, ..self }
    }

    /// The same stroke with round joins and caps.
    pub const fn rounded(self) -> Stroke<'a> {
        Stroke {
            round: true,
            ..self
        }
    }
}

/// Horizontal anchor of a text.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Align {
    /// The text starts at x.
    Left,
    /// The text is centred on x.
    Center,
    /// The text ends at x.
    Right,
}

/// Vertical anchor of a text. Backends draw every text on its alphabetic
/// baseline, moved by [`TextStyle::baseline_shift`], so no backend depends
/// on how its host reads `dominant-baseline`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Baseline {
    /// y is the middle of the capitals and digits.
    Middle,
    /// y is the top of the text.
    Top,
    /// y is the bottom of the descenders.
    Bottom,
}

/// How a text is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextStyle {
    /// Font size in CSS pixels.
    pub size: f64,
    /// Semibold (600) instead of regular.
    pub bold: bool,
    /// Fill colour.
    pub color: Color,
    /// Horizontal anchor.
    pub align: Align,
    /// Vertical anchor.
    pub baseline: Baseline,
    /// Turned a quarter counter-clockwise around its anchor (a y-axis title).
    pub vertical: bool,
    /// A white outline of this width under the text, to keep it legible
    /// over lines (0 = none).
    pub halo: f64,
}

impl TextStyle {
    /// A regular text, anchored left, middle.
    pub const fn new(size: f64, color: Color) -> TextStyle {
        TextStyle {
            size,
            bold: false,
            color,
            align: Align::Left,
            baseline: Baseline::Middle,
            vertical: false,
            halo: 0.0,
        }
    }

    /// Semibold.
    pub const fn bold(self) -> TextStyle {
        TextStyle { bold: true, ..self }
    }

    /// With this horizontal anchor.
    pub const fn align(self, align: Align) -> TextStyle {
        TextStyle { align, ..self }
    }

    /// With this vertical anchor.
    pub const fn baseline(self, baseline: Baseline) -> TextStyle {
        TextStyle { baseline, ..self }
    }

    /// Turned to read bottom to top.
    pub const fn vertical(self) -> TextStyle {
        TextStyle {
            vertical: true,
            ..self
        }
    }

    /// With a white outline of width `w`.
    pub const fn halo(self, w: f64) -> TextStyle {
        TextStyle { halo: w, ..self }
    }

    /// From the anchor y down to the alphabetic baseline, from DejaVu
    /// Sans's metrics (cap height 0.73 em, descender 0.24 em).
    pub fn baseline_shift(&self) -> f64 {
        match self.baseline {
            Baseline::Middle => 0.36 * self.size,
            Baseline::Top => 0.76 * self.size,
            Baseline::Bottom => -0.24 * self.size,
        }
    }

    /// Width of `text` in CSS pixels.
    pub fn width(&self, text: &str) -> f64 {
        text_width(text, self.size, self.bold)
    }
}

/// Width of `text` at `size` px, from the advance widths in [`metrics`]
/// (0.6 em for a character they do not list).
pub fn text_width(text: &str, size: f64, bold: bool) -> f64 {
    let (ascii, extra) = if bold {
        (&metrics::BOLD_ASCII, &metrics::BOLD_EXTRA[..])
    } else {
        (&metrics::REGULAR_ASCII, &metrics::REGULAR_EXTRA[..])
    };
    let em: f64 = text
        .chars()
        .map(|c| {
            let u = c as u32;
            if (32..127).contains(&u) {
                f64::from(ascii[(u - 32) as usize])
            } else {
                extra
                    .iter()
                    .find(|(x, _)| *x == c)
                    .map_or(0.6, |(_, w)| f64::from(*w))
            }
        })
        .sum();
    em * size
}

/// What a renderer draws on: the SVG writer or the page's canvas.
pub trait Surface {
    /// Fills `path` (non-zero winding).
    fn fill(&mut self, path: &Path, color: Color);
    /// Strokes `path`.
    fn stroke(&mut self, path: &Path, stroke: &Stroke<'_>);
    /// Draws `text` anchored at (x, y).
    fn text(&mut self, text: &str, x: f64, y: f64, style: &TextStyle);
    /// Clips what follows to a rectangle, until the matching `pop_clip`.
    fn push_clip(&mut self, x: f64, y: f64, w: f64, h: f64);
    /// Ends the innermost clip.
    fn pop_clip(&mut self);

    /// Many circles as one layer, the obstacles of a large scene:
    /// first, when `rings` is given, a ring around each circle at its own
    /// radius (the inflated radius; 0 = none) stroked with that stroke;
    /// then each group's circles filled with its colour (`None`: not
    /// filled); then every circle of every group outlined with `outline`.
    /// The default, [`circles_as_paths`], is one path per layer; the
    /// page's canvas stamps one cached image per circle instead when there
    /// are many (crate::canvas), because its software rasteriser strokes a
    /// path of a thousand circles slowly.
    fn circles(
        &mut self,
        groups: &[CircleGroup<'_>],
        outline: Option<&Stroke<'_>>,
        rings: Option<&Stroke<'_>>,
    ) {
        circles_as_paths(self, groups, outline, rings);
    }
}

/// Circles (x, y, radius, ring radius) filled with one colour, or not
/// filled (`None`).
pub type CircleGroup<'a> = (&'a [(f64, f64, f64, f64)], Option<Color>);

/// [`Surface::circles`] as paths: one stroke of the rings (in group order),
/// for each group with a colour one fill of a path of its circles, then one
/// stroke of a path of all of them (empty paths included, as a surface
/// skips them).
pub fn circles_as_paths<S: Surface + ?Sized>(
    out: &mut S,
    groups: &[CircleGroup<'_>],
    outline: Option<&Stroke<'_>>,
    rings: Option<&Stroke<'_>>,
) {
    if let Some(st) = rings {
        let mut p = Path::new();
        for &(cs, _) in groups {
            for &(x, y, _, ring) in cs {
                if ring > 0.0 {
                    p.circle(x, y, ring);
                }
            }
        }
        out.stroke(&p, st);
    }
    let mut all = Path::new();
    for &(cs, fill) in groups {
        let mut p = Path::new();
        for &(x, y, r, _) in cs {
            p.circle(x, y, r);
        }
        if let Some(c) = fill {
            out.fill(&p, c);
        }
        all.segs.extend(p.segs);
    }
    if let Some(st) = outline {
        out.stroke(&all, st);
    }
}
