//! What a tune reports: every candidate, the finalists, the validation
//! rows with their intervals and the paired verdicts against `sign` and
//! `saturation` ([`Report`]), and how the tuner builds it once done.

use crate::objective::{Objective, Pairs, Terms};
use crate::options::{validation_seed, TuneOptions};
use crate::subject::Subject;
use crate::{Phase, Tuner};
use fuzzynav::stats;
use serde::Serialize;

/// One evaluated candidate (the page's scatter and convergence plot).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Candidate {
    /// 0-based evaluation number; 0 is the search's start.
    pub evaluation: u64,
    /// Its objective and terms on the training episodes.
    pub training: Terms,
    /// The controller.
    pub fuzzy: Subject,
}

/// How far the tuner is (the progress bar and the page's progress line).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Progress {
    /// The current phase.
    pub phase: Phase,
    /// Candidates evaluated.
    pub evaluations: u64,
    /// The budget.
    pub budget: u64,
    /// Best objective so far (`None` before the first candidate).
    pub best_objective: Option<f64>,
}

/// The four controllers of the report on one set of episodes.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Table {
    /// Seed of these episodes (of the first generator's, for training).
    pub seed: u64,
    /// The scenario's own fuzzy controller (what Tune was pressed on).
    pub start: Terms,
    /// The tuned controller (the scenario's when nothing better was found).
    pub best: Terms,
    /// The sign law.
    pub sign: Terms,
    /// The saturation boundary layer.
    pub saturation: Terms,
}

/// A point of the safety–smoothness front.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct FrontPoint {
    /// Its evaluation number.
    pub evaluation: u64,
    /// Training collision rate.
    pub collision_rate: f64,
    /// Training mean ω total variation, rad/s.
    pub mean_omega_total_variation: f64,
    /// Training objective.
    pub objective: f64,
    /// The controller.
    pub fuzzy: Subject,
}

/// A contender of the selection round.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Finalist {
    /// Its evaluation number; `None` for the scenario's own controller,
    /// which takes part so that the tuned one must beat it on fresh fields
    /// too.
    pub evaluation: Option<u64>,
    /// Its terms on the training episodes.
    pub training: Terms,
    /// Its terms on the training and the selection episodes together, against
    /// `sign` on the same (what the final choice compares).
    pub pooled: Terms,
}

/// The tuned controller against another on the validation episodes,
/// episode by episode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Paired {
    /// Episodes in which the tuned controller collided and the other did not.
    pub worse: u64,
    /// Episodes in which the other collided and the tuned one did not.
    pub better: u64,
    /// Exact two-sided McNemar p-value of the difference (1 when there is
    /// none).
    pub p_value: f64,
    /// `"safer"`, `"less safe"` or `"not distinguishable"` (at p < 0.05).
    /// Its TypeScript type names the three words `paired` writes, which a
    /// `&str` does not say.
    #[cfg_attr(
        feature = "ts",
        ts(type = r#""safer" | "less safe" | "not distinguishable""#)
    )]
    pub verdict: &'static str,
}

/// How sure the validation is.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Confidence {
    /// Wilson 95 % interval `[low, high]` of each validation collision rate.
    pub collision_rate: Rows<[f64; 2]>,
    /// Normal 95 % interval of each validation mean ω total variation,
    /// rad/s (`None` below two episodes).
    pub mean_omega_total_variation: Rows<Option<[f64; 2]>>,
    /// The tuned controller against `sign`.
    pub best_vs_sign: Paired,
    /// The tuned controller against `saturation`.
    pub best_vs_saturation: Paired,
    /// What the two say, in words.
    pub summary: String,
}

/// One value per row of a [`Table`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Rows<T> {
    /// The scenario's controller.
    pub start: T,
    /// The tuned controller.
    pub best: T,
    /// `sign`.
    pub sign: T,
    /// `saturation`.
    pub saturation: T,
}

/// The tuner's report: what `fuzzynav tune` prints and `playground.tune`
/// resolves to.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Report {
    /// The base scenario's name.
    pub scenario: String,
    /// The options, with defaults filled in.
    pub options: TuneOptions,
    /// Candidates evaluated by the search (fewer than the budget if stopped).
    pub evaluations: u64,
    /// Whether the search was stopped before its budget was spent.
    pub stopped: bool,
    /// Whether the best beats the scenario's controller on the training
    /// objective.
    pub improved: bool,
    /// One sentence saying what the tune found.
    pub message: String,
    /// The training objective: its safety reference (sign on the training
    /// episodes), margin, bound and weight. The validation table uses the
    /// same settings with sign on the validation episodes as reference.
    pub objective: Objective,
    /// The four controllers on the training episodes.
    pub training: Table,
    /// The selection round, best first (empty without one).
    pub finalists: Vec<Finalist>,
    /// The four controllers on the validation episodes.
    pub validation: Table,
    /// Intervals and paired comparisons on the validation episodes.
    pub confidence: Confidence,
    /// The tuned controller (the scenario's, unchanged, when nothing was
    /// better).
    pub best: Subject,
    /// Best training objective after each evaluation (the convergence curve).
    pub convergence: Vec<f64>,
    /// The non-dominated candidates (training collision rate vs mean ω total
    /// variation), by ascending collision rate.
    pub front: Vec<FrontPoint>,
}

/// The exact two-sided McNemar test of `worse` against `better`, in words.
pub(crate) fn paired(p: Pairs) -> Paired {
    let p_value = stats::mcnemar_exact_p(p.worse, p.better);
    let verdict = if p_value >= 0.05 {
        "not distinguishable"
    } else if p.worse > p.better {
        "less safe"
    } else {
        "safer"
    };
    Paired {
        worse: p.worse,
        better: p.better,
        p_value,
        verdict,
    }
}

