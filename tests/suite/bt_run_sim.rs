//! `bt-run --object`: robot trees run against the simulator, and bad objects are input errors.

use crate::common::{bt_run, summary};

#[test]
fn a_robot_tree_without_an_object_runs_in_an_empty_world_and_says_it_needs_one() {
    // Robot trees run against the simulator without --object (issue 13: the robot alone walks);
    // a mission that needs an object fails at its first object leaf, saying so.
    let o = bt_run(&["trees/carry.yaml", "--json"]);
    assert_eq!(o.status.code(), Some(1));
    let s = summary(&o);
    let notes = s["notes"].to_string();
    assert!(notes.contains("no object in this world"), "{s}");
    assert!(notes.contains("--object"), "{s}");
}

#[test]
fn an_unknown_object_is_bad_input() {
    let o = bt_run(&["trees/carry.yaml", "--object", "no_such_object"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("no_such_object"), "{err}");
}

#[test]
fn carry_runs_against_the_simulator_and_reports_ground_truth() {
    // One second of sim time: the mission is still reaching when --max-time halts it, so the
    // run fails (exit 1), the robot stands, and the object has not been touched.
    let o = bt_run(&[
        "trees/carry.yaml",
        "--object",
        "cupboard",
        "--json",
        "--max-time",
        "1",
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "stderr: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let s = summary(&o);
    assert_eq!(s["status"], "failure");
    assert_eq!(s["fell"], false);
    // No probe has given a verdict yet: no strategy (issue 2: `strategy` is null until set).
    assert!(s["strategy"].is_null(), "{s}");
    assert!(
        (s["sim_time_s"].as_f64().unwrap() - 1.0).abs() < 0.02,
        "{s}"
    );
    let d = s["object_displacement_m"].as_array().expect("displacement");
    let moved = d
        .iter()
        .map(|v| v.as_f64().unwrap().powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(moved < 1e-3, "untouched object moved {moved} m");
}
