//! The recording (spec §11): any past step is rebuilt exactly, even with
//! mid-run edits; seeking changes nothing; playing on from a past step
//! continues the same run bit for bit.

use fuzzynav::recording::{next_row, Recording, CHECKPOINT_EVERY};
use fuzzynav::scenario::preset;
use fuzzynav::world::{trace_csv, Status};
use fuzzynav::{Scenario, World};

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// A world compared bit for bit: `Debug` prints every f64 with round-trip
/// precision, and every field (robots, plans, metrics, scenario, scratch).
fn bits(w: &World) -> String {
    format!("{w:?}")
}

/// The edits of the run below, each applied before the step `k`: obstacles
/// moved, the fuzzy controller changed, t_max cut short (robots time out)
/// and then extended (they are revived), two edits at one step, and an
/// edit on a checkpoint's step.
fn edit_at(k: usize, s: &Scenario) -> Vec<Scenario> {
    let mut out = Vec::new();
    match k {
        37 => {
            let mut a = s.clone();
            a.obstacles[0].x += 0.7;
            out.push(a.clone());
            a.obstacles[1].speed = 0.02;
            out.push(a);
        }
        k if k == CHECKPOINT_EVERY => {
            let mut a = s.clone();
            a.fuzzy.consequents[5] = 0.15;
            out.push(a);
        }
        400 => {
            let mut a = s.clone();
            a.t_max = 40.0; // < now: every robot times out on the next step
            out.push(a);
        }
        401 => {
            let mut a = s.clone();
            a.t_max = 300.0; // revives them
            out.push(a.clone());
            a.robot.omega_max = 0.25; // a second edit on the same step
            out.push(a);
        }
        550 => {
            let mut a = s.clone();
            a.planner.safety_margin = 0.2;
            out.push(a);
        }
        _ => {}
    }
    out
}