impl Tuner {
    /// The report, once the tuner is [`Phase::Done`].
    pub fn report(&self) -> Option<Report> {
        if self.phase != Phase::Done {
            return None;
        }
        let objective = self.objective?;
        let improved = self.improved();
        let current = self.current_training()?;
        let best = match (improved, self.best_index()) {
            (true, Some(k)) => self.candidates[k].training,
            _ => current,
        };
        let t = |w: &str| {
            let p = &self.references[w];
            objective.terms(&p.score, self.training_pairs(p))
        };
        let training = Table {
            seed: self.options.seed,
            start: current,
            best,
            sign: t("sign"),
            saturation: t("saturation"),
        };
        // The validation table is scored against sign on the validation
        // episodes (same margin and bound), so its excess says whether the
        // tuned controller stayed as safe as sign on fields it never saw.
        let vsign = &self.validation["sign"];
        let vobjective = Objective::new(
            &vsign.score,
            self.base.robot.omega_max,
            self.base.steps(),
            objective.margin,
            objective.z,
            self.options.tolerance,
        );
        let vpairs = |w: &str| Pairs::of(&self.validation[w].collided(), &vsign.collided());
        let v = |w: &str| vobjective.terms(&self.validation[w].score, vpairs(w));
        let validation = Table {
            seed: validation_seed(self.options.seed),
            start: v("start"),
            best: v("best"),
            sign: v("sign"),
            saturation: v("saturation"),
        };
        let confidence = self.confidence();
        let evaluations = self.candidates.len();
        let message = if improved {
            format!(
                "tuned: training objective {} -> {} ({evaluations} evaluations); on the validation seed {}",
                current.objective, best.objective, confidence.summary
            )
        } else {
            format!(
                "no candidate beat the scenario's controller on the training episodes ({evaluations} evaluations); it is kept unchanged"
            )
        };
        Some(Report {
            scenario: self.base.name.clone(),
            options: self.options.clone(),
            evaluations: evaluations as u64,
            stopped: self.stopped,
            improved,
            message,
            objective,
            training,
            finalists: self.finalists.clone(),
            validation,
            confidence,
            best: self.best_controller(),
            convergence: self.convergence.clone(),
            front: self.front(),
        })
    }

    /// Intervals and paired comparisons on the validation episodes.
    fn confidence(&self) -> Confidence {
        let v = |w: &str| &self.validation[w];
        let rate = |w: &str| {
            let s = &v(w).score;
            stats::wilson95(s.collisions, s.episodes)
        };
        let tv = |w: &str| {
            let mut m = stats::MeanAcc::new();
            for o in &v(w).outcomes {
                m.push(o.omega_total_variation);
            }
            m.ci95()
        };
        let best = v("best").collided();
        let vs = |w: &str| paired(Pairs::of(&best, &v(w).collided()));
        let best_vs_sign = vs("sign");
        let best_vs_saturation = vs("saturation");
        let words = |p: &Paired, other: &str| {
            match p.verdict {
            "not distinguishable" => format!(
                "the tuned controller is not distinguishable from {other} in safety (collides alone in {}, {other} alone in {} episodes, p = {:.3})",
                p.worse, p.better, p.p_value
            ),
            "less safe" => format!(
                "the tuned controller collides more often than {other} (alone in {} episodes, {other} alone in {}, p = {:.3})",
                p.worse, p.better, p.p_value
            ),
            _ => format!(
                "the tuned controller collides less often than {other} (alone in {} episodes, {other} alone in {}, p = {:.3})",
                p.worse, p.better, p.p_value
            ),
        }
        };
        let summary = format!(
            "{}; {}",
            words(&best_vs_sign, "sign"),
            words(&best_vs_saturation, "saturation")
        );
        Confidence {
            collision_rate: Rows {
                start: rate("start"),
                best: rate("best"),
                sign: rate("sign"),
                saturation: rate("saturation"),
            },
            mean_omega_total_variation: Rows {
                start: tv("start"),
                best: tv("best"),
                sign: tv("sign"),
                saturation: tv("saturation"),
            },
            best_vs_sign,
            best_vs_saturation,
            summary,
        }
    }

    /// The non-dominated candidates: no other has a collision rate and a mean
    /// ω total variation both at most its own, one of them smaller. Equal
    /// points keep the earliest.
    fn front(&self) -> Vec<FrontPoint> {
        let pts: Vec<(f64, f64)> = self
            .candidates
            .iter()
            .map(|c| {
                (
                    c.training.score.collision_rate,
                    c.training.score.mean_omega_total_variation,
                )
            })
            .collect();
        let mut front: Vec<FrontPoint> = self
            .candidates
            .iter()
            .enumerate()
            .filter(|(k, _)| {
                let (a, b) = pts[*k];
                !pts.iter().enumerate().any(|(j, &(c, d))| {
                    (c <= a && d <= b && (c < a || d < b)) || (c == a && d == b && j < *k)
                })
            })
            .map(|(_, c)| FrontPoint {
                evaluation: c.evaluation,
                collision_rate: c.training.score.collision_rate,
                mean_omega_total_variation: c.training.score.mean_omega_total_variation,
                objective: c.training.objective,
                fuzzy: c.fuzzy.clone(),
            })
            .collect();
        front.sort_by(|a, b| {
            a.collision_rate
                .total_cmp(&b.collision_rate)
                .then(a.evaluation.cmp(&b.evaluation))
        });
        front
    }
}
