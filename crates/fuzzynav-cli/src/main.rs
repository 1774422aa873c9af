//! The native `fuzzynav` command-line runner (spec §7).
//!
//! Exit status: 0 on success, 1 on bad input (the one line `error: …` on
//! stderr names the field or path), 2 on bad arguments (clap prints the usage).
//! Nothing here panics on user input: every failure is a [`Fail`], and writes
//! to stdout are checked so that `fuzzynav surface … | head -1` ends quietly
//! instead of panicking on the broken pipe the way `println!` would.

use clap::{Parser, Subcommand};
use fuzzynav::controller::ControllerKind;
use fuzzynav::scenario::{all_presets, limits, preset};
use fuzzynav::world::{csv_number, World, TRACE_CSV_HEADER};
use fuzzynav::{format_number, DVec2, Metrics, Scenario, ScenarioError};
use serde::Serialize;
use std::fs::File;
use std::io::{self, BufWriter, Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

mod batch;
mod eval;
mod fields;
mod figure;
mod files;
mod merge;
mod progress;
mod provenance;
mod signals;
mod sweep;
mod sweep_svg;
mod tune;

/// Most samples `surface` accepts: enough for any plot, small enough that a
/// typo cannot fill the disk (the core's bound, shared with the page).
const MAX_SAMPLES: usize = fuzzynav::sampling::MAX_SAMPLES;

/// Preset used by `surface` when no scenario is given: its fuzzy controller is
/// spec §3's default and its ω_max the paper's 0.3 rad/s.
pub(crate) const DEFAULT_SCENARIO: &str = "paper-static";

/// Most worker threads `batch` accepts.
pub(crate) const MAX_THREADS: usize = 1024;

#[derive(Parser, Debug)]
#[command(
    name = "fuzzynav",
    version,
    about = "Fuzzy vs bang-bang navigation of a differential-drive robot among circular obstacles"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// List the preset names, one per line.
    Presets,
    /// Print a preset's full scenario JSON.
    Show {
        /// Preset name (see `fuzzynav presets`).
        preset: String,
    },
    /// Run a scenario to the end and print every robot's metrics as JSON.
    Run {
        /// A scenario JSON file, or a preset name if no such file exists.
        scenario: String,
        /// Also write one CSV row per robot per step to this file.
        #[arg(long, value_name = "FILE.csv")]
        trace: Option<PathBuf>,
    },
    /// Print the control surface e → ω of the fuzzy and sign controllers as CSV.
    Surface {
        /// A scenario JSON file or preset name (default: paper-static, whose
        /// fuzzy controller and ω_max are the defaults).
        scenario: Option<String>,
        /// First heading error, radians.
        #[arg(long, allow_hyphen_values = true)]
        from: f64,
        /// Last heading error, radians (included).
        #[arg(long, allow_hyphen_values = true)]
        to: f64,
        /// Number of evenly spaced samples, at least 2.
        #[arg(long)]
        samples: usize,
    },
    /// Print the planner's output (spec §2) for one pose as JSON.
    Plan {
        /// A scenario JSON file, or a preset name if no such file exists.
        scenario: String,
        /// Robot x, metres.
        #[arg(long, allow_hyphen_values = true)]
        x: f64,
        /// Robot y, metres.
        #[arg(long, allow_hyphen_values = true)]
        y: f64,
        /// Robot heading, radians counter-clockwise from +x.
        #[arg(long, allow_hyphen_values = true)]
        heading: f64,
        /// Time at which obstacle positions are taken, seconds.
        #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
        t: f64,
    },
    /// Run a seeded Monte Carlo over random obstacle fields and print the
    /// summary JSON (identical for any --threads).
    Batch(batch::BatchArgs),
    /// Put the shards of `batch --shard K/N` back together: prints exactly
    /// what the unsharded batch prints.
    Merge(merge::MergeArgs),
    /// Run the batch at every combination of document values and print one
    /// summary per point (JSON; --csv, --svg).
    Sweep(sweep::SweepArgs),
    /// Search the fuzzy controller's parameters on seeded random fields
    /// (spec §9) and print the JSON report (identical for any --threads).
    Tune(Box<tune::TuneArgs>),
    /// Draw the scene or a time plot as SVG, or PNG at 2× (spec §15).
    Figure(figure::FigureArgs),
    /// Read a MATLAB .fis or fuzzylite .fll controller and print the scenario
    /// with its fuzzy controller replaced (warnings on stderr). Accepted:
    /// zero-order Sugeno, one input, one output, constant consequents,
    /// weighted average, one antecedent per rule. Gaussian σ reads as
    /// width = σ·√2 (MATLAB's and fuzzylite's σ is our width/√2); parameters
    /// are taken as written (radians, rad/s), never rescaled.
    Import {
        /// The .fis or .fll file (format from the extension, else the first line).
        file: PathBuf,
        /// Scenario file or preset whose fuzzy controller is replaced
        /// (default: paper-static).
        #[arg(long, value_name = "SCENARIO")]
        into: Option<String>,
        /// Import any fuzzylite engine (Mamdani, several inputs, …) as the
        /// named fuzzy controller NAME, run by the general engine with its
        /// inputs bound by name (e, de, d, g or the signal names; spec §16):
        /// added to the scenario's controllers, or replacing the fuzzy
        /// controller of that name.
        #[arg(long = "as", value_name = "NAME")]
        as_name: Option<String>,
    },
    /// Evaluate a controller at the points of a CSV on stdin (a header
    /// naming the inputs, then one row per point) and print one CSV row of
    /// outputs per point (`nan` spelled so). FILE is a .fll or .fis file
    /// (any fuzzylite engine but Function terms, computed as pyfuzzylite
    /// computes it) or a scenario file or preset name (input e, output omega).
    Eval {
        /// The .fll or .fis file, or a scenario.
        file: PathBuf,
        /// With a scenario: the fuzzy controller to evaluate, by name
        /// (default: the document's top-level `fuzzy`). A general one reads
        /// the inputs its file names (e, de, d, g) and keeps its state from
        /// row to row, as on the robot.
        #[arg(long, value_name = "NAME")]
        controller: Option<String>,
    },
    /// Print the scenario's fuzzy controller as a .fis or .fll file (input
    /// range [-π/2, π/2], output range ±omega_max, full precision; Gaussian
    /// σ = width/√2).
    Export {
        /// A scenario JSON file, or a preset name if no such file exists.
        scenario: String,
        /// fis (MATLAB) or fll (fuzzylite).
        #[arg(long, value_enum)]
        format: files::FileFormat,
        /// The fuzzy controller to export, by name (default: the document's
        /// top-level `fuzzy`); a general one (`fll`) exports as the FLL it runs.
        #[arg(long, value_name = "NAME")]
        controller: Option<String>,
    },
}

