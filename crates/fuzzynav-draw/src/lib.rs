//! fuzzynav's one renderer (spec §15): the scene and the time plots drawn
//! from the core's recording and a view, through the small [`Surface`]
//! trait, on two backends: [`SvgSurface`] (SVG text, the same bytes on every
//! target) and, with the `canvas` feature, [`canvas::CanvasSurface`] over
//! web-sys's `CanvasRenderingContext2d` (the page).
//!
//! The core stays free of drawing: this crate reads it (worlds, tracks,
//! plans) and knows nothing of the DOM beyond the canvas backend.

pub mod figure;
mod hit;
pub mod layout;
mod metrics;
pub mod plot;
pub mod scene;
pub mod surface;
pub mod svg;
pub mod theme;
mod view;

#[cfg(feature = "canvas")]
pub mod canvas;

pub use figure::{figure_svg, FigureKind, FigureOptions};
pub use plot::PlotKind;
pub use surface::{Color, Path, Stroke, Surface, TextStyle};
pub use svg::SvgSurface;
