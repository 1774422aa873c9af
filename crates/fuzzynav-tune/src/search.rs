//! argmin's Nelder–Mead, turned into an ask/tell search.
//!
//! argmin's solvers pull costs from a `CostFunction` synchronously, which a
//! page whose evaluations run in Web Workers cannot offer. So the solver is
//! driven here one iteration at a time (its `Solver::init` / `next_iter`,
//! never argmin's `Executor`, which reads a clock) against a cost function
//! that only *looks up* costs already told. When an iteration needs a point
//! that has not been evaluated yet, the lookup fails, the solver and its state
//! are restored to their copies from before the iteration, and the point is
//! asked for; once it is told, the same iteration is run again and now gets
//! past it. Nelder–Mead is deterministic, so the replay takes the same path,
//! and the search is a pure function of the costs told.
//!
//! When the simplex has collapsed (the last points asked all lie within a
//! tiny distance of the best) or an iteration finds only known points, the
//! search restarts from the best point with a new simplex, step sizes
//! cycling 1, ½, ¼, so the whole budget keeps exploring.

use argmin::core::{CostFunction, Error, IterState, Problem, Solver, State as _};
use argmin::solver::neldermead::NelderMead;
use argmin_math::{ArgminAdd, ArgminMul, ArgminSub};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::rc::Rc;

/// A point of the search space, with the vector arithmetic Nelder–Mead
/// needs (argmin-math's own `Vec<f64>` impls would bring rand along).
#[derive(Clone, Debug, PartialEq)]
pub struct Point(pub Vec<f64>);

impl ArgminAdd<Point, Point> for Point {
    fn add(&self, other: &Point) -> Point {
        Point(self.0.iter().zip(&other.0).map(|(a, b)| a + b).collect())
    }
}

impl ArgminSub<Point, Point> for Point {
    fn sub(&self, other: &Point) -> Point {
        Point(self.0.iter().zip(&other.0).map(|(a, b)| a - b).collect())
    }
}

impl ArgminMul<f64, Point> for Point {
    fn mul(&self, f: &f64) -> Point {
        Point(self.0.iter().map(|a| a * f).collect())
    }
}

type State = IterState<Point, (), (), (), (), f64>;

/// Costs told so far, keyed by the bits of the point.
type Cache = Rc<RefCell<BTreeMap<Vec<u64>, f64>>>;

fn key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// A cost function that answers from the cache and records the first miss.
struct Lookup {
    cache: Cache,
    missing: Rc<RefCell<Option<Vec<f64>>>>,
}

impl CostFunction for Lookup {
    type Param = Point;
    type Output = f64;

    fn cost(&self, p: &Self::Param) -> Result<f64, Error> {
        if let Some(&v) = self.cache.borrow().get(&key(&p.0)) {
            return Ok(v);
        }
        *self.missing.borrow_mut() = Some(p.0.clone());
        Err(Error::msg("not evaluated yet"))
    }
}

/// Iterations in a row that need no new point before the search restarts.
const MAX_IDLE_ITERATIONS: usize = 20;
/// A simplex whose recent points are all this close (∞-norm, in units of its
/// step) to the best point has collapsed.
const COLLAPSE: f64 = 1e-3;

/// An ask/tell Nelder–Mead search over ℝᵈ from the origin.
pub struct Search {
    dim: usize,
    cache: Cache,
    missing: Rc<RefCell<Option<Vec<f64>>>>,
    solver: Option<(NelderMead<Point, f64>, State)>,
    simplex: Vec<Vec<f64>>,
    step: f64,
    restarts: u32,
    best: Option<(Vec<f64>, f64)>,
    recent: Vec<Vec<f64>>,
}

impl Search {
    /// A search in `dim` dimensions whose first simplex is the origin and the
    /// origin plus one unit along each axis.
    pub fn new(dim: usize) -> Search {
        let mut s = Search {
            dim,
            cache: Rc::new(RefCell::new(BTreeMap::new())),
            missing: Rc::new(RefCell::new(None)),
            solver: None,
            simplex: Vec::new(),
            step: 1.0,
            restarts: 0,
            best: None,
            recent: Vec::new(),
        };
        s.simplex = s.simplex_at(&vec![0.0; dim], 1.0);
        s
    }

    fn simplex_at(&self, x0: &[f64], step: f64) -> Vec<Vec<f64>> {
        let mut v = vec![x0.to_vec()];
        for k in 0..self.dim {
            let mut p = x0.to_vec();
            p[k] += step;
            v.push(p);
        }
        v
    }

    fn known(&self, x: &[f64]) -> bool {
        self.cache.borrow().contains_key(&key(x))
    }

    /// Records the cost of a point asked for.
    pub fn tell(&mut self, x: &[f64], cost: f64) {
        // NaN would break Nelder–Mead's sorting; it cannot come from a score.
        let cost = if cost.is_nan() { f64::INFINITY } else { cost };
        self.cache.borrow_mut().insert(key(x), cost);
        if self.best.as_ref().map_or(true, |(_, b)| cost < *b) {
            self.best = Some((x.to_vec(), cost));
        }
    }

