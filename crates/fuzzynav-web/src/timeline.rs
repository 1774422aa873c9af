//! The timeline of a [`Sim`] (spec §11): the step *shown* is kept
//! apart from the step *simulated* (the recording's head). Seeking rebuilds
//! the world at a past step from the core's recording; nothing the run made
//! changes, and playing on from there replays the recorded steps (edits
//! included) before simulating new ones. The history is kept once, in the
//! core's recording; the page views its columns in place.

use crate::{js_error, Sim};
use wasm_bindgen::prelude::*;

impl Sim {
    /// Moves the step shown `n` steps on: through the recording while behind
    /// the head, then by stepping the head.
    pub(crate) fn advance(&mut self, n: usize) {
        let head = self.rec.k();
        let k = self.world.k();
        if k < head {
            let along = n.min(head - k);
            self.rec.advance(&mut self.world, along);
            if self.world.k() < head {
                return;
            }
            self.simulate(n - along);
        } else {
            self.simulate(n);
        }
    }

    /// Steps the head `n` times (or until it is done) and shows it.
    fn simulate(&mut self, n: usize) {
        for _ in 0..n {
            if !self.rec.step() {
                break;
            }
        }
        self.world = self.rec.head().clone();
    }

    /// Shows step `k`, simulating up to it first if it is beyond the head
    /// (never past the end of the run). Returns the step shown.
    pub(crate) fn show_step(&mut self, k: usize) -> usize {
        let head = self.rec.k();
        if k > head {
            // Simulate up to k; shown from the head on.
            self.world = self.rec.head().clone();
            self.simulate(k - head);
        } else if k != self.world.k() {
            self.world = if k > self.world.k()
                && k - self.world.k() < fuzzynav::recording::CHECKPOINT_EVERY
            {
                let mut w = std::mem::replace(&mut self.world, self.rec.head().clone());
                let n = k - w.k();
                self.rec.advance(&mut w, n);
                w
            } else {
                self.rec.world_at(k)
            };
        }
        self.world.k()
    }
}

#[wasm_bindgen]
impl Sim {
    /// Shows the step k = round(t / dt) as the run had it, simulating up to
    /// it first if it has not been reached (never past the end of the run).
    /// Returns the time shown. `t` must be a finite number ≥ 0 (seconds).
    pub fn seek(&mut self, t: f64) -> Result<f64, JsError> {
        if !t.is_finite() || t < 0.0 {
            return Err(js_error(format!(
                "seek: t must be a finite number of seconds ≥ 0, got {}",
                fuzzynav::format_number(t)
            )));
        }
        let dt = self.world.scenario().dt;
        // Beyond any run's end (the validator caps n), so the cast is safe.
        let k = (t / dt).round().min(self.world.n() as f64 + 1.0) as usize;
        self.show_step(k);
        Ok(self.world.time())
    }

    /// Shows step `k` (clamped to the run); returns the step shown.
    #[wasm_bindgen(js_name = seekStep)]
    pub fn seek_step(&mut self, k: f64) -> usize {
        let k = if k.is_finite() {
            k.max(0.0).round()
        } else {
            0.0
        };
        self.show_step(k.min(self.world.n() as f64 + 1.0) as usize)
    }

    /// The step shown, k (its time is `time()`).
    #[wasm_bindgen(js_name = shownStep)]
    pub fn shown_step(&self) -> usize {
        self.world.k()
    }

    /// The furthest step simulated (the head's k): the scrubber's end.
    #[wasm_bindgen(js_name = headStep)]
    pub fn head_step(&self) -> usize {
        self.rec.k()
    }

    /// The furthest time simulated, k_head · dt.
    #[wasm_bindgen(js_name = headTime)]
    pub fn head_time(&self) -> f64 {
        self.rec.head().time()
    }

    /// Whether the run is over at the head (nothing more to simulate).
    #[wasm_bindgen(js_name = headFinished)]
    pub fn head_finished(&self) -> bool {
        self.rec.head().finished()
    }

    /// Whether the step shown is the head (the live end of the run).
    #[wasm_bindgen(js_name = atHead)]
    pub fn at_head(&self) -> bool {
        self.world.k() == self.rec.k()
    }

    /// Number of edits logged since the run started (mid-run edits).
    #[wasm_bindgen(js_name = editCount)]
    pub fn edit_count(&self) -> usize {
        self.rec.edits().len()
    }

    /// Number of history rows of robot `i` before the step shown: its trail
    /// up to the time shown.
    #[wasm_bindgen(js_name = rowsShown)]
    pub fn rows_shown(&self, i: usize) -> usize {
        self.rec
            .tracks()
            .get(i)
            .map_or(0, |tr| tr.rows_before(self.world.time()))
    }

    /// A view (no copy) of one history column of robot `i`: `"t"`, `"x"`,
    /// `"y"`, `"heading"`, `"omega"` or `"e"`, every recorded row.
    ///
    /// The view points into wasm memory: it is valid until the next call
    /// that steps, edits, resets or frees this `Sim` (the column may move),
    /// or until wasm memory grows (it is then detached, length 0). The page
    /// fetches fresh views after each of those.
    #[wasm_bindgen(js_name = historyView)]
    pub fn history_view(&self, i: usize, column: &str) -> Result<js_sys::Float64Array, JsError> {
        let tr = self
            .rec
            .tracks()
            .get(i)
            .ok_or_else(|| js_error(format!("no robot {i}")))?;
        let col = match column {
            "t" => &tr.t,
            "x" => &tr.x,
            "y" => &tr.y,
            "heading" => &tr.heading,
            "omega" => &tr.omega,
            "e" => &tr.e,
            _ => {
                return Err(js_error(format!(
                    "historyView: column must be t, x, y, heading, omega or e, got \"{column}\""
                )))
            }
        };
        // SAFETY: the view is handed to JS at once and documented as valid
        // only until this Sim next mutates or wasm memory grows; no Rust code
        // reads it.
        Ok(unsafe { js_sys::Float64Array::view(col) })
    }

    /// A view (no copy) of robot `i`'s planner cases (0–4), like `historyView`.
    #[wasm_bindgen(js_name = historyCases)]
    pub fn history_cases(&self, i: usize) -> Result<js_sys::Uint8Array, JsError> {
        let tr = self
            .rec
            .tracks()
            .get(i)
            .ok_or_else(|| js_error(format!("no robot {i}")))?;
        // SAFETY: as in `history_view`.
        Ok(unsafe { js_sys::Uint8Array::view(&tr.case) })
    }

    /// The recorded trace CSV: every step simulated so far, in the CLI's
    /// format (`fuzzynav run --trace`), with the edits made mid-run in force
    /// from the steps they were made at.
    #[wasm_bindgen(js_name = recordedTraceCsv)]
    pub fn recorded_trace_csv(&self) -> String {
        self.rec.trace_csv()
    }

    /// The whole run's trace CSV: the recorded steps, then the rest of the
    /// run simulated on a copy with the parameters in force now. Without
    /// mid-run edits this is byte for byte `fuzzynav run --trace` of the
    /// scenario; nothing shown changes.
    #[wasm_bindgen(js_name = runTraceCsv)]
    pub fn run_trace_csv(&self) -> String {
        self.rec.full_trace_csv()
    }
}
