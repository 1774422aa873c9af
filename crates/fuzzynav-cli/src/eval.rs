//! `fuzzynav eval FILE` (spec §16): a controller evaluated at the points
//! of a CSV on stdin, the outputs written as CSV on stdout.
//!
//! FILE is a `.fll` or `.fis` file, read by `fuzzynav-engine` (the general
//! engine, computing as pyfuzzylite does), or a scenario (file or preset
//! name), whose fuzzy controller is evaluated as its robot runs it: input
//! `e`, output `omega`, with the core's clamps. Rows are evaluated in order
//! by one engine, so an output's `lock-previous` sees the row before.

use crate::{load, stdout_error, Fail, Result};
use fuzzynav::controller::ControllerKind;
use fuzzynav_engine::Engine;
use std::fs::File;
use std::io::{BufRead, Read, Write};
use std::path::Path;

/// Largest controller file read (the scenario document's own limit).
const MAX_FILE_BYTES: usize = 1 << 20;

/// What is evaluated: the general engine, a scenario's controller of e,
/// or a scenario's general controller (its inputs' names, the signal each
/// reads, and ω_max).
enum Evaluator {
    Engine(Box<Engine>),
    Scenario(fuzzynav::controller::Controller, f64),
    General(fuzzynav::controller::Controller, Vec<(String, usize)>, f64),
}

impl Evaluator {
    fn inputs(&self) -> Vec<String> {
        match self {
            Evaluator::Engine(e) => e.inputs.iter().map(|v| v.var.name.clone()).collect(),
            Evaluator::Scenario(..) => vec!["e".into()],
            Evaluator::General(_, inputs, _) => inputs.iter().map(|(n, _)| n.clone()).collect(),
        }
    }

    fn outputs(&self) -> Vec<String> {
        match self {
            Evaluator::Engine(e) => e.outputs.iter().map(|v| v.var.name.clone()).collect(),
            Evaluator::Scenario(..) | Evaluator::General(..) => vec!["omega".into()],
        }
    }

    fn eval(&mut self, x: &[f64], out: &mut Vec<f64>) {
        out.clear();
        match self {
            Evaluator::Engine(e) => {
                for (i, &v) in x.iter().enumerate() {
                    e.set_input(i, v);
                }
                e.process();
                out.extend((0..e.outputs.len()).map(|o| e.output(o)));
            }
            Evaluator::Scenario(c, w) => out.push(c.omega(x[0], *w)),
            Evaluator::General(c, inputs, w) => {
                // The robot's signals, each input where its file reads it.
                let mut s = fuzzynav::Signals::default();
                for ((_, k), &v) in inputs.iter().zip(x) {
                    s.set_at(*k, v);
                }
                out.push(c.command(&s, *w));
            }
        }
    }
}

/// A number as CSV text: the shortest that reads back the same, `nan`,
/// `inf` and `-inf` spelled so.
fn num(v: f64) -> String {
    if v.is_nan() {
        "nan".into()
    } else if v.is_infinite() {
        if v > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        format!("{v:?}")
    }
}

fn open(file: &Path, controller: Option<&str>) -> Result<Evaluator> {
    let shown = file.display();
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    if !(name.ends_with(".fll") || name.ends_with(".fis")) {
        let arg = file.to_string_lossy();
        let s = load(&arg)?;
        let w = s.robot.omega_max;
        let Some(name) = controller else {
            return Ok(Evaluator::Scenario(s.controller(ControllerKind::Fuzzy), w));
        };
        let c = s.controller_at(crate::fuzzy_controller_named(&s, name)?);
        if let fuzzynav::Controller::General(g) = &c {
            let inputs = g
                .engine()
                .inputs
                .iter()
                .zip(g.signals_read())
                .map(|(v, &k)| (v.var.name.clone(), k))
                .collect();
            return Ok(Evaluator::General(c, inputs, w));
        }
        return Ok(Evaluator::Scenario(c, w));
    }
    if controller.is_some() {
        return Err(Fail::Input(format!(
            "--controller is for a scenario, and {} is a controller file",
            file.display()
        )));
    }
    let f = File::open(file).map_err(|e| format!("cannot read {shown}: {e}"))?;
    let mut bytes = Vec::new();
    f.take(MAX_FILE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("cannot read {shown}: {e}"))?;
    if bytes.len() > MAX_FILE_BYTES {
        return Err(Fail::Input(format!(
            "{shown} is longer than {MAX_FILE_BYTES} bytes: not a controller file"
        )));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        let line = 1 + e.as_bytes()[..e.utf8_error().valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        format!("{line}: not UTF-8 text: {shown} is not a .fis or .fll text file")
    })?;
    let engine = fuzzynav_engine::parse(&name, &text).map_err(|e| Fail::Input(e.to_string()))?;
    Ok(Evaluator::Engine(Box::new(engine)))
}

/// Reads the points from `input` and writes one row of outputs per point.
pub fn eval(
    out: &mut impl Write,
    file: &Path,
    controller: Option<&str>,
    input: impl BufRead,
) -> Result<()> {
    let mut ev = open(file, controller)?;
    let names = ev.inputs();
    let mut lines = input.lines().enumerate();
    // The header: every input once, in any order.
    let (header_no, header) = loop {
        match lines.next() {
            None => {
                return Err(Fail::Input(format!(
                    "stdin is empty: expected a CSV header naming the inputs ({})",
                    names.join(",")
                )))
            }
            Some((i, l)) => {
                let l = l.map_err(|e| format!("cannot read stdin: {e}"))?;
                if !l.trim().is_empty() {
                    break (i + 1, l);
                }
            }
        }
    };
    let cols: Vec<String> = header
        .split(',')
        .map(|c| c.trim().trim_matches('"').to_string())
        .collect();
    let mut order = Vec::with_capacity(cols.len());
    for c in &cols {
        let Some(i) = names.iter().position(|n| n == c) else {
            return Err(Fail::Input(format!(
                "stdin line {header_no}: \"{c}\" is not an input of {} (inputs: {})",
                file.display(),
                names.join(",")
            )));
        };
        if order.contains(&i) {
            return Err(Fail::Input(format!(
                "stdin line {header_no}: input \"{c}\" is named twice"
            )));
        }
        order.push(i);
    }
    if let Some(missing) = names.iter().enumerate().find(|(i, _)| !order.contains(i)) {
        return Err(Fail::Input(format!(
            "stdin line {header_no}: the header does not name input \"{}\" (inputs: {})",
            missing.1,
            names.join(",")
        )));
    }
    writeln!(out, "{}", ev.outputs().join(",")).map_err(stdout_error)?;
    let mut x = vec![f64::NAN; names.len()];
    let mut y = Vec::new();
    for (i, l) in lines {
        let no = i + 1;
        let l = l.map_err(|e| format!("cannot read stdin: {e}"))?;
        if l.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = l.split(',').collect();
        if fields.len() != cols.len() {
            return Err(Fail::Input(format!(
                "stdin line {no}: expected {} values, got {}",
                cols.len(),
                fields.len()
            )));
        }
        for (k, f) in fields.iter().enumerate() {
            let f = f.trim();
            x[order[k]] = f.parse::<f64>().map_err(|_| {
                format!(
                    "stdin line {no}: {}: expected a number (or nan), got \"{}\"",
                    cols[k],
                    f.chars().take(60).collect::<String>()
                )
            })?;
        }
        ev.eval(&x, &mut y);
        let row: Vec<String> = y.iter().map(|&v| num(v)).collect();
        writeln!(out, "{}", row.join(",")).map_err(stdout_error)?;
    }
    Ok(())
}
