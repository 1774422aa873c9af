//! `fuzzynav figure` (spec §15): the page's scene and time-plot figures
//! from a scenario file, as SVG (the same bytes as the page's download) or
//! as a PNG at twice the size, rasterised by resvg.
//!
//! resvg needs a font for the text: it takes the machine's, and the figure
//! asks for DejaVu Sans (Debian's fonts-dejavu-core, which scripts/setup.sh
//! installs), whose widths the renderer lays text out with.

use crate::{load, stdout_error, Fail, Result};
use fuzzynav_draw::figure::{self, FigureKind, FigureOptions};
use std::io::Write;
use std::path::Path;

/// A PNG is drawn at this many device pixels per CSS pixel, for slides.
pub const PNG_SCALE: u32 = 2;

/// The raw flags of `figure`, validated by [`figure`] so that every bad
/// value is one line naming its flag.
#[derive(clap::Args, Debug)]
pub struct FigureArgs {
    /// A scenario JSON file, or a preset name if no such file exists.
    pub scenario: String,
    /// scene, omega, x, y or e.
    #[arg(long, allow_hyphen_values = true)]
    pub kind: String,
    /// Show the run up to this time, seconds (the scene: step round(t/dt));
    /// default the end of the run.
    #[arg(long, allow_hyphen_values = true)]
    pub t: Option<String>,
    /// Width in CSS pixels (default 720).
    #[arg(long, allow_hyphen_values = true)]
    pub width: Option<String>,
    /// Height in CSS pixels (default 540 for the scene, 260 for a plot).
    #[arg(long, allow_hyphen_values = true)]
    pub height: Option<String>,
    /// Where to write: FILE.svg or FILE.png, or - for stdout (SVG unless
    /// --format png).
    #[arg(long, allow_hyphen_values = true)]
    pub out: String,
    /// svg or png (default: from the --out file's extension).
    #[arg(long, allow_hyphen_values = true)]
    pub format: Option<String>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    Svg,
    Png,
}

fn size(flag: &str, v: Option<&str>, default: u32) -> Result<u32> {
    let Some(v) = v else { return Ok(default) };
    let range = format!("{} to {}", figure::MIN_SIZE, figure::MAX_SIZE);
    let n: u32 = v.trim().parse().map_err(|_| {
        Fail::Input(format!(
            "{flag} must be a whole number of pixels from {range}, got \"{v}\""
        ))
    })?;
    if !(figure::MIN_SIZE..=figure::MAX_SIZE).contains(&n) {
        return Err(Fail::Input(format!(
            "{flag} must be a whole number of pixels from {range}, got {n}"
        )));
    }
    Ok(n)
}

fn format_of(out: &str, flag: Option<&str>) -> Result<Format> {
    let ext = Path::new(out)
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let from_ext = match ext.as_deref() {
        // stdout: SVG unless --format says png.
        _ if out == "-" => None,
        Some("svg") => Some(Format::Svg),
        Some("png") => Some(Format::Png),
        _ => None,
    };
    match flag {
        Some("svg") | Some("png") => {
            let f = if flag == Some("svg") {
                Format::Svg
            } else {
                Format::Png
            };
            if from_ext.is_some_and(|e| e != f) {
                return Err(Fail::Input(format!(
                    "--format {} disagrees with --out {out}",
                    flag.unwrap_or_default()
                )));
            }
            Ok(f)
        }
        Some(other) => Err(Fail::Input(format!(
            "--format must be svg or png, got \"{other}\""
        ))),
        None if out == "-" => Ok(Format::Svg),
        None => from_ext.ok_or_else(|| {
            Fail::Input(format!(
                "--out must end in .svg or .png (or give --format svg|png), got \"{out}\""
            ))
        }),
    }
}

/// Runs `fuzzynav figure`.
pub fn figure(out: &mut impl Write, a: FigureArgs) -> Result<()> {
    let kind = FigureKind::parse(&a.kind).map_err(|e| Fail::Input(format!("--{e}")))?;
    if a.out.is_empty() {
        return Err(Fail::Input(
            "--out must name a file, or - for stdout".into(),
        ));
    }
    let format = format_of(&a.out, a.format.as_deref())?;
    let (dw, dh) = kind.default_size();
    let width = size("--width", a.width.as_deref(), dw)?;
    let height = size("--height", a.height.as_deref(), dh)?;
    let t =
        match a.t.as_deref() {
            None => None,
            Some(v) => Some(v.trim().parse::<f64>().map_err(|_| {
                Fail::Input(format!("--t must be a number of seconds, got \"{v}\""))
            })?),
        };
    let s = load(&a.scenario)?;
    let opts = FigureOptions { width, height, t };
    // The options' errors name `t`, `width`, `height`: as flags here.
    figure::check(&s, &opts).map_err(|e| Fail::Input(format!("--{e}")))?;
    let svg = figure::figure_svg(&s, kind, &opts).map_err(Fail::Input)?;
    let bytes = match format {
        Format::Svg => svg.into_bytes(),
        Format::Png => png(&svg, width, height)?,
    };
    if a.out == "-" {
        out.write_all(&bytes).map_err(stdout_error)
    } else {
        std::fs::write(&a.out, bytes)
            .map_err(|e| Fail::Input(format!("cannot write {}: {e}", a.out)))
    }
}

/// Rasterises an SVG figure at [`PNG_SCALE`]× with the machine's fonts.
pub fn png(svg: &str, width: u32, height: u32) -> Result<Vec<u8>> {
    use resvg::{tiny_skia, usvg};
    let mut opt = usvg::Options::default();
    let db = opt.fontdb_mut();
    db.load_system_fonts();
    if db.is_empty() {
        return Err(Fail::Input(
            "no fonts found for the figure's text: install fonts-dejavu-core (scripts/setup.sh does), or write --format svg".into(),
        ));
    }
    db.set_sans_serif_family("DejaVu Sans");
    let tree = usvg::Tree::from_str(svg, &opt)
        .map_err(|e| Fail::Input(format!("the figure's SVG could not be read: {e}")))?;
    let mut pixmap = tiny_skia::Pixmap::new(width * PNG_SCALE, height * PNG_SCALE)
        .ok_or_else(|| Fail::Input("the PNG is too large".into()))?;
    let k = PNG_SCALE as f32;
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(k, k),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| Fail::Input(format!("the PNG could not be encoded: {e}")))
}