/// Why a command stopped early.
#[derive(Debug)]
pub(crate) enum Fail {
    /// Bad input or an I/O failure: printed as `error: …`, exit status 1.
    Input(String),
    /// The reader of stdout went away (e.g. `| head -1`): nothing more to say.
    BrokenPipe,
}

pub(crate) type Result<T> = std::result::Result<T, Fail>;

impl From<String> for Fail {
    fn from(s: String) -> Fail {
        Fail::Input(s)
    }
}

/// Maps a failed write to stdout.
pub(crate) fn stdout_error(e: io::Error) -> Fail {
    if e.kind() == io::ErrorKind::BrokenPipe {
        Fail::BrokenPipe
    } else {
        Fail::Input(format!("cannot write to stdout: {e}"))
    }
}

fn main() -> ExitCode {
    // Bad arguments: clap prints the usage and exits with status 2.
    let cli = parse_args();
    match dispatch(cli.command) {
        // 130 or 143 when a signal stopped a long command early.
        Ok(()) | Err(Fail::BrokenPipe) => ExitCode::from(signals::status_after_success()),
        Err(Fail::Input(msg)) => {
            // Exactly one line, whatever the underlying error text holds.
            let line = msg.replace(['\r', '\n'], " ");
            let _ = writeln!(io::stderr(), "error: {line}");
            ExitCode::from(1)
        }
    }
}

