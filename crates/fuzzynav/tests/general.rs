//! Spec §16 on the robot: controllers written as FLL, run by the general
//! engine on the signals the world computes (only with the `engine`
//! feature, which the workspace's tests turn on through the command line).
#![cfg(feature = "engine")]

use fuzzynav::general::GeneralLaw;
use fuzzynav::recording::next_row;
use fuzzynav::scenario::{preset, MAMDANI_PD_FLL};
use fuzzynav::{ControllerEntry, ControllerKind, NamedController, Scenario, World};

fn with_fll(base: &str, fll: &str) -> Scenario {
    let mut s = preset(base).unwrap();
    s.version = 3;
    s.controllers.push(ControllerEntry::Named(NamedController {
        name: "general".into(),
        kind: ControllerKind::Fuzzy,
        fuzzy: None,
        boundary: None,
        fll: Some(fll.to_string()),
    }));
    s
}

fn refusal(s: Scenario) -> String {
    // The validator, as every way in reaches it (JSON in, one line out).
    let json = serde_json::to_string(&s).unwrap();
    Scenario::from_json(&json).unwrap_err().to_string()
}

#[test]
fn the_world_steers_by_the_engine_on_the_signals_it_computed() {
    for name in ["paper-static", "paper-dynamic"] {
        let s = with_fll(name, MAMDANI_PD_FLL);
        let mut w = World::new(s.clone()).unwrap();
        let mut law = GeneralLaw::compile(MAMDANI_PD_FLL).unwrap();
        let mut checked = 0;
        loop {
            let peeked = next_row(&w, 3);
            if !w.step() {
                break;
            }
            let r = &w.robots()[3];
            let Some(last) = r.last.filter(|l| l.t == w.time() - s.dt) else {
                continue;
            };
            // The engine on the robot's own signals, and the clamp at ±ω_max.
            let want = law.command(&r.signals).clamp(-0.3, 0.3);
            assert_eq!(last.omega.to_bits(), want.to_bits(), "{name} t={}", last.t);
            // The row the page shows before the step is the row it took.
            let row = peeked.expect("a running robot has a next row");
            assert_eq!(
                row.omega.to_bits(),
                last.omega.to_bits(),
                "{name} t={}",
                last.t
            );
            checked += 1;
        }
        assert!(checked > 300, "{name}: {checked} steps");
        let m = &w.metrics()[3];
        assert!(m.reached && !m.collided, "{name}: {m:?}");
    }
}

#[test]
fn the_mamdani_preset_reaches_the_goal_on_both_paper_scenes() {
    let s = preset("mamdani").unwrap();
    assert_eq!(s.controllers.len(), 4);
    assert_eq!(s.controllers[3].own_fll(), Some(MAMDANI_PD_FLL));
    let mut dynamic = preset("paper-dynamic").unwrap();
    dynamic.version = 3;
    dynamic.controllers = s.controllers.clone();
    for scene in [s, dynamic] {
        let name = scene.name.clone();
        let m = World::new(scene).unwrap().run();
        assert!(m[3].reached && !m[3].collided, "{name}: {:?}", m[3]);
        // Smoother than sign's chattering by an order of magnitude.
        assert!(
            m[3].omega_total_variation * 4.0 < m[1].omega_total_variation,
            "{name}"
        );
    }
}

#[test]
fn a_nan_output_steers_straight() {
    // No rule fires for e > 0 and the output has no default: fuzzylite
    // gives NaN, the robot holds ω = 0 rather than turning at NaN rad/s.
    let fll = "Engine: half\nInputVariable: e\n  range: -2 2\n  term: N Ramp 0 -1\nOutputVariable: omega\n  range: -1 1\n  aggregation: Maximum\n  defuzzifier: Centroid 100\n  default: nan\n  term: L Triangle -1 -0.5 0\nRuleBlock:\n  implication: Minimum\n  activation: General\n  rule: if e is N then omega is L\n";
    let mut law = GeneralLaw::compile(fll).unwrap();
    let s = fuzzynav::Signals {
        heading_error: 0.5,
        ..Default::default()
    };
    assert!(law.command(&s).is_nan());
    let mut c = fuzzynav::Controller::General(Box::new(law));
    assert_eq!(c.command(&s, 0.3), 0.0);
    assert_eq!(c.omega(0.5, 0.3), 0.0);
}

#[test]
fn inputs_bind_by_name_or_the_document_is_refused_naming_the_input() {
    let bad = MAMDANI_PD_FLL
        .replace("InputVariable: de", "InputVariable: speed")
        .replace(" de is ", " speed is ");
    assert_eq!(
        refusal(with_fll("paper-static", &bad)),
        "controllers[3].fll has input speed, which is bound to no signal: name it e, de, d or g (or heading_error, heading_error_rate, obstacle_distance, goal_distance)"
    );
    let long = MAMDANI_PD_FLL
        .replace("InputVariable: de", "InputVariable: heading_error_rate")
        .replace(" de is ", " heading_error_rate is ");
    assert!(
        Scenario::from_json(&serde_json::to_string(&with_fll("paper-static", &long)).unwrap())
            .is_ok()
    );
    // A file of one output steers by it whatever its name; of several, by
    // the one named omega (or w), else it is refused.
    let turn = MAMDANI_PD_FLL
        .replace("OutputVariable: omega", "OutputVariable: turn")
        .replace(" omega is ", " turn is ");
    let brake = "OutputVariable: brake\n  range: 0 1\n  defuzzifier: Centroid 100\n  term: on Triangle 0 1 1\n";
    assert!(GeneralLaw::compile(&turn).is_ok());
    assert!(GeneralLaw::compile(&format!("{MAMDANI_PD_FLL}{brake}")).is_ok());
    assert_eq!(
        refusal(with_fll("paper-static", &format!("{turn}{brake}"))),
        "controllers[3].fll has 2 outputs (turn, brake): name the one that steers omega or w"
    );
}

#[test]
fn an_unreadable_file_is_refused_with_its_line() {
    let bad = MAMDANI_PD_FLL.replace("term: Z Triangle -0.35 0 0.35", "term: Z Function x*2");
    let m = refusal(with_fll("paper-static", &bad));
    assert!(
        m.starts_with(
            "controllers[3].fll cannot be read at line 14: term Z: the term type Function"
        ),
        "{m}"
    );
}

#[test]
fn fll_is_only_for_a_fuzzy_controller_without_its_own_sets() {
    let mut s = with_fll("paper-static", MAMDANI_PD_FLL);
    let ControllerEntry::Named(n) = &mut s.controllers[3] else {
        unreachable!()
    };
    n.kind = ControllerKind::Sign;
    assert_eq!(
        refusal(s.clone()),
        "controllers[3].fll is only for kind \"fuzzy\", this controller's kind is \"sign\""
    );
    let ControllerEntry::Named(n) = &mut s.controllers[3] else {
        unreachable!()
    };
    n.kind = ControllerKind::Fuzzy;
    n.fuzzy = Some(Default::default());
    assert_eq!(
        refusal(s),
        "controllers[3].fll cannot stand beside controllers[3].fuzzy: a controller is one or the other"
    );
}