    /// Starts a new simplex about the best point.
    fn restart(&mut self) {
        self.restarts += 1;
        self.step = [1.0, 0.5, 0.25][self.restarts as usize % 3];
        let x0 = self
            .best
            .as_ref()
            .map_or_else(|| vec![0.0; self.dim], |(x, _)| x.clone());
        self.simplex = self.simplex_at(&x0, self.step);
        self.solver = None;
        self.recent.clear();
    }

    fn collapsed(&self) -> bool {
        let Some((best, _)) = &self.best else {
            return false;
        };
        self.recent.len() > 2 * self.dim + 2
            && self.recent.iter().all(|p| {
                p.iter()
                    .zip(best)
                    .all(|(a, b)| (a - b).abs() <= COLLAPSE * self.step)
            })
    }

    /// The points to evaluate next (each not evaluated yet): the simplex's
    /// vertices at a (re)start, then one point per Nelder–Mead step.
    pub fn ask(&mut self) -> Vec<Vec<f64>> {
        // Bounded: each pass either returns, or restarts (which asks for new
        // vertices), so this loop runs at most a few times.
        for _ in 0..4 {
            if self.solver.is_none() {
                let missing: Vec<Vec<f64>> = self
                    .simplex
                    .iter()
                    .filter(|p| !self.known(p))
                    .cloned()
                    .collect();
                if !missing.is_empty() {
                    self.recent.extend(missing.iter().cloned());
                    return missing;
                }
                let mut nm = NelderMead::new(self.simplex.iter().cloned().map(Point).collect());
                let mut problem = Problem::new(self.lookup());
                match nm.init(&mut problem, State::new()) {
                    Ok((state, _)) => self.solver = Some((nm, state)),
                    Err(_) => {
                        self.restart();
                        continue;
                    }
                }
            }
            if self.collapsed() {
                self.restart();
                continue;
            }
            for _ in 0..MAX_IDLE_ITERATIONS {
                let (nm, state) = self.solver.as_ref().expect("initialised above");
                let mut nm = nm.clone();
                let mut problem = Problem::new(self.lookup());
                match nm.next_iter(&mut problem, state.clone()) {
                    Ok((state, _)) => self.solver = Some((nm, state)),
                    Err(_) => {
                        // The iteration needs a new point: leave the solver
                        // as it was before it, and ask for the point.
                        if let Some(p) = self.missing.borrow_mut().take() {
                            self.recent.push(p.clone());
                            if self.recent.len() > 4 * self.dim + 4 {
                                self.recent.remove(0);
                            }
                            return vec![p];
                        }
                        break;
                    }
                }
            }
            self.restart();
        }
        // Unreachable in practice: a fresh simplex always has new vertices
        // unless every one was told already. Ask for a nudged best point.
        let mut p = self
            .best
            .as_ref()
            .map_or_else(|| vec![0.0; self.dim], |(x, _)| x.clone());
        let k = self.restarts as usize % self.dim.max(1);
        if let Some(v) = p.get_mut(k) {
            *v += self.step * 0.37;
        }
        vec![p]
    }

    fn lookup(&self) -> Lookup {
        Lookup {
            cache: Rc::clone(&self.cache),
            missing: Rc::clone(&self.missing),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A shifted sphere: the search must get close to its minimum.
    #[test]
    fn finds_the_minimum_of_a_sphere_by_ask_and_tell() {
        let f = |x: &[f64]| (x[0] - 1.0).powi(2) + (x[1] + 0.5).powi(2) + x[2].powi(2);
        let mut s = Search::new(3);
        let mut best = f64::INFINITY;
        for _ in 0..300 {
            for p in s.ask() {
                let c = f(&p);
                best = best.min(c);
                s.tell(&p, c);
            }
        }
        assert!(best < 1e-6, "best {best}");
    }

    /// The search is a function of the costs told, not of the order they
    /// arrive in: the page's workers finish a round's points in any order.
    /// A search told each round's points last first asks what one told them
    /// in order asks (the costs here have no ties, so the best is the same).
    #[test]
    fn the_order_of_tells_within_a_round_does_not_matter() {
        let f = |x: &[f64]| (x[0] - 0.3).abs() + (x[1] * 2.0).sin().abs();
        let (mut forward, mut backward) = (Search::new(2), Search::new(2));
        let mut multi = 0;
        for round in 0..80 {
            let points = forward.ask();
            assert_eq!(backward.ask(), points, "round {round}");
            multi += usize::from(points.len() > 1);
            for p in &points {
                forward.tell(p, f(p));
            }
            for p in points.iter().rev() {
                backward.tell(p, f(p));
            }
        }
        assert!(multi >= 2, "rounds of several points: {multi}");
    }

    #[test]
    fn a_flat_cost_keeps_asking_new_points() {
        let mut s = Search::new(2);
        let mut seen = std::collections::BTreeSet::new();
        for _ in 0..60 {
            for p in s.ask() {
                assert!(seen.insert(key(&p)), "asked twice: {p:?}");
                s.tell(&p, 1.0);
            }
        }
    }
}