/// Parses the arguments, with `--version` naming the commit too.
fn parse_args() -> Cli {
    use clap::{CommandFactory, FromArgMatches};
    let version: &'static str = Box::leak(provenance::version_line().into_boxed_str());
    let matches = Cli::command().version(version).get_matches();
    Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit())
}

fn dispatch(command: Command) -> Result<()> {
    let stdout = io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    match command {
        Command::Presets => presets(&mut out)?,
        Command::Show { preset } => show(&mut out, &preset)?,
        Command::Run { scenario, trace } => run(&mut out, &scenario, trace.as_deref())?,
        Command::Surface {
            scenario,
            from,
            to,
            samples,
        } => surface(&mut out, scenario.as_deref(), from, to, samples)?,
        Command::Plan {
            scenario,
            x,
            y,
            heading,
            t,
        } => plan(&mut out, &scenario, x, y, heading, t)?,
        Command::Batch(args) => batch::batch(&mut out, args)?,
        Command::Merge(args) => merge::merge(&mut out, args)?,
        Command::Sweep(args) => sweep::sweep(&mut out, args)?,
        Command::Tune(args) => tune::tune(&mut out, *args)?,
        Command::Figure(args) => figure::figure(&mut out, args)?,
        Command::Import {
            file,
            into,
            as_name,
        } => files::import(&mut out, &file, into.as_deref(), as_name.as_deref())?,
        Command::Export {
            scenario,
            format,
            controller,
        } => files::export(&mut out, &scenario, format, controller.as_deref())?,
        Command::Eval { file, controller } => {
            eval::eval(&mut out, &file, controller.as_deref(), io::stdin().lock())?
        }
    }
    out.flush().map_err(stdout_error)
}

fn presets(out: &mut impl Write) -> Result<()> {
    for (name, _) in all_presets() {
        writeln!(out, "{name}").map_err(stdout_error)?;
    }
    Ok(())
}

fn preset_names() -> String {
    all_presets()
        .map(|(n, _)| *n)
        .collect::<Vec<_>>()
        .join(", ")
}

fn find_preset(name: &str) -> Result<Scenario> {
    preset(name).ok_or_else(|| {
        Fail::Input(format!(
            "unknown preset \"{name}\" (presets: {})",
            preset_names()
        ))
    })
}

fn show(out: &mut impl Write, name: &str) -> Result<()> {
    let s = find_preset(name)?;
    writeln!(out, "{}", s.to_json_pretty()).map_err(stdout_error)
}

/// Reads a scenario file, bounded so that `/dev/zero` or a huge file cannot
/// exhaust memory: one byte past the limit is enough to reject it.
pub(crate) fn read_document(path: &Path) -> Result<String> {
    let shown = path.display();
    let file = File::open(path).map_err(|e| format!("cannot read {shown}: {e}"))?;
    let mut bytes = Vec::new();
    file.take(limits::MAX_DOCUMENT_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read {shown}: {e}"))?;
    if bytes.len() > limits::MAX_DOCUMENT_BYTES {
        return Err(Fail::Input(format!(
            "{shown} is larger than {} bytes",
            limits::MAX_DOCUMENT_BYTES
        )));
    }
    String::from_utf8(bytes).map_err(|e| Fail::Input(format!("{shown} is not UTF-8 text: {e}")))
}

/// An error about a file's content, naming the file: `FILE: PATH MESSAGE`
/// for a field (`partial.json: t_max is missing`, `scene.json:
/// obstacles[2].radius must be > 0, got -1`, the core's wording after the
/// file), `FILE MESSAGE` for the document as a whole (`lab.json is not
/// valid JSON (expected value at line 1 column 2)`).
pub(crate) fn document_error(path: &Path, e: ScenarioError) -> Fail {
    let shown = path.display();
    if e.path.is_empty() || e.path == "?" {
        // The core's whole-document messages start with their verb ("is not
        // valid JSON …"); the file is their subject.
        if e.message.starts_with("is ") {
            Fail::Input(format!("{shown} {}", e.message))
        } else {
            Fail::Input(format!("{shown}: {}", e.message))
        }
    } else {
        Fail::Input(format!("{shown}: {e}"))
    }
}

/// Whether a file that is not a scenario looks like a controller file: a
/// `.fis`/`.fll` name, or a first line that is MATLAB's `[System]` or
/// fuzzylite's `Engine:` (a JSON array also starts with `[`, so `[` alone
/// does not count).
fn controller_file(path: &Path, text: &str) -> Option<&'static str> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let first = text
        .trim_start_matches('\u{FEFF}')
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with(['%', '#']))
        .unwrap_or("");
    if ext.as_deref() == Some("fis") || first == "[System]" {
        Some("a MATLAB .fis controller file")
    } else if ext.as_deref() == Some("fll") || first.starts_with("Engine:") {
        Some("a fuzzylite .fll controller file")
    } else {
        None
    }
}

