//! Tumbling (issue 4, paper Sec. II-A 2): a strategy added as data only,
//! `trees/strategies/tumble.yaml` plus `trees/tumble.yaml`, shown working in the sim on
//! `objects/panel.yaml` (0.08 m deep, 0.40 m wide, 1.10 m tall, 8 kg).
//!
//! The hands only tip the panel over its front bottom edge past its balance angle; after the
//! release gravity turns it the rest of the way, and it comes to rest on its former front face.
//! The first test checks the plan (a small tip, within reach, past the balance angle); the
//! second runs the tree through `bt-run` and checks the sim's ground truth before the release
//! and at the end.

use crate::common::{bt_run, summary};

use haul_behaviors::object_model::ObjectModel;
use haul_behaviors::strategy::{HandConvention, MotionPlan, StrategySet, hand_poses, select_grasp};
use nalgebra::Vector3;
use std::path::{Path, PathBuf};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn panel() -> ObjectModel {
    let path = root().join("objects/panel.yaml");
    let src = std::fs::read_to_string(&path).expect("objects/panel.yaml");
    ObjectModel::from_catalog_yaml(&src, &path.display().to_string())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Balance angle of a box standing on its bottom face, tipped over a bottom edge:
/// atan((depth / 2) / (height / 2)), rad (its CoM is then straight above the edge).
fn balance_angle_rad(obj: &ObjectModel) -> f64 {
    let [depth, _, height] = obj.boxes()[0].size;
    (0.5 * depth).atan2(0.5 * height)
}

/// Angle between the object's z axis and world z, rad (the sim's `tilt_rad`).
fn tilt_rad(pose: &nalgebra::Isometry3<f64>) -> f64 {
    (pose.rotation * Vector3::z()).z.clamp(-1.0, 1.0).acos()
}

#[test]
fn the_tumble_strategy_tips_the_panel_past_its_balance_angle_within_arms_reach() {
    let set = StrategySet::load_dir(&root().join("trees/strategies")).unwrap();
    let tumble = set.get("tumble").expect("trees/strategies/tumble.yaml");
    assert!(tumble.key_motion.is_none(), "no probe proves tumbling");
    let obj = panel();
    let grasp = select_grasp(&obj, &tumble.grasp).unwrap();
    let plan = MotionPlan::new(&tumble.motion, &obj, obj.pose(), 0.0).unwrap();

    let balance = balance_angle_rad(&obj);
    // atan(0.04 / 0.55) = 0.0726 rad (4.16 deg) for the panel's 0.08 m x 1.10 m section.
    assert!(
        (balance - 0.0726).abs() < 5e-4,
        "balance angle {balance} rad"
    );
    let tip = tilt_rad(&plan.end_pose());
    assert!(
        tip > balance,
        "tip {tip} rad does not pass the balance angle {balance} rad"
    );
    // The hands do a small part of the 90 degrees: a 90-degree turn by hand is out of reach.
    assert!(tip < 0.25, "tip {tip} rad is not a small tip");

    // The robot does not step: each hand stays within about 0.15 m of where it grasped.
    let conv = HandConvention::default();
    let start = hand_poses(obj.pose(), grasp, &conv);
    let mut travel_m: f64 = 0.0;
    for k in 0..=200 {
        let t = plan.end_time_s() * k as f64 / 200.0;
        let hands = hand_poses(&plan.sample(t).pose, grasp, &conv);
        for (h, s) in hands.iter().zip(&start) {
            travel_m = travel_m.max((h.translation.vector - s.translation.vector).norm());
        }
    }
    // A turn by `tip` about an edge 0.95 m below the grasp moves it 0.95 x tip (0.1425 m at
    // 0.15 rad); 0.15 m is the reach the robot has without stepping.
    assert!(travel_m <= 0.15, "hands travel {travel_m} m");
    println!(
        "balance {:.2} deg, tip {:.2} deg, grasp `{}`, hand travel {travel_m:.3} m",
        balance.to_degrees(),
        tip.to_degrees(),
        grasp.name
    );
}

/// Sim time at which `node` went to success, from a `--trace` file.
fn success_time_s(trace: &Path, node: &str) -> f64 {
    let text = std::fs::read_to_string(trace).expect("trace written");
    text.lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).expect("trace line is JSON"))
        .find(|e| e["event"] == "status" && e["node"] == node && e["to"] == "success")
        .and_then(|e| e["t"].as_f64())
        .unwrap_or_else(|| panic!("{node} never succeeded in {}", trace.display()))
}

