//! `fuzzynav sweep` (spec §13): a batch at every point of a grid of
//! document values.
//!
//! `--set PATH=V1,V2,…` names a path into the scenario document
//! (`planner.disc_radius`, `fuzzy.sets[*].width`, `controllers[2]`) and its
//! values; the grid is every combination, the first `--set` varying slowest.
//! Each point is the document with those values set, validated like any
//! document, and run as `fuzzynav batch --scenario DOC --seed S --episodes N`
//! would run it (the same code: `Batch::random` with the document's
//! controllers), so each CSV row equals that batch's summary. Every point is
//! built and checked before the first episode runs.

use crate::batch::{check_output_file, run_indices, with_threads, Batch};
use crate::progress::Progress;
use crate::provenance::{scenario_sha256, Stamped};
use crate::{load, signals, stdout_error, Fail, Result, MAX_THREADS};
use fuzzynav::batch::{BatchConfig, Summary, MAX_EPISODES};
use fuzzynav::Scenario;
use serde::Serialize;
use serde_json::Value;
use std::io::Write;
use std::path::PathBuf;

/// Most grid points a sweep runs: far beyond any plot, small enough that a
/// typo in a value list cannot queue a month of work.
const MAX_POINTS: usize = 10_000;

/// The flags of `sweep`, validated by [`sweep`] so that every bad value is
/// one line naming its flag.
#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// The base scenario: a JSON file, or a preset name if no such file exists.
    pub scenario: String,
    /// PATH=V1,V2,… : a path into the document and its values (JSON
    /// numbers, true/false, or text); may be given several times.
    #[arg(
        long = "set",
        value_name = "PATH=V1,V2,…",
        required = true,
        allow_hyphen_values = true
    )]
    pub sets: Vec<String>,
    /// Master seed of every point's batch (a whole number).
    #[arg(long, allow_hyphen_values = true)]
    pub seed: String,
    /// Episodes per point, 1 to 1000000.
    #[arg(long, allow_hyphen_values = true)]
    pub episodes: String,
    /// Worker threads (default: one per CPU).
    #[arg(long, allow_hyphen_values = true)]
    pub threads: Option<String>,
    /// Also write one CSV row per point and controller to this file.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    /// Also draw collision rate against mean ω total variation, one
    /// labelled marker per point and controller, as SVG to this file.
    #[arg(long, value_name = "FILE.svg")]
    pub svg: Option<PathBuf>,
}

/// A whole-number flag within `lo..=hi`.
fn whole(flag: &str, v: &str, lo: u64, hi: u64) -> Result<u64> {
    match v.trim().parse::<u64>() {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(Fail::Input(format!(
            "{flag} must be a whole number between {lo} and {hi}, got {v}"
        ))),
    }
}

/// One step of a document path.
#[derive(Clone, Debug, PartialEq)]
enum Step {
    Key(String),
    Index(usize),
    All,
}

/// One `--set`: its path as written and parsed, and its values.
#[derive(Serialize)]
pub(crate) struct Axis {
    path: String,
    values: Vec<Value>,
    #[serde(skip)]
    steps: Vec<Step>,
}

impl Axis {
    /// The path as the user wrote it.
    pub fn path(&self) -> &str {
        &self.path
    }
}

/// Parses `PATH=V1,V2,…`.
fn parse_set(text: &str) -> Result<Axis> {
    let bad = |why: &str| Fail::Input(format!("--set {text}: {why}"));
    let (path, values) = text
        .split_once('=')
        .ok_or_else(|| bad("must be PATH=V1,V2,… (e.g. planner.disc_radius=0.4,0.5)"))?;
    let path = path.trim();
    let steps = parse_path(path).map_err(|why| bad(&why))?;
    let values: Vec<Value> = values
        .split(',')
        .map(|v| {
            let v = v.trim();
            // JSON where it reads as JSON (numbers, true, "text"), else the
            // text itself, so `planner.mode=paper,extent` needs no quotes.
            serde_json::from_str::<Value>(v).unwrap_or_else(|_| Value::String(v.to_string()))
        })
        .collect();
    if values.iter().any(|v| v.as_str() == Some("")) {
        return Err(bad("has an empty value"));
    }
    Ok(Axis {
        path: path.to_string(),
        values,
        steps,
    })
}

/// Parses `a.b[2].c[*]` into steps.
fn parse_path(path: &str) -> std::result::Result<Vec<Step>, String> {
    let mut steps = Vec::new();
    if path.is_empty() {
        return Err("the path is empty".into());
    }
    for part in path.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if name.is_empty() && steps.is_empty() || name.is_empty() && rest.is_empty() {
            return Err(format!("\"{part}\" in the path has no field name"));
        }
        if !name.is_empty() {
            if !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                return Err(format!("\"{name}\" is not a field name"));
            }
            steps.push(Step::Key(name.to_string()));
        }
        while !rest.is_empty() {
            let close = rest
                .find(']')
                .ok_or_else(|| format!("\"{part}\" has an unclosed ["))?;
            let inside = &rest[1..close];
            steps.push(if inside == "*" {
                Step::All
            } else {
                Step::Index(
                    inside
                        .parse()
                        .map_err(|_| format!("[{inside}] must be an index or [*]"))?,
                )
            });
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return Err(format!("\"{part}\" has text after ]"));
            }
        }
    }
    Ok(steps)
}