/// SCENARIO is a file if one exists by that name, else a preset name. A
/// controller file given where a scenario belongs is told where it goes
/// (`fuzzynav import`), instead of being parsed as broken JSON.
/// The index of the fuzzy controller `--controller NAME` names, or the
/// one line saying why none is (the same words for every command).
pub(crate) fn fuzzy_controller_named(doc: &Scenario, name: &str) -> Result<usize> {
    let names: Vec<&str> = doc.controllers.iter().map(|e| e.name()).collect();
    match doc.controller_index(name) {
        None => Err(Fail::Input(format!(
            "--controller must name one of the scenario's controllers ({}), got {name:?}",
            names.join(", ")
        ))),
        Some(i) if doc.controllers[i].kind() != ControllerKind::Fuzzy => Err(Fail::Input(format!(
            "--controller must name a fuzzy controller, got {name:?}, of kind {}",
            doc.controllers[i].kind()
        ))),
        Some(i) => Ok(i),
    }
}

pub(crate) fn load(arg: &str) -> Result<Scenario> {
    let path = Path::new(arg);
    if path.exists() {
        let text = read_document(path)?;
        Scenario::from_json(&text).map_err(|e| match controller_file(path, &text) {
            Some(what) => Fail::Input(format!(
                "{arg} is {what}, not a scenario: `fuzzynav import {arg}` turns it into one (add `--into SCENARIO` to choose the scenario it goes into)"
            )),
            None => document_error(path, e),
        })
    } else if let Some(s) = preset(arg) {
        Ok(s)
    } else {
        Err(Fail::Input(format!(
            "{arg}: no such file, nor a preset name (presets: {})",
            preset_names()
        )))
    }
}

/// What `run` prints.
#[derive(Serialize)]
struct RunOutput<'a> {
    scenario: &'a str,
    robots: Vec<Metrics>,
}

fn run(out: &mut impl Write, scenario: &str, trace: Option<&Path>) -> Result<()> {
    let s = load(scenario)?;
    let name = s.name.clone();
    let scenario_sha256 = provenance::scenario_sha256(&s);
    let mut world = World::new(s).map_err(|e| Fail::Input(e.to_string()))?;
    match trace {
        None => while world.step() {},
        Some(path) => write_trace(&mut world, path)?,
    }
    let output = RunOutput {
        scenario: &name,
        robots: world.metrics(),
    };
    let stamped = provenance::Stamped {
        fuzzynav: provenance::this_build(),
        scenario_sha256,
        body: &output,
    };
    let json = serde_json::to_string_pretty(&stamped)
        .map_err(|e| format!("cannot serialize the metrics: {e}"))?;
    writeln!(out, "{json}").map_err(stdout_error)
}

