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

/// A score and its pairs against sign, as the tuner computes them.
fn terms(o: &Objective, collisions: u64, timeouts: u64, tv: f64, worse: u64, better: u64) -> Terms {
    o.terms(&score(collisions, timeouts, tv), Pairs { worse, better })
}

#[test]
fn safety_first_whatever_the_smoothness() {
    let sign = score(10, 1, 250.0);
    // z = 0: the point estimate, exactly the old count-based objective.
    let o = Objective::new(&sign, 0.3, 3000, 0, 0.0, 0.0);
    use std::cmp::Ordering::*;
    // One more collision than sign loses to any smoothness at sign's safety.
    assert_eq!(
        o.compare(
            &terms(&o, 11, 1, 0.0, 1, 0),
            &terms(&o, 10, 1, 1700.0, 0, 0)
        ),
        Greater
    );
    // One more timeout than sign, likewise.
    assert_eq!(
        o.compare(&terms(&o, 10, 2, 1.0, 0, 0), &terms(&o, 10, 1, 900.0, 0, 0)),
        Greater
    );
    // Safer than sign earns nothing more than as safe as sign: smoothness decides.
    assert_eq!(
        o.compare(&terms(&o, 2, 0, 30.0, 0, 8), &terms(&o, 10, 1, 20.0, 0, 0)),
        Greater
    );
    // The scalar orders exactly as the pair (its penalty exceeds any mean TV).
    let pairs = [
        (terms(&o, 11, 1, 0.0, 1, 0), terms(&o, 10, 1, 1800.0, 0, 0)),
        (terms(&o, 10, 1, 20.0, 0, 0), terms(&o, 10, 1, 30.0, 0, 0)),
        (terms(&o, 30, 5, 5.0, 20, 0), terms(&o, 12, 1, 1799.0, 2, 0)),
    ];
    for (a, b) in pairs {
        assert_eq!(
            a.objective.total_cmp(&b.objective),
            o.compare(&a, &b),
            "{a:?} vs {b:?}"
        );
    }
    assert_eq!(
        o.excess(
            &score(12, 0, 1.0),
            Pairs {
                worse: 3,
                better: 1
            }
        ),
        2.0
    );
    assert_eq!(o.terms(&sign, Pairs::default()).objective, 250.0);
    // With a margin, as safe as sign is not yet safe enough, and more
    // collisions still mean more excess.
    let m = Objective::new(&sign, 0.3, 3000, 2, 0.0, 0.0);
    assert_eq!(m.excess(&score(10, 1, 1.0), Pairs::default()), 2.0);
    assert_eq!(
        m.excess(
            &score(8, 1, 1.0),
            Pairs {
                worse: 0,
                better: 2
            }
        ),
        0.0
    );
}

/// The upper confidence bound: the same collision count as sign is not safe
/// when the candidate collides in other fields than sign (many discordant
/// pairs), and a candidate worse than sign on the paired episodes always
/// has excess, however smooth it is.
#[test]
fn the_bound_charges_for_discordant_episodes() {
    let sign = score(20, 0, 250.0);
    let o = Objective::new(&sign, 0.3, 3000, 0, 1.0, 0.0);
    // As often as sign, in the very same fields: no doubt, no excess.
    assert_eq!(
        o.excess(
            &score(20, 0, 50.0),
            Pairs {
                worse: 0,
                better: 0
            }
        ),
        0.0
    );
    // As often as sign, but 8 fields each way: √16 = 4 episodes of doubt.
    assert_eq!(
        o.excess(
            &score(20, 0, 50.0),
            Pairs {
                worse: 8,
                better: 8
            }
        ),
        4.0
    );
    // Safer by 6 with 4 + 10 discordant: 4 − 10 + √14 < 0, safe.
    assert_eq!(
        o.excess(
            &score(14, 0, 50.0),
            Pairs {
                worse: 4,
                better: 10
            }
        ),
        0.0
    );
    // The excess grows with every extra field the candidate alone collides in.
    let mut last = -1.0;
    for worse in 0..30 {
        let e = o.excess(&score(20 + worse, 0, 1.0), Pairs { worse, better: 0 });
        assert!(e > last, "{worse}: {e}");
        last = e;
    }
    // A candidate worse than sign on the paired episodes (more fields where
    // it alone collides than where sign alone does) never beats one that
    // collides exactly where sign does, whatever its smoothness.
    let same = terms(&o, 20, 0, 249.0, 0, 0);
    for worse in 1..20 {
        for better in 0..worse {
            let t = terms(&o, 20 + worse - better, 0, 0.0, worse, better);
            assert_eq!(
                o.compare(&t, &same),
                std::cmp::Ordering::Greater,
                "{worse}/{better}"
            );
            assert!(t.objective > same.objective);
        }
    }
}