/// Sets `value` at `steps` under `node`; `at` is the path walked so far,
/// for the message.
fn set_at(
    node: &mut Value,
    steps: &[Step],
    value: &Value,
    at: &str,
) -> std::result::Result<(), String> {
    let Some((step, rest)) = steps.split_first() else {
        *node = value.clone();
        return Ok(());
    };
    match step {
        Step::Key(k) => {
            let here = if at.is_empty() {
                k.clone()
            } else {
                format!("{at}.{k}")
            };
            let obj = node
                .as_object_mut()
                .ok_or_else(|| format!("{at} is not an object, so it has no field {k}"))?;
            if rest.is_empty() {
                // The last step may add a field the document leaves at its
                // default (the validator refuses one it does not know).
                obj.insert(k.clone(), value.clone());
                return Ok(());
            }
            if !obj.contains_key(k) {
                let known: Vec<&str> = obj.keys().map(|s| s.as_str()).collect();
                return Err(format!(
                    "{here} is not in the document (fields there: {})",
                    known.join(", ")
                ));
            }
            let child = obj.get_mut(k).expect("checked above");
            set_at(child, rest, value, &here)
        }
        Step::Index(i) => {
            let arr = node
                .as_array_mut()
                .ok_or_else(|| format!("{at} is not a list"))?;
            let len = arr.len();
            let child = arr
                .get_mut(*i)
                .ok_or_else(|| format!("{at}[{i}] is past the end of {at} ({len} entries)"))?;
            set_at(child, rest, value, &format!("{at}[{i}]"))
        }
        Step::All => {
            let arr = node
                .as_array_mut()
                .ok_or_else(|| format!("{at} is not a list"))?;
            if arr.is_empty() {
                return Err(format!("{at} is empty, so {at}[*] sets nothing"));
            }
            for (i, child) in arr.iter_mut().enumerate() {
                set_at(child, rest, value, &format!("{at}[{i}]"))?;
            }
            Ok(())
        }
    }
}

/// One grid point: its values (one per axis) and its document.
struct Point {
    values: Vec<Value>,
    scenario: Scenario,
}

/// Every combination of the axes' values, the first axis slowest.
fn grid(base: &Scenario, axes: &[Axis]) -> Result<Vec<Point>> {
    let total = axes
        .iter()
        .try_fold(1usize, |n, a| n.checked_mul(a.values.len()))
        .filter(|&n| n <= MAX_POINTS)
        .ok_or_else(|| {
            Fail::Input(format!(
                "--set: the grid has more than {MAX_POINTS} points; sweep fewer values at once"
            ))
        })?;
    let doc = serde_json::to_value(base).map_err(|e| format!("cannot read the scenario: {e}"))?;
    let mut points = Vec::with_capacity(total);
    for p in 0..total {
        let mut rem = p;
        let mut picks = vec![0usize; axes.len()];
        for (j, a) in axes.iter().enumerate().rev() {
            picks[j] = rem % a.values.len();
            rem /= a.values.len();
        }
        let mut d = doc.clone();
        let mut values = Vec::with_capacity(axes.len());
        for (a, &k) in axes.iter().zip(&picks) {
            let v = &a.values[k];
            let shown = format!("--set {}={}", a.path, v);
            set_at(&mut d, &a.steps, v, "")
                .map_err(|why| Fail::Input(format!("{shown}: {why}")))?;
            values.push(v.clone());
        }
        let scenario = Scenario::from_json(&d.to_string()).map_err(|e| {
            let which: Vec<String> = axes
                .iter()
                .zip(&values)
                .map(|(a, v)| format!("{}={v}", a.path))
                .collect();
            Fail::Input(format!("--set {}: {e}", which.join(" ")))
        })?;
        points.push(Point { values, scenario });
    }
    Ok(points)
}

/// One point of the output.
#[derive(Serialize)]
struct PointOutput {
    values: Vec<Value>,
    scenario_sha256: String,
    summary: Summary,
}

/// What `sweep` prints (after the provenance keys).
#[derive(Serialize)]
struct SweepOutput<'a> {
    scenario: &'a str,
    seed: u64,
    episodes: u64,
    sets: &'a [Axis],
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    stopped: bool,
    points: Vec<PointOutput>,
}

