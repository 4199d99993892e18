//! Strategy YAML: the shipped files load, and bad files give located errors.

use haul_behaviors::strategy::{
    AxisSpec, Entry, FeetMode, GraspRule, HullFeature, Level, Step, Strategy, StrategySet, Value,
};
use std::path::Path;

fn dir() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../trees/strategies"))
}

#[test]
fn shipped_strategies_load_in_paper_priority_order() {
    let set = StrategySet::load_dir(dir()).expect("trees/strategies loads");
    let names: Vec<&str> = set
        .in_priority_order()
        .iter()
        .map(|s| s.name.as_str())
        .collect();
    assert_eq!(names, ["lift", "push", "pivot", "tumble", "tilt7"]);
    assert_eq!(set.get("lift").unwrap().grasp, GraspRule::NearestCentre);
    assert_eq!(set.get("push").unwrap().grasp, GraspRule::Lowest);
    assert_eq!(set.get("pivot").unwrap().grasp, GraspRule::Highest);
    assert_eq!(set.for_verdict("tilt_slide", "slide").unwrap().name, "push");
    assert_eq!(set.for_verdict("tilt_slide", "tilt").unwrap().name, "pivot");
    assert_eq!(
        set.for_verdict("leaving_floor", "lifted").unwrap().name,
        "lift"
    );
    assert!(set.get("tumble").unwrap().key_motion.is_none());
    // Table I, push: (x_dot_th, *, 0, 0, 0, *), tested at floor level, where x_dot_th is the
    // margin xdot_mrg (spo::tilt_slide).
    // Over the probe's window and over the long one with its own margin (spo::tilt_slide, "Two
    // windows").
    let push = set.get("push").unwrap().key_motion.clone().unwrap();
    assert_eq!(push.rate.len(), 2);
    for (rate, mrg, window) in [
        (&push.rate[0], "xdot_mrg", None),
        (
            &push.rate[1],
            "xdot_mrg_long",
            Some(Value::Param("long_window_s".into())),
        ),
    ] {
        assert_eq!(rate.at, Level::Floor);
        assert_eq!(rate.window_s, window);
        let v = &rate.v;
        assert_eq!(v[0], Entry::Greater(Value::Param(mrg.into())));
        assert_eq!(v[1], Entry::DontCare);
        assert_eq!(v[2], Entry::Equal(Value::Number(0.0)));
        assert_eq!(v[5], Entry::DontCare);
    }
    let pivot = set.get("pivot").unwrap().key_motion.clone().unwrap();
    assert_eq!(
        pivot.rate[1].v[4],
        Entry::Greater(Value::Param("betadot_th_long".into()))
    );
    // Tumble is a single tip over the front bottom edge, past a tall thin object's balance angle
    // (0.15 rad; gravity finishes the 90°, see trees/strategies/tumble.yaml).
    let tumble = set.get("tumble").unwrap();
    match tumble.motion.steps[0] {
        Step::Rotate(r) => {
            assert_eq!(r.about, HullFeature::FrontBottomEdge);
            assert_eq!(r.axis, AxisSpec::Edge);
            assert!((r.angle_rad - 0.15).abs() < 1e-15);
        }
        other => panic!("expected a rotation, got {other:?}"),
    }
}

