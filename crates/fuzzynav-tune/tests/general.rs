//! The tuner on a general controller (spec §16): its search space (every
//! term parameter and rule weight), the options it refuses, and a whole tune
//! that is the same however its episodes are split and writes back only the
//! tuned controller's `fll`.

use fuzzynav::general::GeneralLaw;
use fuzzynav::scenario::{preset, MAMDANI_PD_FLL};
use fuzzynav::{ControllerEntry, Signals};
use fuzzynav_tune::*;

fn options(budget: u64) -> TuneOptions {
    TuneOptions {
        seed: 5,
        episodes: 4,
        budget,
        start: Start::Current,
        finalists: 1,
        ..TuneOptions::default()
    }
}

/// ω of a controller on a grid of (e, ė).
fn curve(fll: &str) -> Vec<u64> {
    let mut law = GeneralLaw::compile(fll).unwrap();
    let mut out = Vec::new();
    for i in -8..=8 {
        for j in -4..=4 {
            let s = Signals {
                heading_error: i as f64 * 0.2,
                heading_error_rate: j as f64 * 0.5,
                ..Default::default()
            };
            out.push(law.command(&s).to_bits());
        }
    }
    out
}

#[test]
fn the_space_holds_every_term_parameter_and_rule_weight() {
    let space = GeneralSpace::new(MAMDANI_PD_FLL).unwrap();
    // e: ZShape 2 + three triangles 9 + SShape 2; de: 2 + 3 + 2; omega: five
    // triangles 15; eleven rules.
    assert_eq!(space.dim(), 13 + 7 + 15 + 11);
    assert_eq!(space.start(), MAMDANI_PD_FLL);
    // The origin is the same controller (written anew, so not the same text).
    let origin = space.decode(&vec![0.0; space.dim()]);
    assert_eq!(curve(&origin), curve(MAMDANI_PD_FLL));
    // Far points still decode to controllers that read back and run: the
    // triangles' vertices in order, weights within [0, 1].
    for k in [-6.0, -1.0, 0.7, 5.0] {
        let x: Vec<f64> = (0..space.dim())
            .map(|i| k * (((i * 7) % 5) as f64 - 2.0))
            .collect();
        let text = space.decode(&x);
        let e = fuzzynav_engine::fll::parse(&text).unwrap();
        for v in e
            .inputs
            .iter()
            .map(|v| &v.var)
            .chain(e.outputs.iter().map(|o| &o.var))
        {
            for t in &v.terms {
                if t.class() == "Triangle" {
                    let p = t.parameters();
                    assert!(p[0] <= p[1] && p[1] <= p[2], "{k}: {p:?}");
                }
            }
        }
        for r in &e.blocks[0].rules {
            assert!((0.0..=1.0).contains(&r.weight), "{k}: {}", r.weight);
        }
        assert!(GeneralLaw::compile(&text).is_ok());
    }
    // A move changes the controller.
    let mut x = vec![0.0; space.dim()];
    x[space.dim() - 1] = -1.0;
    assert_ne!(curve(&space.decode(&x)), curve(MAMDANI_PD_FLL));
}

#[test]
fn options_that_belong_to_the_paper_controller_are_refused_by_name() {
    let base = preset("mamdani").unwrap();
    let err = |o: TuneOptions, i: usize| Tuner::for_general(base.clone(), i, o).err().unwrap();
    let e = err(
        TuneOptions {
            start: Start::Saturation,
            ..options(2)
        },
        3,
    );
    assert_eq!(e.path, "start");
    let e = err(
        TuneOptions {
            params: ParamKind::Consequents,
            ..options(2)
        },
        3,
    );
    assert_eq!(
        (e.path.as_str(), e.message.contains("consequents")),
        ("params", true)
    );
    let e = err(
        TuneOptions {
            symmetric: Some(true),
            ..options(2)
        },
        3,
    );
    assert_eq!(e.path, "symmetric");
    let e = err(options(2), 1);
    assert_eq!(e.path, "controller");
}

fn run_general(split: bool) -> (Report, fuzzynav::Scenario) {
    let mut t = Tuner::for_general(preset("mamdani").unwrap(), 3, options(5)).unwrap();
    loop {
        let jobs = t.ask();
        if jobs.is_empty() {
            break;
        }
        for job in jobs.iter().rev() {
            let n = job.config.episodes;
            let o = if split {
                let mut o = evaluate(job, n / 2, n).unwrap();
                o.extend(evaluate(job, 0, n / 2).unwrap());
                o
            } else {
                evaluate(job, 0, n).unwrap()
            };
            t.tell(job.id, &o).unwrap();
        }
    }
    (t.report().unwrap(), t.tuned_scenario().unwrap())
}

#[test]
fn a_general_tune_is_the_same_however_split_and_changes_only_its_controller() {
    let (a, sa) = run_general(false);
    let (b, sb) = run_general(true);
    assert_eq!(a, b);
    assert_eq!(sa, sb);
    assert_eq!(a.evaluations, 5);
    assert_eq!(a.options.start, Start::Current);
    let best = a
        .best
        .fll()
        .expect("a general controller's best is FLL text");
    // Candidates run under the controller's own name, with the candidate's text.
    let mut base = preset("mamdani").unwrap();
    let ControllerEntry::Named(n) = &mut base.controllers[3] else {
        unreachable!()
    };
    n.fll = Some(best.to_string());
    assert_eq!(base, sa, "only the tuned controller's fll changes");
    sa.validate().unwrap();
    // The report serializes the best as the FLL text itself.
    let json = serde_json::to_value(&a).unwrap();
    assert_eq!(json["best"].as_str(), Some(best));
    assert!(json["front"][0]["fuzzy"].is_string());
}
