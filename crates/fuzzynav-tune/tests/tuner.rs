//! The tuner's contract: the objective's order, determinism under any split
//! of the episodes, budget and stop, and the report.

use fuzzynav::scenario::preset;
use fuzzynav_tune::*;

fn score(collisions: u64, timeouts: u64, tv: f64) -> Score {
    Score {
        episodes: 100,
        collisions,
        timeouts,
        collision_rate: collisions as f64 / 100.0,
        mean_omega_total_variation: tv,
        mean_path_length: Some(14.0),
    }
}

#[test]
fn safety_first_whatever_the_smoothness() {
    let sign = score(10, 1, 250.0);
    let o = Objective::new(&sign, 0.3, 3000, 0);
    use std::cmp::Ordering::*;
    // One more collision than sign loses to any smoothness at sign's safety.
    assert_eq!(
        o.compare(&score(11, 1, 0.0), &score(10, 1, 1700.0)),
        Greater
    );
    // One more timeout than sign, likewise.
    assert_eq!(o.compare(&score(10, 2, 1.0), &score(10, 1, 900.0)), Greater);
    // Safer than sign earns nothing more than as safe as sign: smoothness decides.
    assert_eq!(o.compare(&score(2, 0, 30.0), &score(10, 1, 20.0)), Greater);
    assert_eq!(o.compare(&score(10, 1, 20.0), &score(10, 1, 30.0)), Less);
    // The scalar orders exactly as the pair (its penalty exceeds any mean TV).
    let pairs = [
        (score(11, 1, 0.0), score(10, 1, 1800.0)),
        (score(10, 1, 20.0), score(10, 1, 30.0)),
        (score(30, 5, 5.0), score(12, 1, 1799.0)),
    ];
    for (a, b) in pairs {
        let by_value = o.terms(&a).objective.total_cmp(&o.terms(&b).objective);
        assert_eq!(by_value, o.compare(&a, &b), "{a:?} vs {b:?}");
    }
    assert_eq!(o.excess(&score(12, 0, 1.0)), 2);
    assert_eq!(o.terms(&sign).objective, 250.0);
    // With a margin, as safe as sign is not yet safe enough, and more
    // collisions still mean more excess.
    let m = Objective::new(&sign, 0.3, 3000, 2);
    assert_eq!(m.excess(&score(10, 1, 1.0)), 2);
    assert_eq!(m.excess(&score(8, 1, 1.0)), 0);
    assert_eq!(
        m.compare(&score(11, 1, 0.0), &score(10, 1, 1700.0)),
        Greater
    );
    assert_eq!(m.compare(&score(8, 1, 300.0), &score(9, 1, 10.0)), Less);
}

fn options(budget: u64) -> TuneOptions {
    TuneOptions {
        seed: 3,
        episodes: 10,
        budget,
        ..TuneOptions::default()
    }
}

#[test]
fn a_job_scores_the_same_however_its_episodes_are_split() {
    let mut t = Tuner::new(preset("paper-static").unwrap(), options(5)).unwrap();
    for job in t.ask() {
        let whole = evaluate(&job, 0, 10).unwrap();
        let mut parts = evaluate(&job, 7, 10).unwrap();
        parts.extend(evaluate(&job, 0, 3).unwrap());
        parts.extend(evaluate(&job, 3, 7).unwrap());
        assert_eq!(parts.len(), 10);
        let a = Score::from_outcomes(&whole, 10).unwrap();
        let b = Score::from_outcomes(&parts, 10).unwrap();
        assert_eq!(
            a.mean_omega_total_variation.to_bits(),
            b.mean_omega_total_variation.to_bits()
        );
        assert_eq!(a, b);
        // Missing or doubled episodes are refused, not averaged.
        assert!(Score::from_outcomes(&whole[1..], 10).is_err());
        let mut doubled = whole.clone();
        doubled[3] = doubled[4];
        assert!(Score::from_outcomes(&doubled, 10).is_err());
        assert!(
            t.tell(job.id, &whole[2..]).is_err(),
            "a short answer is refused"
        );
        t.tell(job.id, &parts).unwrap();
    }
    assert_eq!(t.phase(), Phase::Search);
}