/// Runs paper-dynamic with the edits, keeping the head's bits at every k.
fn edited_run(limit: usize) -> (Recording, Vec<String>) {
    let mut rec = Recording::new(preset("paper-dynamic").unwrap()).unwrap();
    let mut seen = Vec::new();
    loop {
        for s in edit_at(rec.k(), rec.head().scenario()) {
            assert_eq!(rec.update(s), Ok(false));
        }
        assert_eq!(seen.len(), rec.k());
        seen.push(bits(rec.head()));
        let k = rec.k();
        if k >= limit {
            break;
        }
        rec.step();
        assert!(rec.k() > k, "the run goes on at k = {k}");
    }
    (rec, seen)
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn every_past_step_is_rebuilt_bit_for_bit_with_mid_run_edits() {
    let (rec, seen) = edited_run(600);
    assert!(rec.k() >= 600, "the run went past every edit");
    assert!(
        rec.edits().len() >= 4,
        "edits logged: {}",
        rec.edits().len()
    );
    // The timed-out robots were revived and went on.
    assert!(rec
        .head()
        .robots()
        .iter()
        .all(|r| r.status != Status::TimedOut));
    for (k, want) in seen.iter().enumerate() {
        assert_eq!(&bits(&rec.world_at(k)), want, "world at k = {k}");
    }
    // Beyond the head clamps to the head.
    assert_eq!(bits(&rec.world_at(rec.k() + 50)), bits(rec.head()));
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn playing_on_from_a_past_step_is_the_same_run() {
    let (rec, _) = edited_run(600);
    for k in [
        0, 1, 36, 37, 38, 255, 256, 257, 401, 402, 403, 404, 470, 599,
    ] {
        let mut w = rec.world_at(k);
        rec.advance(&mut w, 1);
        assert_eq!(bits(&w), bits(&rec.world_at(k + 1)), "advance 1 from {k}");
        rec.advance(&mut w, 123);
        assert_eq!(
            bits(&w),
            bits(&rec.world_at(k + 124)),
            "advance 123 more from {k}"
        );
        // Rows of a rebuilt world agree with the recorded ones.
        let w = rec.world_at(k);
        for i in 0..w.robots().len() {
            assert_eq!(
                rec.row_at(&w, i),
                next_row(&w, i),
                "row of robot {i} at k = {k}"
            );
        }
    }
    // Truncating at k and replaying the same edits gives the same recording.
    for k in [0, 200, 256, 400, 401, 402, 550] {
        let mut again = rec.clone();
        again.truncate(k);
        assert_eq!(again.k(), k);
        assert_eq!(bits(again.head()), bits(&rec.world_at(k)));
        loop {
            if again.k() > k {
                for s in edit_at(again.k(), again.head().scenario()) {
                    again.update(s).unwrap();
                }
            }
            if again.k() >= rec.k() {
                break;
            }
            again.step();
        }
        assert_eq!(bits(again.head()), bits(rec.head()), "replayed from {k}");
        assert_eq!(
            again.trace_csv(),
            rec.trace_csv(),
            "trace replayed from {k}"
        );
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn recorded_trace_is_the_cli_trace_and_seeking_changes_nothing() {
    for name in ["paper-static", "paper-dynamic"] {
        let s = preset(name).unwrap();
        let cli = trace_csv(&s).unwrap();
        let mut rec = Recording::new(s.clone()).unwrap();
        // Part-way: the full trace completes the run on a copy.
        for _ in 0..300 {
            rec.step();
        }
        let head_before = bits(rec.head());
        let rows_before = rec.trace_csv();
        assert_eq!(rec.full_trace_csv(), cli, "{name}: completed trace");
        for k in [0, 5, 150, 299, 300] {
            let w = rec.world_at(k);
            assert_eq!(w.k(), k);
        }
        assert_eq!(
            bits(rec.head()),
            head_before,
            "{name}: seeking left the head alone"
        );
        assert_eq!(rec.trace_csv(), rows_before);
        while rec.step() {}
        assert_eq!(rec.trace_csv(), cli, "{name}: recorded trace");
        assert_eq!(rec.full_trace_csv(), cli);
        assert_eq!(
            rec.head().metrics(),
            World::new(s).unwrap().run(),
            "{name}: metrics"
        );
        // Each recorded row is the CLI's row at its step.
        let lines: Vec<&str> = cli.lines().collect();
        let w = rec.world_at(100);
        let row = rec
            .row_at(&w, 0)
            .unwrap()
            .csv_row(w.scenario().controllers[0].name());
        assert!(lines.contains(&row.as_str()), "{row}");
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn resets_and_edits_before_the_first_step_start_the_recording_over() {
    let s = preset("paper-static").unwrap();
    let mut rec = Recording::new(s.clone()).unwrap();
    let mut moved = s.clone();
    moved.obstacles[0].y += 1.0;
    assert_eq!(rec.update(moved.clone()), Ok(false));
    assert!(
        rec.edits().is_empty(),
        "an edit at k = 0 is the run's start"
    );
    assert_eq!(rec.initial(), &moved);
    while rec.step() {}
    assert_eq!(rec.trace_csv(), trace_csv(&moved).unwrap());
    // A change of dt resets: a new recording of the new document.
    let mut fine = moved.clone();
    fine.dt = 0.05;
    assert_eq!(rec.update(fine.clone()), Ok(true));
    assert_eq!(rec.k(), 0);
    assert!(rec.tracks().iter().all(|t| t.is_empty()));
    while rec.step() {}
    assert_eq!(rec.trace_csv(), trace_csv(&fine).unwrap());
    rec.reset();
    assert_eq!(rec.k(), 0);
    assert_eq!(rec.trace_csv().lines().count(), 1);
    // An invalid edit changes nothing.
    let mut bad = fine.clone();
    bad.robot.speed = -1.0;
    assert!(rec.update(bad).is_err());
    assert_eq!(rec.head().scenario(), &fine);
}