fn options(budget: u64) -> TuneOptions {
    TuneOptions {
        seed: 3,
        episodes: 10,
        budget,
        finalists: 2,
        ..TuneOptions::default()
    }
}

#[test]
fn a_job_scores_the_same_however_its_episodes_are_split() {
    let mut t = Tuner::new(preset("paper-static").unwrap(), options(5)).unwrap();
    for job in t.ask() {
        assert_eq!(job.config.episodes, 5, "10 episodes, two generators");
        let whole = evaluate(&job, 0, 5).unwrap();
        let mut parts = evaluate(&job, 4, 5).unwrap();
        parts.extend(evaluate(&job, 0, 2).unwrap());
        parts.extend(evaluate(&job, 2, 4).unwrap());
        assert_eq!(parts.len(), 5);
        let a = Score::from_outcomes(&whole, 5).unwrap();
        let b = Score::from_outcomes(&parts, 5).unwrap();
        assert_eq!(
            a.mean_omega_total_variation.to_bits(),
            b.mean_omega_total_variation.to_bits()
        );
        assert_eq!(a, b);
        // Missing or doubled episodes are refused, not averaged.
        assert!(Score::from_outcomes(&whole[1..], 5).is_err());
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
    let (r, s) = run(
        base.clone(),
        TuneOptions {
            start: Start::Current,
            ..options(1)
        },
    )
    .unwrap();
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
            symmetric: Some(true),
            start: Start::Current,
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

/// The mixed fields: every evaluation is one job per generator, on seeds of
/// its own, splitting the episodes; the pooled score is the two parts'.
#[test]
fn mixed_fields_train_on_two_generators_and_pool_them() {
    let mut t = Tuner::new(
        preset("paper-static").unwrap(),
        TuneOptions {
            episodes: 7,
            ..options(3)
        },
    )
    .unwrap();
    let jobs = t.ask();
    assert_eq!(
        jobs.len(),
        6,
        "sign, saturation and the scenario's own, two parts each"
    );
    let wide = wide_ranges();
    for pair in jobs.chunks(2) {
        assert_eq!(pair[0].config.seed, 3);
        assert_eq!(pair[1].config.seed, 3 + GENERATOR_SEED_STEP);
        assert_eq!((pair[0].config.episodes, pair[1].config.episodes), (4, 3));
        assert_eq!(
            pair[0].config.radius,
            fuzzynav::batch::BatchConfig::default().radius
        );
        assert_eq!(pair[1].config.radius, wide.radius);
        assert_eq!(pair[1].config.speed, wide.speed);
    }
    let mut all = Vec::new();
    for job in &jobs {
        let o = evaluate(job, 0, job.config.episodes).unwrap();
        if job.role == "sign" {
            all.push(o.clone());
        }
        t.tell(job.id, &o).unwrap();
    }
    // Run to the end and look at the training sign row.
    loop {
        let jobs = t.ask();
        if jobs.is_empty() {
            break;
        }
        for job in jobs {
            let o = evaluate(&job, 0, job.config.episodes).unwrap();
            t.tell(job.id, &o).unwrap();
        }
    }
    let r = t.report().unwrap();
    let mut pooled = all[0].clone();
    pooled.extend(all[1].iter().map(|o| Outcome {
        index: o.index + 4,
        ..*o
    }));
    assert_eq!(
        r.training.sign.score,
        Score::from_outcomes(&pooled, 7).unwrap()
    );
    assert_eq!(r.training.sign.score.episodes, 7);
    assert_eq!(
        r.validation.sign.score.episodes, 7,
        "validation: the batch generator only"
    );
    // Batch fields: one job each.
    let mut b = Tuner::new(
        preset("paper-static").unwrap(),
        TuneOptions {
            fields: Fields::Batch,
            ..options(3)
        },
    )
    .unwrap();
    assert_eq!(b.ask().len(), 3);
}

/// Answers a tuner's jobs with made-up outcomes: `collides(job, i)` and
/// `tv(job)` decide each episode. The tuner does not know how outcomes were
/// made, so this tests its choices exactly.
fn drive(mut t: Tuner, collides: impl Fn(&Job, u64) -> bool, tv: impl Fn(&Job) -> f64) -> Report {
    loop {
        let jobs = t.ask();
        if jobs.is_empty() {
            break;
        }
        for job in jobs {
            let o: Vec<Outcome> = (0..job.config.episodes)
                .map(|i| Outcome {
                    index: i,
                    reached: true,
                    collided: collides(&job, i),
                    omega_total_variation: tv(&job),
                    path_length: 14.0,
                })
                .collect();
            t.tell(job.id, &o).unwrap();
        }
    }
    t.report().unwrap()
}

/// A deterministic coin per controller.
fn coin(job: &Job) -> bool {
    let f = &job.scenario.fuzzy;
    let bits: u64 = f
        .consequents
        .iter()
        .chain(f.sets.iter().map(|s| &s.membership).map(|_| &0.0))
        .map(|v| v.to_bits())
        .fold(0, |a, b| a.wrapping_mul(31).wrapping_add(b));
    let w: u64 = f
        .sets
        .iter()
        .map(|s| s.membership.center().to_bits() ^ s.membership.half_width().to_bits())
        .fold(bits, |a, b| a.wrapping_mul(131).wrapping_add(b));
    (w >> 17) & 1 == 1
}

/// Sign collides in every tenth episode.
fn sign_collides(i: u64) -> bool {
    i % 10 == 0
}

/// Candidates that collide in one field more than sign on the paired
/// episodes are never chosen, however smooth: half the candidates here are
/// such (and 50 times smoother), the other half collide exactly where sign
/// does.
#[test]
fn a_candidate_worse_than_sign_on_paired_episodes_never_wins() {
    for z in [0.0, 1.0, 2.0] {
        let t = Tuner::new(
            preset("paper-static").unwrap(),
            TuneOptions {
                episodes: 40,
                z,
                ..options(20)
            },
        )
        .unwrap();
        let r = drive(
            t,
            |job, i| match job.controller() {
                fuzzynav::ControllerKind::Fuzzy if coin(job) => sign_collides(i) || i == 7,
                _ => sign_collides(i),
            },
            |job| match job.controller() {
                fuzzynav::ControllerKind::Sign => 250.0,
                _ if coin(job) => 1.0,
                _ => 50.0,
            },
        );
        assert_eq!(r.training.best.worse, 0, "z {z}: {:?}", r.training.best);
        assert_eq!(r.validation.best.worse, 0, "z {z}");
        assert_eq!(r.training.best.excess, 0.0);
        // Some smoother, worse candidate was on offer.
        let worse: Vec<_> = r
            .front
            .iter()
            .filter(|p| p.mean_omega_total_variation == 1.0)
            .collect();
        assert!(
            !worse.is_empty(),
            "z {z}: the test offered no worse candidate"
        );
    }
}

/// The tolerance: a share of sign's collisions a candidate may exceed them
/// by (on the upper bound) and still be safe, so smoothness can buy a
/// little safety; beyond it, the excess counts as before.
#[test]
fn the_tolerance_allows_a_share_of_signs_collisions() {
    let sign = score(40, 0, 250.0);
    let strict = Objective::new(&sign, 0.3, 3000, 0, 1.0, 0.0);
    let tolerant = Objective::new(&sign, 0.3, 3000, 0, 1.0, 0.05);
    assert_eq!(tolerant.allowance, 2.0);
    // 1 more than sign, 1 + 0 discordant: bound 1 + 1 = 2.
    let p = Pairs {
        worse: 1,
        better: 0,
    };
    assert_eq!(strict.excess(&score(41, 0, 9.0), p), 2.0);
    assert_eq!(tolerant.excess(&score(41, 0, 9.0), p), 0.0);
    // So the smoother of two candidates within the allowance wins…
    let rough = tolerant.terms(&score(40, 0, 60.0), Pairs::default());
    let smooth = tolerant.terms(&score(41, 0, 50.0), p);
    assert_eq!(tolerant.compare(&smooth, &rough), std::cmp::Ordering::Less);
    assert_eq!(
        strict.compare(
            &strict.terms(&score(41, 0, 50.0), p),
            &strict.terms(&score(40, 0, 60.0), Pairs::default())
        ),
        std::cmp::Ordering::Greater
    );
    // …and beyond it, more collisions are more excess, whatever the smoothness.
    let q = Pairs {
        worse: 6,
        better: 0,
    };
    assert!(tolerant.excess(&score(46, 0, 1.0), q) > 0.0);
    assert_eq!(
        tolerant.compare(&tolerant.terms(&score(46, 0, 1.0), q), &rough),
        std::cmp::Ordering::Greater
    );
}

/// The selection round: a candidate that is lucky on the training episodes
/// (as safe as sign there, and smoother than the rest) but collides often on
/// fresh ones is not chosen; without the round it is.
#[test]
fn the_selection_round_drops_candidates_lucky_on_the_training_fields() {
    let seed = 3;
    let base = preset("paper-static").unwrap();
    // The search's start is honest, so there is something to fall back on.
    let origin = fit::fit_saturation(&base.fuzzy, base.robot.omega_max, base.saturation.boundary);
    let lucky = move |job: &Job| coin(job) && job.scenario.fuzzy != origin;
    let lucky_collides = move |job: &Job, i: u64| {
        let fresh = job.config.seed >= seed + SELECTION_OFFSET;
        if fresh {
            i % 3 == 0
        } else {
            sign_collides(i)
        }
    };
    let run_with = |finalists: u64| {
        let t = Tuner::new(
            preset("paper-static").unwrap(),
            TuneOptions {
                episodes: 60,
                finalists,
                ..options(20)
            },
        )
        .unwrap();
        drive(
            t,
            |job, i| match job.controller() {
                fuzzynav::ControllerKind::Fuzzy if lucky(job) => lucky_collides(job, i),
                _ => sign_collides(i),
            },
            |job| match job.controller() {
                fuzzynav::ControllerKind::Sign => 250.0,
                _ if lucky(job) => 10.0,
                _ => 50.0 + job.scenario.fuzzy.consequents[5],
            },
        )
    };
    let without = run_with(0);
    assert!(without.finalists.is_empty());
    assert_eq!(
        without.validation.best.score.mean_omega_total_variation, 10.0,
        "the lucky one wins on training alone"
    );
    let with = run_with(4);
    assert!(with.finalists.len() >= 2, "{:?}", with.finalists);
    assert!(
        with.finalists.len() <= 6,
        "four, the start and the scenario's own"
    );
    assert!(with.finalists.iter().any(|f| f.evaluation.is_none()));
    assert!(with
        .finalists
        .iter()
        .any(|f| f.training.score.mean_omega_total_variation == 10.0));
    assert_ne!(
        with.validation.best.score.mean_omega_total_variation, 10.0,
        "the lucky one is dropped"
    );
    assert_eq!(with.validation.best.worse, 0);
    // The finalists are ordered by their pooled objective, the chosen first.
    for w in with.finalists.windows(2) {
        assert!(w[0].pooled.objective <= w[1].pooled.objective);
    }
    assert_eq!(with.finalists[0].training, with.training.best);
    assert_eq!(with.finalists[0].pooled.score.episodes, 120);
}

/// The report says how sure the validation is: Wilson intervals that hold
/// each rate, the paired comparisons and words for them.
#[test]
fn the_report_gives_intervals_and_paired_verdicts() {
    let t = Tuner::new(
        preset("paper-static").unwrap(),
        TuneOptions {
            episodes: 100,
            ..options(4)
        },
    )
    .unwrap();
    // The tuned controller collides in 1 of 5 episodes, sign in 1 of 10,
    // saturation exactly where the tuned one does.
    let r = drive(
        t,
        |job, i| match job.controller() {
            fuzzynav::ControllerKind::Sign => sign_collides(i),
            _ => i % 5 == 1,
        },
        |_| 40.0,
    );
    let c = &r.confidence;
    for (rate, iv) in [
        (
            r.validation.sign.score.collision_rate,
            c.collision_rate.sign,
        ),
        (
            r.validation.best.score.collision_rate,
            c.collision_rate.best,
        ),
    ] {
        assert!(iv[0] < rate && rate < iv[1], "{iv:?} {rate}");
    }
    assert_eq!((c.best_vs_sign.worse, c.best_vs_sign.better), (20, 10));
    assert!(c.best_vs_sign.p_value > 0.05);
    assert_eq!(c.best_vs_sign.verdict, "not distinguishable");
    assert_eq!(
        (c.best_vs_saturation.worse, c.best_vs_saturation.better),
        (0, 0)
    );
    assert_eq!(c.best_vs_saturation.p_value, 1.0);
    assert!(
        c.summary.contains("not distinguishable from sign"),
        "{}",
        c.summary
    );
    assert_eq!(c.mean_omega_total_variation.best, Some([40.0, 40.0]));
}
