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

/// One strategy whose rate pattern is taken at floor level (`at: floor`): a slide of the
/// object's foot faster than 0.003 m/s, with β̇ within 0.01 rad/s of 0.
fn floor_set() -> StrategySet {
    let slide = "name: slide
priority: 1
key_motion:
  probe: nudge
  verdict: slid
  rate: { v: [\">0.003\", \"*\", \"*\", 0, 0, \"*\"], epsilon: 0.01, at: floor }
grasp: lowest
motion: { cycles: 1, steps: [ { hold: { duration_s: 1.0 } } ] }
";
    StrategySet::new(vec![Strategy::from_yaml_str(slide, "slide").unwrap()]).unwrap()
}

#[test]
fn an_at_floor_pattern_takes_the_tilt_out_of_the_grasp_rate() {
    let h = 0.9;
    let p = Params::from([("grasp_height".to_string(), h)]);
    let m = KeyMotionMatcher::new(&floor_set(), "nudge", &p).unwrap();
    let none = [None; 6];
    // A tilt about a bottom edge at 0.008 rad/s moves the grasp at h β̇ = 0.0072 m/s: at the
    // grasp that is over 0.003, at the floor it is 0 -> no slide.
    let tilt = [Some(h * 0.008), None, None, None, Some(0.008), None];
    assert!(m.verdict(&tilt, &none).is_none());
    // The same tilt plus 0.004 m/s of slide: the foot moves at 0.004 -> slid.
    let both = [Some(h * 0.008 + 0.004), None, None, None, Some(0.008), None];
    assert_eq!(m.verdict(&both, &none).unwrap().candidate.verdict, "slid");
    // A pure slide at 0.0035 m/s, just over the line.
    let slide = [Some(0.0035), None, None, None, Some(0.0), None];
    assert!(m.verdict(&slide, &none).is_some());
    // A roll about x moves the grasp sideways by -h α̇; at the floor, y + h α̇ = 0: the
    // pattern's y is "*" here, but the roll itself (0.02 > ε) rules the slide out.
    let roll = [
        Some(0.0035),
        Some(-h * 0.02),
        None,
        Some(0.02),
        Some(0.0),
        None,
    ];
    assert!(m.verdict(&roll, &none).is_none());
    // Without β observed the floor-level x is unknown: nothing observed on x, and the only
    // other determined entry (α) unobserved -> no match.
    let x_only = [Some(0.05), None, None, None, None, None];
    assert!(m.verdict(&x_only, &none).is_none());
}

#[test]
fn an_at_floor_pattern_needs_the_probe_to_give_the_grasp_height() {
    let e = KeyMotionMatcher::new(&floor_set(), "nudge", &Params::new()).unwrap_err();
    assert!(e.to_string().contains("at: floor"), "{e}");
    assert!(e.to_string().contains("$grasp_height"), "{e}");
}

/// One strategy with the same slide pattern over the probe's window and over 0.3 s with a
/// lower threshold.
fn two_window_set() -> StrategySet {
    let slide = "name: slide
priority: 1
key_motion:
  probe: nudge
  verdict: slid
  rate:
    - { v: [\">0.003\", \"*\", \"*\", \"*\", \"*\", \"*\"] }
    - { v: [\">0.001\", \"*\", \"*\", \"*\", \"*\", \"*\"], window_s: \"$long\" }
grasp: lowest
motion: { cycles: 1, steps: [ { hold: { duration_s: 1.0 } } ] }
";
    StrategySet::new(vec![Strategy::from_yaml_str(slide, "slide").unwrap()]).unwrap()
}

#[test]
fn each_rate_pattern_is_compared_over_its_own_window() {
    let p = Params::from([("long".to_string(), 0.3)]);
    let m = KeyMotionMatcher::new(&two_window_set(), "nudge", &p).unwrap();
    assert_eq!(m.rate_windows_s(), [0.3]);
    let none = [None; 6];
    let x = |v: f64| [Some(v), None, None, None, None, None];
    // 2 mm/s over the probe's window, 1.5 over the long one: only the long pattern matches.
    let slow = |w: Option<f64>| if w == Some(0.3) { x(0.0015) } else { x(0.002) };
    let hit = m
        .verdict_windowed(slow, &none)
        .expect("the long window sees it");
    assert!(hit.by_rate);
    assert_eq!(hit.rate_window_s, Some(0.3));
    // A fast onset: the probe's own window answers (listed first).
    let fast = |w: Option<f64>| if w == Some(0.3) { x(0.002) } else { x(0.004) };
    assert_eq!(m.verdict_windowed(fast, &none).unwrap().rate_window_s, None);
    // Under both thresholds: nothing.
    let still = |w: Option<f64>| if w == Some(0.3) { x(0.0009) } else { x(0.0029) };
    assert!(m.verdict_windowed(still, &none).is_none());
    // The one-window form compares every pattern with the same rates.
    assert!(m.verdict(&x(0.002), &none).is_some());
    // The window's parameter must be bound, and is named in the error.
    let e = KeyMotionMatcher::new(&two_window_set(), "nudge", &Params::new()).unwrap_err();
    assert!(e.to_string().contains("rate[1]: window_s"), "{e}");
    assert!(e.to_string().contains("$long"), "{e}");
}