const GOOD: &str = "name: t
priority: 5
grasp: { named: high }
key_motion:
  probe: p
  verdict: moved
  rate: { v: [\">0.01\", \"*\", 0, \"<$lim\", \"$b\", \"*\"], epsilon: 0.1 }
motion:
  cycles: 2
  steps:
    - translate: { by_m: [0.05, 0, 0], frame: world, duration_s: 1.0 }
    - rotate: { about: left_back_corner, axis: [0, 0, 1], angle_rad: 0.1, duration_s: 1.0 }
    - raise: { dz_m: -0.01, duration_s: 0.5 }
    - hold: { duration_s: 0.5 }
";

#[test]
fn every_entry_form_and_primitive_parses() {
    let s = Strategy::from_yaml_str(GOOD, "good.yaml").expect("parses");
    assert_eq!(s.grasp, GraspRule::Named("high".into()));
    let rate = s.key_motion.unwrap().rate;
    assert_eq!(rate.len(), 1, "one pattern, written as a map");
    assert_eq!(rate[0].window_s, None);
    let v = &rate[0].v;
    assert_eq!(v[0], Entry::Greater(Value::Number(0.01)));
    assert_eq!(v[3], Entry::Less(Value::Param("lim".into())));
    assert_eq!(v[4], Entry::Equal(Value::Param("b".into())));
    assert_eq!(s.motion.cycles, 2);
    assert_eq!(s.motion.steps.len(), 4);
    assert!((s.motion.duration_s() - 6.0).abs() < 1e-12);
}

/// Replaces the first occurrence of `from` in GOOD, parses, and returns the error.
fn error_of(from: &str, to: &str) -> haul_behaviors::strategy::StrategyError {
    assert!(GOOD.contains(from), "test set-up: `{from}` not in GOOD");
    let src = GOOD.replacen(from, to, 1);
    Strategy::from_yaml_str(&src, "bad.yaml").expect_err("must fail")
}

#[test]
fn bad_entry_is_located() {
    let e = error_of("\">0.01\"", "\">abc\"");
    assert_eq!(e.line_column.map(|l| l.0), Some(7), "{e}");
    assert!(e.to_string().starts_with("bad.yaml:7:"), "{e}");
    assert!(e.message.contains("abc"), "{e}");
}

#[test]
fn unknown_primitive_is_located() {
    let e = error_of("- hold:", "- wobble:");
    assert_eq!(e.line_column.map(|l| l.0), Some(14), "{e}");
    assert!(e.message.contains("wobble"), "{e}");
}

#[test]
fn corner_without_axis_is_rejected_with_location() {
    let e = error_of("axis: [0, 0, 1], ", "");
    assert_eq!(e.line_column.map(|l| l.0), Some(12), "{e}");
    assert!(e.message.contains("corner"), "{e}");
}

#[test]
fn unknown_hull_feature_is_located() {
    let e = error_of("left_back_corner", "middle_corner");
    assert_eq!(e.line_column.map(|l| l.0), Some(12), "{e}");
    assert!(e.message.contains("middle_corner"), "{e}");
}

#[test]
fn non_positive_duration_and_zero_cycles_are_rejected() {
    let e = error_of(
        "duration_s: 0.5 }\n    - hold",
        "duration_s: -0.5 }\n    - hold",
    );
    assert_eq!(e.line_column.map(|l| l.0), Some(13), "{e}");
    assert!(e.message.contains("duration_s"), "{e}");
    let e = error_of("cycles: 2", "cycles: 0");
    assert!(e.message.contains("cycles"), "{e}");
    assert!(e.line_column.is_some(), "{e}");
}

#[test]
fn equality_without_epsilon_is_rejected() {
    let e = error_of(", epsilon: 0.1", "");
    // A check across the fields of a mapping is located where serde_yaml reports it: at the
    // pattern itself (line 7), since `rate` takes one pattern or a list.
    assert_eq!(e.line_column.map(|l| l.0), Some(7), "{e}");
    assert!(e.message.contains("epsilon"), "{e}");
}

#[test]
fn unknown_field_and_wrong_arity_are_located() {
    let e = error_of("priority: 5", "priority: 5\nspeed: 3");
    assert_eq!(e.line_column.map(|l| l.0), Some(3), "{e}");
    let e = error_of("[0.05, 0, 0]", "[0.05, 0]");
    assert_eq!(e.line_column.map(|l| l.0), Some(11), "{e}");
}

#[test]
fn duplicate_priority_is_rejected() {
    let a = Strategy::from_yaml_str(GOOD, "a.yaml").unwrap();
    let mut b = a.clone();
    b.name = "other".into();
    let e = StrategySet::new(vec![a, b]).expect_err("same priority");
    assert!(e.message.contains("priority 5"), "{e}");
}

#[test]
fn missing_file_is_an_error_not_a_panic() {
    let e = Strategy::from_file(Path::new("/nonexistent/x.yaml")).expect_err("no file");
    assert!(e.to_string().contains("/nonexistent/x.yaml"), "{e}");
}

#[test]
fn hands_stiffness_must_be_positive_and_parses_when_given() {
    let ok = format!("{GOOD}hands: {{ translation_stiffness_n_m: 2000.0 }}\n");
    let s = Strategy::from_yaml_str(&ok, "ok.yaml").expect("parses");
    assert_eq!(s.hands.translation_stiffness_n_m, Some(2000.0));
    assert_eq!(s.hands.rotation_stiffness_nm_rad, None);
    for (field, v) in [
        ("translation_stiffness_n_m", "-5.0"),
        ("rotation_stiffness_nm_rad", "0.0"),
    ] {
        let src = format!("{GOOD}hands: {{ {field}: {v} }}\n");
        let e = Strategy::from_yaml_str(&src, "bad.yaml").expect_err("must fail");
        assert!(e.to_string().starts_with("bad.yaml"), "{e}");
        assert!(e.message.contains(field), "{e}");
    }
}

#[test]
fn motion_options_default_off_and_parse() {
    let s = Strategy::from_yaml_str(GOOD, "good.yaml").expect("parses");
    assert!(!s.motion.keep_heading && !s.motion.until_out_of_reach);
    let src = GOOD.replacen(
        "cycles: 2",
        "cycles: 2\n  keep_heading: true\n  until_out_of_reach: true",
        1,
    );
    assert_ne!(src, GOOD, "test set-up: `cycles: 2` not in GOOD");
    let s = Strategy::from_yaml_str(&src, "opts.yaml").expect("parses");
    assert!(s.motion.keep_heading && s.motion.until_out_of_reach);
    let e = error_of("cycles: 2", "cycles: 2\n  keep_headings: true");
    assert!(e.message.contains("keep_headings"), "{e}");
    assert!(e.line_column.is_some(), "{e}");
}

#[test]
fn a_stance_walk_may_be_left_out_within_a_distance_and_turn_and_only_a_stance_walk() {
    use haul_behaviors::strategy::WalkTarget;
    let walk = |w: &str| GOOD.replacen("    - hold: { duration_s: 0.5 }\n", w, 1);
    let src = walk(
        "    - walk: { to: stance, duration_s: 6.0, skip_within_m: 0.045, skip_within_rad: 0.05 }\n",
    );
    let s = Strategy::from_yaml_str(&src, "skip.yaml").expect("parses");
    match s.motion.steps[3] {
        Step::Walk(w) => {
            assert_eq!(w.to, Some(WalkTarget::Stance));
            assert_eq!((w.skip_within_m, w.skip_within_rad), (0.045, 0.05));
        }
        other => panic!("not a walk: {other:?}"),
    }
    // Without them a stance walk is always taken (0: nothing is within).
    let s = Strategy::from_yaml_str(
        &walk("    - walk: { to: stance, duration_s: 6.0 }\n"),
        "w.yaml",
    )
    .expect("parses");
    assert!(
        matches!(s.motion.steps[3], Step::Walk(w) if w.skip_within_m == 0.0 && w.skip_within_rad == 0.0)
    );
    // Only a walk to the stance can be left out: a carried walk moves the object.
    let e = Strategy::from_yaml_str(
        &walk("    - walk: { to: goal, duration_s: 6.0, skip_within_m: 0.05 }\n"),
        "bad.yaml",
    )
    .expect_err("must fail");
    assert!(e.message.contains("`to: stance` only"), "{e}");
    assert_eq!(e.line_column.map(|l| l.0), Some(14), "{e}");
    let e = Strategy::from_yaml_str(
        &walk("    - walk: { to: stance, duration_s: 6.0, skip_within_m: -0.05 }\n"),
        "bad.yaml",
    )
    .expect_err("must fail");
    assert!(e.message.contains("must not be negative"), "{e}");
}

#[test]
fn a_stance_walk_may_lead_the_stance_and_only_a_stance_walk() {
    let walk = |w: &str| GOOD.replacen("    - hold: { duration_s: 0.5 }\n", w, 1);
    let s = Strategy::from_yaml_str(
        &walk("    - walk: { to: stance, duration_s: 6.0, skip_within_m: 0.045, lead_m: 0.045 }\n"),
        "lead.yaml",
    )
    .expect("parses");
    assert!(matches!(s.motion.steps[3], Step::Walk(w) if w.lead_m == 0.045));
    let s = Strategy::from_yaml_str(
        &walk("    - walk: { to: stance, duration_s: 6.0 }\n"),
        "w.yaml",
    )
    .expect("parses");
    assert!(matches!(s.motion.steps[3], Step::Walk(w) if w.lead_m == 0.0));
    let e = Strategy::from_yaml_str(
        &walk("    - walk: { by_m: [0.1, 0], duration_s: 6.0, lead_m: 0.03 }\n"),
        "bad.yaml",
    )
    .expect_err("must fail");
    assert!(
        e.message
            .contains("`lead_m` apply to a walk `to: stance` only"),
        "{e}"
    );
    assert_eq!(e.line_column.map(|l| l.0), Some(14), "{e}");
    let e = Strategy::from_yaml_str(
        &walk("    - walk: { to: stance, duration_s: 6.0, lead_m: -0.01 }\n"),
        "bad.yaml",
    )
    .expect_err("must fail");
    assert!(e.message.contains("must not be negative"), "{e}");
    assert_eq!(e.line_column.map(|l| l.0), Some(14), "{e}");
}

#[test]
fn a_rate_list_with_windows_parses_and_misplaced_windows_are_refused() {
    let list = "rate:
    - { v: [\">0.01\", \"*\", 0, \"<$lim\", \"$b\", \"*\"], epsilon: 0.1 }
    - { v: [\">0.005\", \"*\", 0, \"*\", \"*\", \"*\"], epsilon: 0.1, window_s: 0.3 }
    - { v: [\">0.004\", \"*\", \"*\", \"*\", \"*\", \"*\"], window_s: \"$w\" }";
    let src = GOOD.replacen(
        "rate: { v: [\">0.01\", \"*\", 0, \"<$lim\", \"$b\", \"*\"], epsilon: 0.1 }",
        list,
        1,
    );
    let s = Strategy::from_yaml_str(&src, "list.yaml").expect("parses");
    let rate = s.key_motion.unwrap().rate;
    let windows: Vec<_> = rate.iter().map(|p| p.window_s.clone()).collect();
    assert_eq!(
        windows,
        [
            None,
            Some(Value::Number(0.3)),
            Some(Value::Param("w".into()))
        ]
    );
    // A window must be positive.
    let e = Strategy::from_yaml_str(&src.replace("window_s: 0.3", "window_s: 0"), "w.yaml")
        .expect_err("zero window");
    assert!(e.message.contains("window_s 0 must be positive"), "{e}");
    assert!(e.line_column.is_some(), "{e}");
    // A displacement has no window.
    let e = error_of(
        "epsilon: 0.1 }",
        "epsilon: 0.1 }\n  displacement: { v: [\">0.01\", \"*\", \"*\", \"*\", \"*\", \"*\"], window_s: 0.2 }",
    );
    assert!(
        e.message.contains("displacement pattern has no window"),
        "{e}"
    );
    // Located at the enclosing `key_motion` mapping (line 5), where serde_yaml reports a check
    // across a mapping's fields.
    assert_eq!(e.line_column.map(|l| l.0), Some(5), "{e}");
    // An empty list proves nothing.
    let e = error_of(
        "rate: { v: [\">0.01\", \"*\", 0, \"<$lim\", \"$b\", \"*\"], epsilon: 0.1 }",
        "rate: []",
    );
    assert!(e.message.contains("empty `rate` list"), "{e}");
    assert!(e.line_column.is_some(), "{e}");
}

#[test]
fn a_preload_is_a_fraction_in_zero_to_one() {
    let s = Strategy::from_yaml_str(GOOD, "good.yaml").expect("parses");
    assert_eq!(s.motion.preload, None, "no preload unless asked");
    let src = GOOD.replacen("cycles: 2", "cycles: 2\n  preload: 0.8", 1);
    let s = Strategy::from_yaml_str(&src, "preload.yaml").expect("parses");
    assert_eq!(s.motion.preload, Some(0.8));
    for bad in ["0", "1.5", "-0.2"] {
        let e = error_of("cycles: 2", &format!("cycles: 2\n  preload: {bad}"));
        assert!(
            e.message.contains("preload") && e.message.contains("(0, 1]"),
            "{bad}: {e}"
        );
        assert!(e.line_column.is_some(), "{bad}: {e}");
    }
}

#[test]
fn feet_are_on_the_plan_or_the_estimate_and_nothing_else() {
    let s = Strategy::from_yaml_str(GOOD, "good.yaml").expect("parses");
    assert_eq!(s.feet, None, "absent: as the controller is");
    for (text, want) in [("plan", FeetMode::Plan), ("estimate", FeetMode::Estimate)] {
        let src = format!("{GOOD}feet: {text}\n");
        let s = Strategy::from_yaml_str(&src, "feet.yaml").expect("parses");
        assert_eq!(s.feet, Some(want));
    }
    let src = format!("{GOOD}feet: measured\n");
    let e = Strategy::from_yaml_str(&src, "bad.yaml").expect_err("must fail");
    assert!(
        e.message.contains("measured") && e.message.contains("estimate"),
        "{e}"
    );
    assert!(e.line_column.is_some(), "{e}");
    // The shipped strategies: lift and push on the estimate, pivot on the plan.
    let set = StrategySet::load_dir(dir()).expect("shipped set");
    let feet = |n: &str| set.get(n).and_then(|s| s.feet);
    assert_eq!(feet("lift"), Some(FeetMode::Estimate));
    assert_eq!(feet("push"), Some(FeetMode::Estimate));
    assert_eq!(feet("pivot"), Some(FeetMode::Plan));
}
