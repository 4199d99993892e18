//! Paper Table III: tilt the cupboard (20.2 kg) and the cardboard box (3.7 kg) by 7° over their
//! front bottom edge, with and without the target-force estimator of eq. (29), and print the
//! achieved angles (simulator ground truth).
//!
//! Asserted: the robot stands and the tilt completes in all four runs, and with the estimator
//! the error is within the paper's bounds: 1.75° for the cupboard, 0.28° for the box (the
//! `tilt7` strategy holds the object with stiff rotation and grip compensation, `hands:` in
//! trees/strategies/tilt7.yaml). Without the estimator the angles are printed, not bounded: the
//! paper's robot fell 5.29° short on the cupboard; this one does not (measured 6.77°), because
//! its stiff hold already follows the plan closely (README).

use crate::common;

fn tilt(tree: &str, object: &str) -> serde_json::Value {
    common::bt_run_summary(&[tree, "--object", object, "--json", "--max-time", "30"])
}

#[test]
fn seven_degree_tilts_with_and_without_the_estimator() {
    let with = "trees/examples/table3_tilt.yaml";
    let without = "trees/examples/table3_tilt_no_estimator.yaml";
    let mut rows = Vec::new();
    for object in ["cupboard", "cardboard_box"] {
        for (tree, estimator) in [(with, true), (without, false)] {
            let s = tilt(tree, object);
            assert_eq!(s["fell"], false, "{object}, estimator {estimator}: {s}");
            let achieved = s["object_tilt_deg"].as_f64().unwrap();
            rows.push((object, estimator, s["status"].clone(), achieved));
            assert_eq!(
                s["status"], "success",
                "{object}, estimator {estimator}: {s}"
            );
            if estimator {
                // Paper Table III, with the estimator: cupboard error 1.75°, box 0.28°.
                let bound = if object == "cupboard" { 1.75 } else { 0.28 };
                assert!(
                    (achieved - 7.0).abs() <= bound,
                    "{object} tilted to {achieved}° (bound ±{bound}°)"
                );
            }
        }
    }
    println!("Table III (target 7°): object, estimator, status, achieved angle, error");
    for (object, estimator, status, achieved) in rows {
        println!(
            "{object:>14} {:>4} {status:>9} {achieved:6.2}° {:+6.2}°",
            if estimator { "on" } else { "off" },
            achieved - 7.0
        );
    }
}