/// Runs `world` to the end, streaming the trace in exactly the format of
/// `fuzzynav::world::trace_csv` (the wasm `traceCsv`), so the two compare
/// byte for byte.
fn write_trace(world: &mut World, path: &Path) -> Result<()> {
    let shown = path.display();
    let file = File::create(path).map_err(|e| format!("cannot write {shown}: {e}"))?;
    let mut w = BufWriter::new(file);
    let mut failed: Option<io::Error> = None;
    let names: Vec<String> = world
        .scenario()
        .controllers
        .iter()
        .map(|e| e.name().to_string())
        .collect();
    if let Err(e) = writeln!(w, "{TRACE_CSV_HEADER}") {
        failed = Some(e);
    }
    while failed.is_none()
        && world.step_with(|r| {
            if failed.is_none() {
                if let Err(e) = writeln!(w, "{}", r.csv_row(&names[r.robot])) {
                    failed = Some(e);
                }
            }
        })
    {}
    if failed.is_none() {
        if let Err(e) = w.flush() {
            failed = Some(e);
        }
    }
    match failed {
        Some(e) => Err(Fail::Input(format!("cannot write {shown}: {e}"))),
        None => Ok(()),
    }
}

/// A number argument must be finite (clap accepts `inf` and `NaN` as f64).
fn finite(flag: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Fail::Input(format!(
            "{flag} must be a finite number, got {}",
            format_number(v)
        )))
    }
}

/// A finite number within ±`bound`.
fn bounded(flag: &str, v: f64, bound: f64) -> Result<f64> {
    let v = finite(flag, v)?;
    if v.abs() > bound {
        return Err(Fail::Input(format!(
            "{flag} must be within ±{}, got {}",
            format_number(bound),
            format_number(v)
        )));
    }
    Ok(v)
}

fn surface(
    out: &mut impl Write,
    scenario: Option<&str>,
    from: f64,
    to: f64,
    samples: usize,
) -> Result<()> {
    let from = finite("--from", from)?;
    let to = finite("--to", to)?;
    if !(2..=MAX_SAMPLES).contains(&samples) {
        return Err(Fail::Input(format!(
            "--samples must be between 2 and {MAX_SAMPLES}, got {samples}"
        )));
    }
    let s = match scenario {
        Some(arg) => load(arg)?,
        None => find_preset(DEFAULT_SCENARIO)?,
    };
    let fuzzy = s.controller(ControllerKind::Fuzzy);
    let sign = s.controller(ControllerKind::Sign);
    let w = s.robot.omega_max;
    writeln!(out, "e,fuzzy,sign").map_err(stdout_error)?;
    for i in 0..samples {
        let e = fuzzynav::sampling::grid_point(from, to, i, samples);
        // The trace's spelling: shortest round-trip, exponent when shorter.
        writeln!(
            out,
            "{},{},{}",
            csv_number(e),
            csv_number(fuzzy.omega(e, w)),
            csv_number(sign.omega(e, w))
        )
        .map_err(stdout_error)?;
    }
    Ok(())
}

/// What `plan` prints: spec §7's keys.
#[derive(Serialize)]
struct PlanOutput {
    theta: Vec<f64>,
    index: Option<usize>,
    case: u8,
    phi: Option<f64>,
    e: f64,
    gamma: f64,
}

fn plan(out: &mut impl Write, scenario: &str, x: f64, y: f64, heading: f64, t: f64) -> Result<()> {
    // Same bounds as a scenario's start pose, so the geometry keeps its precision.
    let x = bounded("--x", x, limits::MAX_COORD)?;
    let y = bounded("--y", y, limits::MAX_COORD)?;
    let heading = finite("--heading", heading)?;
    let t = finite("--t", t)?;
    if !(0.0..=limits::MAX_T_MAX).contains(&t) {
        return Err(Fail::Input(format!(
            "--t must be between 0 and {}, got {}",
            format_number(limits::MAX_T_MAX),
            format_number(t)
        )));
    }
    let s = load(scenario)?;
    let p = s.plan_at(DVec2::new(x, y), heading, t);
    let output = PlanOutput {
        theta: p.theta,
        index: p.index,
        case: p.case,
        phi: p.phi,
        e: p.e,
        gamma: p.gamma,
    };
    let json = serde_json::to_string_pretty(&output)
        .map_err(|e| format!("cannot serialize the plan: {e}"))?;
    writeln!(out, "{json}").map_err(stdout_error)
}
