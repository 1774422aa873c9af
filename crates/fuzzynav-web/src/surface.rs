//! The control surface of a general fuzzy controller with two inputs
//! (spec §16), for the fuzzy editor's heat map: ω over a grid of the two
//! inputs' ranges, computed as `fuzzynav eval DOC --controller NAME`
//! computes it (the robot's law with its clamps, one controller evaluating
//! the points in order), and the signals a robot's controller read at its
//! latest step, for the point marked on it. Like the rest of this crate it only moves
//! values across.

use super::{js_error, scenario_from_js, to_js, Sim};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// One axis of the surface: an input of the controller's file.
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "SurfaceAxis"))]
pub(crate) struct Axis {
    /// The input's name in the file.
    name: String,
    /// The signal it reads (an index into `[e, de, d, g]`).
    signal: usize,
    /// Its range.
    min: f64,
    max: f64,
}

/// What `generalSurface` returns.
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS), ts(rename = "GeneralSurface"))]
pub(crate) struct Surface {
    /// The first input (columns) and the second (rows).
    x: Axis,
    y: Axis,
    /// The grid's values of each input, from `min` to `max`.
    xs: Vec<f64>,
    ys: Vec<f64>,
    /// ω at (xs[i], ys[j]) as `omega[j * xs.len() + i]`, rad/s, clamped to
    /// ±`omega_max` as the robot's (0 where the engine gives NaN).
    omega: Vec<f64>,
    omega_max: f64,
}

/// ω of the general controller at `index` of `doc` over an `n` × `n` grid
/// of its two inputs' ranges (2 ≤ n ≤ 200), the points evaluated row by row
/// (rows: the second input, from its minimum up; in each row the first
/// input from its minimum up) by one controller, so that `fuzzynav eval
/// DOC --controller NAME` of the same points, in the same order, gives the
/// same numbers. Throws for a controller that is not general or does not
/// have exactly two inputs.
#[wasm_bindgen(js_name = generalSurface, unchecked_return_type = "GeneralSurface")]
pub fn general_surface(
    #[wasm_bindgen(unchecked_param_type = "Scenario")] doc: JsValue,
    index: f64,
    n: f64,
) -> Result<JsValue, JsError> {
    let s = scenario_from_js(doc)?;
    let i = index as usize;
    if !(index >= 0.0 && index.fract() == 0.0 && i < s.controllers.len()) {
        return Err(js_error(format!(
            "index must name one of the scenario's {} controllers, got {}",
            s.controllers.len(),
            fuzzynav::format_number(index)
        )));
    }
    if !(2.0..=200.0).contains(&n) || n.fract() != 0.0 {
        return Err(js_error(format!(
            "n must be a whole number from 2 to 200, got {}",
            fuzzynav::format_number(n)
        )));
    }
    let n = n as usize;
    let mut c = s.controller_at(i);
    let (x, y) = match &c {
        fuzzynav::Controller::General(g) if g.engine().inputs.len() == 2 => {
            let axis = |k: usize| {
                let v = &g.engine().inputs[k].var;
                Axis {
                    name: v.name.clone(),
                    signal: g.signals_read()[k],
                    min: v.minimum,
                    max: v.maximum,
                }
            };
            (axis(0), axis(1))
        }
        fuzzynav::Controller::General(g) => {
            return Err(js_error(format!(
                "{} has {} inputs: the surface is drawn for two",
                s.controllers[i].name(),
                g.engine().inputs.len()
            )))
        }
        _ => {
            return Err(js_error(format!(
                "{} is not a general fuzzy controller",
                s.controllers[i].name()
            )))
        }
    };
    let grid = |a: &Axis| -> Vec<f64> { fuzzynav::scenario::grid(a.min, a.max, n).collect() };
    let (xs, ys) = (grid(&x), grid(&y));
    let w = s.robot.omega_max;
    let mut omega = Vec::with_capacity(n * n);
    for &vy in &ys {
        for &vx in &xs {
            let mut sig = fuzzynav::Signals::default();
            for (signal, v) in [(x.signal, vx), (y.signal, vy)] {
                sig.set_at(signal, v);
            }
            omega.push(c.command(&sig, w));
        }
    }
    to_js(&Surface {
        x,
        y,
        xs,
        ys,
        omega,
        omega_max: w,
    })
}

#[wasm_bindgen]
impl Sim {
    /// The signals robot `i`'s controller read at its latest step (the one
    /// that led to the step shown; all 0 at t = 0), `[e, de, d, g]`:
    /// heading error, its rate, obstacle and goal distance (spec §16).
    pub fn signals(&self, i: usize) -> Result<Vec<f64>, JsError> {
        let r = self
            .world
            .robots()
            .get(i)
            .ok_or_else(|| js_error(format!("no robot {i}")))?;
        let s = r.signals;
        Ok(vec![
            s.heading_error,
            s.heading_error_rate,
            s.obstacle_distance,
            s.goal_distance,
        ])
    }
}
