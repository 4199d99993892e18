//! The generic key-motion matcher (eqs. 6-9) on a probe defined entirely in YAML.

use haul_behaviors::spo::KeyMotionMatcher;
use haul_behaviors::strategy::{Params, Strategy, StrategySet};

/// Two strategies proved by one new probe `nudge`: `shove` when the object moves forward
/// without turning, `spin` when it turns about z. Priority: shove first.
fn set() -> StrategySet {
    let shove = "name: shove
priority: 1
key_motion:
  probe: nudge
  verdict: moved
  rate: { v: [\">$vmin\", \"*\", 0, \"*\", \"*\", 0], epsilon: 0.01 }
grasp: lowest
motion: { cycles: 1, steps: [ { hold: { duration_s: 1.0 } } ] }
";
    let spin = "name: spin
priority: 2
key_motion:
  probe: nudge
  verdict: turned
  rate: { v: [\"*\", \"*\", \"*\", \"*\", \"*\", \">0.05\"] }
grasp: highest
motion: { cycles: 1, steps: [ { hold: { duration_s: 1.0 } } ] }
";
    StrategySet::new(vec![
        Strategy::from_yaml_str(spin, "spin").unwrap(),
        Strategy::from_yaml_str(shove, "shove").unwrap(),
    ])
    .unwrap()
}

fn params() -> Params {
    Params::from([("vmin".to_string(), 0.02)])
}

#[test]
fn first_match_in_priority_order() {
    let m = KeyMotionMatcher::new(&set(), "nudge", &params()).unwrap();
    assert_eq!(m.candidates()[0].strategy, "shove");
    let none = [None; 6];
    // Forward 0.05 m/s, z 0.003, yaw 0.004: residual norm 0.005 < 0.01 -> shove.
    let v = [Some(0.05), None, Some(0.003), None, None, Some(0.004)];
    assert_eq!(m.verdict(&v, &none).unwrap().candidate.strategy, "shove");
    // Yaw 0.09 rad/s: the shove residual 0.09 > 0.01 fails; spin matches.
    let v = [Some(0.05), None, Some(0.0), None, None, Some(0.09)];
    let hit = m.verdict(&v, &none).unwrap();
    assert_eq!(
        (hit.candidate.verdict.as_str(), hit.by_rate),
        ("turned", true)
    );
    // Forward too slow (0.02 is not > 0.02) and no turn: nothing.
    let v = [Some(0.02), None, Some(0.0), None, None, Some(0.0)];
    assert!(m.verdict(&v, &none).is_none());
}

#[test]
fn unobserved_components_are_skipped_but_something_must_be_observed() {
    let m = KeyMotionMatcher::new(&set(), "nudge", &params()).unwrap();
    let none = [None; 6];
    // Only x observed: shove's x entry holds, its equalities are unobserved -> match.
    let v = [Some(0.05), None, None, None, None, None];
    assert_eq!(m.verdict(&v, &none).unwrap().candidate.strategy, "shove");
    // Nothing observed proves nothing.
    assert!(m.verdict(&none, &none).is_none());
    // A NaN never matches.
    let v = [Some(f64::NAN), None, None, None, None, Some(0.5)];
    assert!(m.verdict(&v, &none).unwrap().candidate.strategy == "spin");
    let v = [Some(0.05), None, None, None, None, Some(f64::NAN)];
    assert!(m.verdict(&v, &none).is_none());
}

#[test]
fn missing_parameter_and_unknown_probe_are_errors() {
    let e = KeyMotionMatcher::new(&set(), "nudge", &Params::new()).expect_err("no $vmin");
    assert!(
        e.to_string().contains("shove") && e.message.contains("$vmin"),
        "{e}"
    );
    assert!(e.message.contains("component x"), "{e}");
    let e = KeyMotionMatcher::new(&set(), "lasso", &params()).expect_err("no such probe");
    assert!(e.message.contains("no strategy"), "{e}");
}
