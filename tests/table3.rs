//! Paper Table III: tilt the cupboard (20.2 kg) and the cardboard box (3.7 kg) by 7° over their
//! front bottom edge, with and without the target-force estimator of eq. (29), and print the
//! achieved angles (simulator ground truth).
//!
//! Asserted: with the estimator both tilts complete, the robot stands, and the box's error is
//! within the paper's 0.28° (the `tilt7` strategy holds the object with stiff rotation and grip
//! compensation, `hands:` in trees/strategies/tilt7.yaml); without it the heavy cupboard cannot
//! follow its motion (the hands, under impedance against a zero target, yield until the
//! motion-error detector stops the strategy). The cupboard's error with the estimator is printed,
//! not asserted: this project does not reach the paper's 1.75° (measured 9.98° for 7°), because
//! its 33 N·m about the grasp line exceeds the two wrists' 16 N·m pitch limits (README, gaps).

use std::path::PathBuf;
use std::process::Command;

fn tilt(tree: &str, object: &str) -> serde_json::Value {
    let o = Command::new(env!("CARGO_BIN_EXE_bt-run"))
        .args([tree, "--object", object, "--json", "--max-time", "30"])
        .current_dir(PathBuf::from(env!("CARGO_MANIFEST_DIR")))
        .output()
        .expect("bt-run starts");
    let out = String::from_utf8_lossy(&o.stdout);
    let last = out.lines().last().unwrap_or("");
    serde_json::from_str(last).unwrap_or_else(|e| panic!("summary `{last}`: {e}"))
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
            if estimator {
                assert_eq!(s["status"], "success", "{object} with the estimator: {s}");
            }
            if object == "cardboard_box" && estimator {
                // Paper Table III: the box's error with the estimator is at most 0.28°.
                assert!((achieved - 7.0).abs() <= 0.28, "box tilted to {achieved}°");
            }
            if object == "cupboard" && !estimator {
                // Without eq. (29) the hands give way to the 20 kg cupboard's tipping moment:
                // the motion-error detector stops the tilt.
                assert_eq!(s["status"], "failure", "{s}");
                let notes = s["notes"].to_string();
                assert!(notes.contains("motion error"), "{notes}");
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