pub fn sweep(out: &mut impl Write, a: SweepArgs) -> Result<()> {
    let axes: Vec<Axis> = a.sets.iter().map(|s| parse_set(s)).collect::<Result<_>>()?;
    let seed = whole("--seed", &a.seed, 0, u64::MAX)?;
    let episodes = whole("--episodes", &a.episodes, 1, MAX_EPISODES)?;
    let threads = match &a.threads {
        Some(t) => Some(whole("--threads", t, 1, MAX_THREADS as u64)? as usize),
        None => None,
    };
    if let Some(p) = &a.csv {
        check_output_file("--csv", p)?;
    }
    if let Some(p) = &a.svg {
        check_output_file("--svg", p)?;
    }
    let base = load(&a.scenario)?;
    let points = grid(&base, &axes)?;
    signals::listen();
    let progress = Progress::new("sweep", points.len() as u64 * episodes);
    let indices: Vec<u64> = (0..episodes).collect();
    let mut done = Vec::new();
    let mut stopped = false;
    for (k, p) in points.iter().enumerate() {
        progress.note(format!("point {}/{}", k + 1, points.len()));
        let config = BatchConfig {
            seed,
            episodes,
            controllers: p.scenario.controllers.clone(),
            ..BatchConfig::default()
        };
        let batch = Batch::random(p.scenario.clone(), config);
        let (results, complete) =
            with_threads(threads, || run_indices(&batch, &indices, &progress))?;
        if !complete {
            // A point cut short is not the batch its row claims to be.
            stopped = true;
            break;
        }
        done.push(PointOutput {
            values: p.values.clone(),
            scenario_sha256: scenario_sha256(&p.scenario),
            summary: Summary::from_results(&results, batch.histogram()),
        });
    }
    progress.finish();
    signals::writing();
    if let Some(signal) = signals::stop_requested() {
        eprintln!(
            "sweep: stopped by {} after {} of {} points; the output holds those",
            signals::name(signal),
            done.len(),
            points.len()
        );
    }
    if let Some(path) = &a.csv {
        write_csv(path, &axes, &done)?;
    }
    if let Some(path) = &a.svg {
        let svg = crate::sweep_svg::draw(&axes, &done_rows(&done));
        std::fs::write(path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    let body = SweepOutput {
        scenario: &base.name,
        seed,
        episodes,
        sets: &axes,
        stopped,
        points: done,
    };
    let stamped = Stamped {
        fuzzynav: crate::provenance::this_build(),
        scenario_sha256: scenario_sha256(&base),
        body: &body,
    };
    let json = serde_json::to_string_pretty(&stamped)
        .map_err(|e| format!("cannot serialize the sweep: {e}"))?;
    writeln!(out, "{json}").map_err(stdout_error)
}

/// The summary columns of the CSV, after the point's values.
const SUMMARY_COLUMNS: &str = "controller,kind,episodes,reached,success_rate,collisions,timeouts,mean_path_length,mean_time_to_goal,mean_omega_total_variation,mean_omega_sign_flips";

/// A value as a CSV cell: JSON text for numbers and the like, the text itself
/// for strings, quoted where it holds a comma or a quote.
fn cell(v: &Value) -> String {
    let text = match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    };
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text
    }
}

/// One marker of the figure: a point's values, a controller, its two numbers.
pub(crate) struct Row {
    pub values: Vec<Value>,
    pub controller: String,
    pub collision_rate: f64,
    pub mean_tv: f64,
}

fn done_rows(done: &[PointOutput]) -> Vec<Row> {
    let mut rows = Vec::new();
    for p in done {
        for c in &p.summary.controllers {
            rows.push(Row {
                values: p.values.clone(),
                controller: c.controller.clone(),
                collision_rate: c.collisions as f64 / c.episodes as f64,
                mean_tv: c.mean_omega_total_variation,
            });
        }
    }
    rows
}

fn write_csv(path: &std::path::Path, axes: &[Axis], done: &[PointOutput]) -> Result<()> {
    use crate::batch::real;
    let mut text = String::new();
    for a in axes {
        text.push_str(&cell(&Value::String(a.path.clone())));
        text.push(',');
    }
    text.push_str(SUMMARY_COLUMNS);
    text.push('\n');
    let opt = |v: Option<f64>| v.map(real).unwrap_or_default();
    for p in done {
        for c in &p.summary.controllers {
            for v in &p.values {
                text.push_str(&cell(v));
                text.push(',');
            }
            text.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{}\n",
                c.controller,
                c.law.name(),
                c.episodes,
                c.reached,
                real(c.success_rate),
                c.collisions,
                c.timeouts,
                opt(c.mean_path_length),
                opt(c.mean_time_to_goal),
                real(c.mean_omega_total_variation),
                real(c.mean_omega_sign_flips),
            ));
        }
    }
    std::fs::write(path, text)
        .map_err(|e| Fail::Input(format!("cannot write {}: {e}", path.display())))
}
