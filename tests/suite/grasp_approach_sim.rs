//! The grasp's guarded approach, in the simulator: `reach` leaves each grasp frame 16 mm from
//! its grasp point, beyond the gripper's 1 cm capture radius (as a belief 8 mm off along the
//! face normal would, on top of reach's own 8 mm standoff). With the approach, `grasp` moves
//! each hand on towards the other until it catches; without it (`approach_m: 0`), it misses.

use crate::common;

/// Runs `tree` on the cupboard; returns the summary and the exit code.
fn run(tree: &str) -> (serde_json::Value, Option<i32>) {
    let o = common::bt_run(&[tree, "--object", "cupboard", "--json"]);
    (common::summary(&o), o.status.code())
}

fn displacement_m(s: &serde_json::Value) -> f64 {
    let d = &s["object_displacement_m"];
    (0..3)
        .map(|i| d[i].as_f64().expect("displacement"))
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt()
}

#[test]
fn a_grasp_from_16_mm_catches_by_approaching_and_does_not_push_the_object() {
    let (s, code) = run("tests/trees/grasp_from_afar.yaml");
    assert_eq!(s["status"], "success", "{s}");
    assert_eq!(code, Some(0));
    // The hands stop when they catch, at 1 cm/s, before their palms press the face: the 20 kg
    // cupboard (static friction 0.6 m g = 119 N) is not moved by the approach.
    let d = displacement_m(&s);
    assert!(d < 1e-3, "the cupboard moved {d} m: {s}");
}

#[test]
fn without_the_approach_the_same_grasp_misses() {
    let (s, code) = run("tests/trees/grasp_from_afar_no_approach.yaml");
    assert_eq!(s["status"], "failure", "{s}");
    assert_eq!(code, Some(1), "a failed tree exits 1");
    let notes = s["notes"].to_string();
    assert!(
        notes.contains("grasp: grippers report holding [false, false]"),
        "{notes}"
    );
}