/// What the page's workers do: each round's jobs evaluated last first, each
/// job's episodes in three ranges, the last range first, and then told in
/// the order asked (as web/js/tune/driver.js and the CLI tell them: the
/// report's convergence follows the order jobs are told in).
fn run_split(base: fuzzynav::Scenario, options: TuneOptions) -> (Report, fuzzynav::Scenario) {
    let mut t = Tuner::new(base, options).unwrap();
    loop {
        let jobs = t.ask();
        if jobs.is_empty() {
            break;
        }
        let mut outcomes: Vec<Vec<Outcome>> = jobs
            .iter()
            .rev()
            .map(|job| {
                let n = job.config.episodes;
                let (third, two_thirds) = (n / 3, 2 * n / 3);
                let mut o = evaluate(job, two_thirds, n).unwrap();
                o.extend(evaluate(job, 0, third).unwrap());
                o.extend(evaluate(job, third, two_thirds).unwrap());
                o
            })
            .collect();
        outcomes.reverse();
        for (job, o) in jobs.iter().zip(&outcomes) {
            t.tell(job.id, o).unwrap();
        }
    }
    (t.report().unwrap(), t.tuned_scenario().unwrap())
}

#[test]
fn the_whole_tune_is_the_same_however_it_is_split_and_within_its_budget() {
    let (a, sa) = run(preset("paper-static").unwrap(), options(12)).unwrap();
    let (b, sb) = run_split(preset("paper-static").unwrap(), options(12));
    assert_eq!(a, b);
    assert_eq!(sa, sb);
    assert_eq!(a.evaluations, 12);
    assert_eq!(a.convergence.len(), 12);
    assert!(a.convergence.windows(2).all(|w| w[1] <= w[0]));
    assert_eq!(a.validation.seed, 1_000_003);
    assert_eq!(a.training.seed, 3);
    // Only fuzzy changes in the tuned scenario.
    let mut base = preset("paper-static").unwrap();
    base.fuzzy = sa.fuzzy.clone();
    assert_eq!(base, sa);
    assert_eq!(sa.fuzzy, a.best);
    sa.validate().unwrap();
    // The front is non-dominated and sorted.
    for w in a.front.windows(2) {
        assert!(w[0].collision_rate <= w[1].collision_rate);
        assert!(w[0].mean_omega_total_variation > w[1].mean_omega_total_variation);
    }
}

#[test]
fn a_budget_of_one_keeps_the_start_and_says_so() {
    let base = preset("paper-static").unwrap();
    let (r, s) = run(base.clone(), options(1)).unwrap();
    assert!(!r.improved);
    assert!(r.message.contains("kept unchanged"), "{}", r.message);
    assert_eq!(s, base);
    assert_eq!(r.training.best, r.training.start);
    assert_eq!(r.validation.best, r.validation.start);
}

#[test]
fn stop_validates_the_best_so_far() {
    let mut t = Tuner::new(preset("paper-static").unwrap(), options(50)).unwrap();
    let mut rounds = 0;
    loop {
        let jobs = t.ask();
        if jobs.is_empty() {
            break;
        }
        for job in jobs {
            let o = evaluate(&job, 0, job.config.episodes).unwrap();
            t.tell(job.id, &o).unwrap();
        }
        rounds += 1;
        if rounds == 3 {
            t.stop();
        }
    }
    let r = t.report().unwrap();
    assert!(r.stopped);
    assert!(r.evaluations < 50);
    assert_eq!(t.phase(), Phase::Done);
}

#[test]
fn bad_options_name_the_field() {
    let base = preset("paper-static").unwrap();
    let err = |o: TuneOptions| Tuner::new(base.clone(), o).err().unwrap().to_string();
    assert_eq!(
        err(TuneOptions {
            episodes: 0,
            ..options(5)
        }),
        "episodes must be between 1 and 10000, got 0"
    );
    assert_eq!(
        err(TuneOptions {
            budget: 10_001,
            ..options(5)
        }),
        "budget must be between 1 and 10000, got 10001"
    );
    let mut lopsided = base.clone();
    lopsided.fuzzy.consequents[6] = 0.25;
    let e = Tuner::new(
        lopsided,
        TuneOptions {
            symmetric: true,
            ..options(5)
        },
    )
    .err()
    .unwrap();
    assert_eq!(e.path, "symmetric");
}

#[test]
fn every_candidate_passes_the_scenario_validator() {
    let base = preset("paper-static").unwrap();
    for params in ParamKind::ALL {
        let mut t = Tuner::new(
            base.clone(),
            TuneOptions {
                params,
                episodes: 3,
                ..options(25)
            },
        )
        .unwrap();
        loop {
            let jobs = t.ask();
            if jobs.is_empty() {
                break;
            }
            for job in jobs {
                job.scenario.validate().unwrap();
                let f = &job.scenario.fuzzy;
                assert!(
                    f.sets
                        .windows(2)
                        .all(|w| w[0].membership.center() <= w[1].membership.center()),
                    "{params:?}"
                );
                assert!(f
                    .consequents
                    .iter()
                    .all(|y| y.abs() <= base.robot.omega_max));
                let o = evaluate(&job, 0, job.config.episodes).unwrap();
                t.tell(job.id, &o).unwrap();
            }
        }
    }
}