#[test]
fn the_panel_is_tumbled_onto_its_front_face_in_the_sim() {
    let trace: PathBuf = Path::new(env!("CARGO_TARGET_TMPDIR")).join("tumble_sim.jsonl");
    let trace_arg = trace.display().to_string();
    let o = bt_run(&[
        "trees/tumble.yaml",
        "--object",
        "panel",
        "--json",
        "--trace",
        &trace_arg,
        "--force",
    ]);
    let s = summary(&o);
    assert_eq!(o.status.code(), Some(0), "{s}");
    assert_eq!(s["status"], "success", "{s}");
    assert_eq!(s["strategy"], "tumble", "{s}");
    assert_eq!(s["fell"], false, "{s}");

    // Resting flat on a face the tilt is 90 degrees exactly, but for contact penetration: a
    // resting box sinks well under 1 mm into the floor (0.1 mm measured here), and 1 mm of
    // difference between the panel's two ends, 1.10 m apart, is atan(0.001 / 1.10) = 0.05 deg.
    // The tolerance is four times that. Anything else it could rest on shows far outside:
    // standing or leaning on its edge (0-4.2 deg), leaning on the robot (a few degrees), or one
    // end propped on a foot or a hand (0.02 m or more up, 1 deg or more); 180 deg would need
    // a second tumble it has no energy for.
    let tilt_deg = s["object_tilt_deg"].as_f64().expect("object_tilt_deg");
    assert!((tilt_deg - 90.0).abs() < 0.2, "tilt {tilt_deg} deg: {s}");

    // Which face: 90 degrees of tilt is also lying on a side face. The object frame's origin
    // (centre of the bottom face) ends at half the depth, 0.04 m, above the floor on the front
    // or the back face, and at half the width, 0.20 m, on a side face. 5 mm covers penetration
    // (< 1 mm) and a 0.2 deg tilt about the far end (1.10 m x sin 0.2 deg = 3.8 mm).
    let d: Vec<f64> = s["object_displacement_m"]
        .as_array()
        .expect("object_displacement_m")
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert!((d[2] - 0.04).abs() < 0.005, "origin height {} m: {s}", d[2]);
    // Front, not back: on its front face the origin lies above the former front bottom edge,
    // 0.04 m ahead of where it started (plus what the edge slid); on its back face it would lie
    // 0.04 m behind, towards the robot.
    assert!(d[0] > 0.0, "origin moved {} m along x: {s}", d[0]);

    // The hands did only the tip: halted five control periods (0.05 s) before the strategy
    // ends, in its final hold, the panel is past its balance angle but far from lying down
    // (the plan holds it at 8.6 deg; 20 deg, under a quarter of the 90, separates "the hands
    // tipped it" from "the hands turned it").
    let t_exec = success_time_s(&trace, "Tumble/tumble/execute_strategy");
    let halt = format!("{:.2}", t_exec - 0.05);
    let before = bt_run(&[
        "trees/tumble.yaml",
        "--object",
        "panel",
        "--json",
        "--max-time",
        &halt,
    ]);
    let b = summary(&before);
    assert_eq!(b["status"], "failure", "halted at {halt} s: {b}");
    assert_eq!(b["fell"], false, "{b}");
    let held_deg = b["object_tilt_deg"].as_f64().expect("object_tilt_deg");
    let balance_deg = balance_angle_rad(&panel()).to_degrees();
    assert!(
        held_deg > balance_deg && held_deg < 20.0,
        "held at {held_deg} deg (balance {balance_deg} deg): {b}"
    );
    println!(
        "held at {held_deg:.2} deg at t = {halt} s (balance {balance_deg:.2} deg), strategy done at \
         {t_exec:.2} s, at rest at {tilt_deg:.4} deg, origin moved {d:?} m, sim {} s",
        s["sim_time_s"]
    );
}
