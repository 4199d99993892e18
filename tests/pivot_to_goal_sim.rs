//! Issue 13: pivoting to a goal while walking. A catalog pivot object is pivoted to a goal
//! 0.6 m beyond its start (`bt-run trees/carry.yaml --object NAME --goal X,0`), the robot
//! stepping back to its stance between cycles with the object held softly
//! (`behaviors/src/leaves/cycle_hold.rs`).
//!
//! Tolerance: the pivot strategy's own, `until_goal: {tolerance_m}` in
//! `trees/strategies/pivot.yaml` (0.08 m), read from the file, on the ground truth. A pivot
//! cycle moves the object 0.02-0.03 m and cannot be shortened, so the strategy stops at the
//! cycle nearest the goal (within half a cycle's advance of it, as the robot believes it);
//! the rest of the tolerance is for what the robot's belief, made of its walking odometry and
//! its hands, gets wrong about where the object is (measured 3-15 mm on these objects).

mod common;

use serde_json::Value;

/// How far beyond its start the goal lies, m (the issue asks at least 0.5 m).
const AHEAD_M: f64 = 0.6;

/// The pivot strategy's `until_goal` tolerance, m.
fn tolerance_m() -> f64 {
    let path = common::root().join("trees/strategies/pivot.yaml");
    let text = std::fs::read_to_string(path).expect("pivot.yaml");
    let doc: serde_yaml::Value = serde_yaml::from_str(&text).expect("yaml");
    doc["motion"]["until_goal"]["tolerance_m"]
        .as_f64()
        .expect("until_goal tolerance_m")
}

fn pivoted_to_goal(object: &str) -> Value {
    let s = common::carried_to_goal(&format!("objects/{object}.yaml"), AHEAD_M, "pivot");
    let tol = tolerance_m();
    let err = s["goal_error_m"].as_f64().expect("goal_error_m");
    assert!(
        err <= tol,
        "{object}: {err} m from the goal (tolerance {tol} m): {s}"
    );
    let dx = s["object_displacement_m"][0].as_f64().unwrap();
    assert!(dx >= AHEAD_M - tol, "{object}: pivoted {dx} m: {s}");
    s
}

#[test]
fn the_cupboard_is_pivoted_to_a_goal_0_6_m_ahead_stepping_between_cycles() {
    let s = pivoted_to_goal("cupboard");
    let notes = s["notes"].as_array().expect("notes");
    assert!(
        notes.iter().any(|n| n
            .as_str()
            .is_some_and(|n| n.contains("walked to its stance"))),
        "{s}"
    );
}

#[test]
fn the_speaker_cabinet_is_pivoted_to_a_goal_0_6_m_ahead() {
    pivoted_to_goal("speaker_cabinet");
}
