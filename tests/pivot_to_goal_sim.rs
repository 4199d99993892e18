//! Issue 13: pivoting to a goal while walking. A catalog pivot object is pivoted to a goal
//! 0.6 m beyond its start (`bt-run trees/carry.yaml --object NAME --goal X,0`), the robot
//! stepping back to its stance between cycles with the object held softly
//! (`behaviors/src/leaves/cycle_hold.rs`).
//!
//! Tolerances are the issue's: a pivot carries at least 0.5 m and ends within 0.10 m of its
//! goal (ground truth), no fall. The pivot strategy stops at the cycle nearest the goal as the
//! robot believes it (`until_goal` in `trees/strategies/pivot.yaml`, within its tolerance); a
//! pivot cycle moves the object 0.02-0.03 m and cannot be shortened, and the robot's belief,
//! made of its walking odometry and its hands, is off by 3-16 mm on these objects (measured).

mod common;

use serde_json::Value;

/// How far beyond its start the goal lies, m (the issue asks at least 0.5 m).
const AHEAD_M: f64 = 0.6;

/// The goal tolerance for a pivot, m (ground truth).
const GOAL_TOLERANCE_M: f64 = 0.10;

/// The least distance pivoted, m.
const MIN_PIVOTED_M: f64 = 0.5;

fn pivoted_to_goal(object: &str) -> Value {
    let s = common::carried_to_goal(&format!("objects/{object}.yaml"), AHEAD_M, "pivot");
    let err = s["goal_error_m"].as_f64().expect("goal_error_m");
    assert!(
        err <= GOAL_TOLERANCE_M,
        "{object}: {err} m from the goal (issue: {GOAL_TOLERANCE_M} m): {s}"
    );
    let dx = s["object_displacement_m"][0].as_f64().unwrap();
    assert!(dx >= MIN_PIVOTED_M, "{object}: pivoted {dx} m: {s}");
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

#[test]
fn the_pc_case_drifting_sideways_stops_at_the_cycle_nearest_its_goal() {
    // The PC case's course runs about 0.1 rad left of its heading: it arrives 0.08-0.09 m to
    // the side of its goal. With the strategy's tolerance at 0.08 m it cycled on past the goal
    // until the time ran out (0.13 m off); within 0.10 m it stops at the nearest cycle.
    let s = pivoted_to_goal("pc_case");
    let notes = s["notes"].to_string();
    assert!(notes.contains("believed within"), "{notes}");
}
