//! Issue 13, "The catalog": the catalog's objects stand 1.0 m beyond the probing stance
//! (`objects/generate_catalog.py`); they are approached, decided, and carried to a goal 1.1 m
//! beyond where they start, with steps: lift (carry while walking), push (walk behind the
//! object pushing it).
//! `scripts/carry_catalog.py` runs the whole catalog for the README's table.
//!
//! Tolerances are the issue's: at least 1.0 m carried, the object's frame origin within 0.05 m
//! of the goal (ground truth), no fall. The goal lies 1.1 m ahead so that both hold at once
//! (within 0.05 m of a goal 1.1 m away is at least 1.05 m).

use crate::common;
use serde_json::Value;

/// The catalog object's file (1.0 m beyond the probing stance).
fn catalog_file(object: &str) -> String {
    format!("objects/{object}.yaml")
}

/// The catalog object carried to a goal 1.1 m beyond its start: at least 1.0 m, within 0.05 m.
fn carried_to_goal(object: &str, strategy: &str) -> Value {
    let s = common::carried_to_goal(&catalog_file(object), 1.1, strategy);
    let err = s["goal_error_m"].as_f64().expect("goal_error_m");
    assert!(err <= 0.05, "{object}: {err} m from the goal: {s}");
    let dx = s["object_displacement_m"][0].as_f64().unwrap();
    assert!(dx >= 1.0, "{object}: carried {dx} m: {s}");
    s
}

#[test]
fn the_garbage_box_is_lifted_and_carried_over_a_metre_to_its_goal() {
    let s = carried_to_goal("garbage_box", "lift");
    assert!(s["object_max_lift_m"].as_f64().unwrap() >= 0.05, "{s}");
}

#[test]
fn the_drawer_is_pushed_over_a_metre_to_its_goal_walking_behind_it() {
    carried_to_goal("drawer", "push");
}

#[test]
fn catalog_objects_one_metre_beyond_the_stance_are_approached_and_decided() {
    // The approach is 1.0 m: five 0.2 m increments and the closing step.
    for (object, strategy) in [
        ("garbage_box", "lift"),
        ("drawer", "push"),
        ("cupboard", "pivot"),
    ] {
        let file = catalog_file(object);
        let s = common::bt_run_summary(&["trees/decide.yaml", "--object", &file, "--json"]);
        assert_eq!(s["status"], "success", "{object}: {s}");
        assert_eq!(s["strategy"], strategy, "{object}: {s}");
        assert_eq!(s["steps"], 6, "{object}: {s}");
        assert_eq!(s["fell"], false, "{object}: {s}");
    }
}

#[test]
fn the_cupboard_is_regrasped_after_the_approach_and_pivoted_at_arms_reach() {
    // After the approach the reach's corrections used to push: the hands sat 0.5 and 1.3 mm off
    // their grasp poses, three corrections moved neither hand (the IK turned the waist 12 mrad),
    // the third turned the cupboard 10 mrad, and the re-grasp at the high pair after the probes
    // missed with the right hand (`grasp: grippers report holding [true, false]`). Pivoted at
    // arm's reach it must move as the cupboard at the stance did (issue 4: past 0.10 m).
    let file = catalog_file("cupboard");
    let s = common::bt_run_summary(&["trees/carry.yaml", "--object", &file, "--json"]);
    assert_eq!(s["strategy"], "pivot", "{s}");
    assert_eq!(s["status"], "success", "{s}");
    assert_eq!(s["fell"], false, "{s}");
    assert_eq!(s["steps"], 6, "{s}");
    let dx = s["object_displacement_m"][0].as_f64().unwrap();
    assert!(dx >= 0.10, "pivoted {dx} m: {s}");
}

/// A box that slides at 90 % of the tilt/slide probe's push cap (53 N of friction against
/// 2 x 30 N) is pushed 0.6 m to its goal within the 0.05 m: `push.yaml`'s preload
/// starts the push with 0.8 of the force the probe saw it slide at (the note says so), where
/// from zero the 400 N/m hands gave only 24 N within the motion-error detector's 0.03 m.
#[test]
fn a_box_sliding_near_the_push_cap_is_pushed_to_its_goal_from_the_probes_force() {
    let path = "tests/objects/push_heavy_near_cap.yaml";
    let s = common::carried_to_goal(path, 0.6, "push");
    let err = s["goal_error_m"].as_f64().expect("goal_error_m");
    assert!(err <= 0.05, "{err} m from the goal: {s}");
    let notes = s["notes"].to_string();
    let preloaded = notes
        .split("target force preloaded to ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|v| v.parse::<f64>().ok())
        .expect("a preload note");
    // What the probe measured per hand is the friction's half, mu m g / 2 = 0.1642 x 32.86 kg
    // x 9.81 / 2 = 26.5 N, plus what its 8 N/s ramp added by the verdict (at most 0.2 s
    // after the slide began, issue 12: 1.6 N); the preload is 0.8 of it (printed to 0.1 N).
    let measured = s["spo"]
        .as_array()
        .and_then(|v| v.iter().find(|p| p["probe"] == "tilt_slide"))
        .and_then(|p| p["values"]["force_per_hand_n"].as_f64())
        .expect("the probe's force_per_hand_n");
    let statics = 0.1642 * 32.8641 * 9.81 / 2.0;
    assert!(
        (measured - statics).abs() <= 1.6,
        "probe measured {measured} N per hand, statics {statics:.2} N"
    );
    assert!(
        (preloaded - 0.8 * measured).abs() <= 0.051,
        "preloaded {preloaded} N of {measured}"
    );
}

/// With the IK's feet on the base estimate while lifting (`lift.yaml`'s `feet: estimate`), a
/// light tall box lifted and carried 0.6 m keeps to its plan while the feet turn on the floor,
/// and is put down within the 0.05 m of its goal and within the motion-error detector's
/// 0.03 m of its line (with the IK's feet on the walk plan it turned 2.6 degrees with them and
/// the motion error stopped the put-down, README, Walking).
#[test]
fn a_light_tall_box_is_carried_to_its_goal_on_the_measured_feet() {
    let path = "tests/objects/lift_light_tall.yaml";
    let s = common::carried_to_goal(path, 0.6, "lift");
    let err = s["goal_error_m"].as_f64().expect("goal_error_m");
    assert!(err <= 0.05, "{err} m from the goal: {s}");
    let dy = s["object_displacement_m"][1].as_f64().unwrap();
    assert!(dy.abs() <= 0.03, "{dy} m sideways: {s}");
}
