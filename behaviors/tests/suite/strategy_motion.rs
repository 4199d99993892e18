//! r(t) sampled for each strategy against hand-computed poses; grasp selection; hand poses.

use haul_behaviors::object_model::ObjectModel;
use haul_behaviors::strategy::{
    GraspRule, HandConvention, MotionPlan, Strategy, StrategySet, hand_poses, min_jerk,
    pose_vector, select_grasp,
};
use nalgebra::{Isometry3, Point3, Vector2, Vector3};
use std::f64::consts::FRAC_PI_2;
use std::path::Path;

/// Every pose here comes from a few rotations and translations of metre-sized numbers; f64
/// rounding accumulates to ~1e-15 per operation, so 1e-9 m / 1e-9 rad is a generous bound that
/// still catches any geometric mistake (those are millimetres or more).
const TOL: f64 = 1e-9;

fn set() -> StrategySet {
    StrategySet::load_dir(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../trees/strategies"
    )))
    .expect("strategies load")
}

/// Fixed reference strategies (tests/strategies_ref): the primitives are checked on numbers
/// that do not move when the catalog strategies are tuned.
fn reference_set() -> StrategySet {
    StrategySet::load_dir(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/strategies_ref"
    )))
    .unwrap()
}

fn drawer() -> ObjectModel {
    ObjectModel::from_catalog_yaml(
        "name: drawer
kinematic:
  pose: { xyz: [0.45, 0.0, 0.0], rpy: [0, 0, 0] }
  boxes:
    - { size: [0.39, 0.60, 0.61], center: [0, 0, 0.305] }
  grasp_points:
    - { name: low,  left: [-0.1, 0.30, 0.25], right: [-0.1, -0.30, 0.25] }
    - { name: mid,  left: [-0.1, 0.30, 0.33], right: [-0.1, -0.30, 0.33] }
    - { name: high, left: [-0.1, 0.30, 0.55], right: [-0.1, -0.30, 0.55] }
",
        "drawer",
    )
    .unwrap()
}

#[test]
fn push_of_015_m_in_three_cycles() {
    let src = "name: p
priority: 1
grasp: lowest
motion:
  cycles: 3
  steps:
    - translate: { by_m: [0.05, 0, 0], duration_s: 2.0 }
    - hold: { duration_s: 1.0 }
";
    let s = Strategy::from_yaml_str(src, "p").unwrap();
    let obj = drawer();
    // Start yawed by 0.3 rad: the heading frame turns the push with the object.
    let start = Isometry3::new(Vector3::new(0.45, 0.1, 0.0), Vector3::new(0.0, 0.0, 0.3));
    let plan = MotionPlan::new(&s.motion, &obj, &start, 10.0).unwrap();
    assert!((plan.end_time_s() - 19.0).abs() < TOL);
    let d = plan.end_pose().translation.vector - start.translation.vector;
    let expect = 0.15 * Vector3::new(0.3f64.cos(), 0.3f64.sin(), 0.0);
    assert!((d - expect).norm() < TOL, "{d:?}");
    // Halfway through the second translation: 0.05 + 0.05 * s(0.5) = 0.075 m.
    let mid = plan.sample(10.0 + 3.0 + 1.0);
    assert_eq!((mid.cycle, mid.step), (1, 0));
    let dm = (mid.pose.translation.vector - start.translation.vector).norm();
    assert!((dm - (0.05 + 0.05 * min_jerk(0.5))).abs() < TOL, "{dm}");
    assert!((min_jerk(0.5) - 0.5).abs() < 1e-15);
    // Before the start and after the end.
    assert_eq!(plan.sample(0.0).pose, start);
    assert!(plan.sample(100.0).done);
    assert!(!plan.sample(18.99).done);
}

#[test]
fn tumble_puts_the_top_front_edge_where_geometry_says() {
    let s = reference_set();
    let obj = drawer();
    let plan = MotionPlan::new(&s.get("tumble").unwrap().motion, &obj, obj.pose(), 0.0).unwrap();
    let end = plan.end_pose();
    // Front bottom edge at world x = 0.45 + 0.195 = 0.645, z = 0. A +90 degree rotation about
    // +y through it maps a point (dx, dz) from the edge to (dz, -dx): the top front edge
    // (0, 0.61) lands on the floor 0.61 m further, the top back edge (-0.39, 0.61) at height 0.39.
    let top_front = end * Point3::new(0.195, 0.0, 0.61);
    assert!(
        (top_front - Point3::new(0.645 + 0.61, 0.0, 0.0)).norm() < TOL,
        "{top_front}"
    );
    let top_back = end * Point3::new(-0.195, 0.2, 0.61);
    assert!(
        (top_back - Point3::new(1.255, 0.2, 0.39)).norm() < TOL,
        "{top_back}"
    );
    let [_, _, _, _, pitch, _] = pose_vector(&end);
    assert!((pitch - FRAC_PI_2).abs() < 1e-6, "{pitch}");
    // Throughout, the pivot edge stays put and nothing goes below the floor.
    for k in 0..=40 {
        let p = plan.sample(k as f64 * 0.15).pose;
        let edge = p * Point3::new(0.195, -0.3, 0.0);
        assert!(
            (edge - Point3::new(0.645, -0.3, 0.0)).norm() < TOL,
            "{edge}"
        );
        let back_bottom = p * Point3::new(-0.195, 0.0, 0.0);
        assert!(back_bottom.z >= -TOL, "{back_bottom}");
    }
}

/// 2-D rotation of `p` about `c` by `a`.
fn rot2(p: Vector2<f64>, c: Vector2<f64>, a: f64) -> Vector2<f64> {
    let d = p - c;
    c + Vector2::new(a.cos() * d.x - a.sin() * d.y, a.sin() * d.x + a.cos() * d.y)
}

#[test]
fn pivot_cycle_alternates_corners_and_ends_flat() {
    let s = reference_set();
    let obj = drawer();
    let pivot = s.get("pivot").unwrap();
    let mut one = pivot.motion.clone();
    one.cycles = 1;
    let plan = MotionPlan::new(&one, &obj, obj.pose(), 0.0).unwrap();
    let end = plan.end_pose();
    let [x, y, z, roll, pitch, yaw] = pose_vector(&end);
    // Tip and roll are undone in reverse order about body-fixed lines: flat again.
    assert!(z.abs() < TOL && roll.abs() < TOL && pitch.abs() < TOL && yaw.abs() < TOL);
    // The same in 2-D by hand: turn +0.25 about the left front corner (0.645, 0.3), then -0.25
    // about where the right front corner went.
    let (a, w, g) = (0.195, 0.30, 0.25);
    let c0 = Vector2::new(0.45, 0.0);
    let l = c0 + Vector2::new(a, w);
    let c1 = rot2(c0, l, g);
    let r1 = rot2(c0 + Vector2::new(a, -w), l, g);
    let c2 = rot2(c1, r1, -g);
    assert!(
        (x - c2.x).abs() < TOL && (y - c2.y).abs() < TOL,
        "{x} {y} vs {c2:?}"
    );
    // About 2 w g = 0.15 m forward per cycle (0.148 here, and 0.019 m to the left: the second
    // turn pivots about the displaced right corner).
    assert!(c2.x - c0.x > 0.14, "{c2:?}");
    // The pivot corner stays on the floor where it was during the first turn (steps 1-3).
    for k in 0..=20 {
        let t = 1.0 + 2.5 * k as f64 / 20.0;
        let corner = plan.sample(t).pose * Point3::new(a, w, 0.0);
        assert!(
            (corner - Point3::new(l.x, l.y, 0.0)).norm() < TOL,
            "t {t}: {corner}"
        );
    }
    // While turning on the corner the object stands on it alone: the other three bottom
    // corners are above the floor (tip 0.06 rad lifts the back, roll 0.03 rad the right side).
    let p = plan.sample(2.25).pose;
    for c in [(a, -w), (-a, w), (-a, -w)] {
        let q = p * Point3::new(c.0, c.1, 0.0);
        assert!(q.z > 0.005, "{c:?} at {q}");
    }
    // Three cycles advance at least 0.10 m (issue 4).
    let full = MotionPlan::new(&pivot.motion, &obj, obj.pose(), 0.0).unwrap();
    assert!(
        full.end_pose().translation.vector.x - 0.45 > 0.3,
        "{}",
        full.end_pose()
    );
}

#[test]
fn lift_raises_carries_and_puts_down() {
    let s = set();
    let obj = drawer();
    let plan = MotionPlan::new(&s.get("lift").unwrap().motion, &obj, obj.pose(), 5.0).unwrap();
    let during = plan.sample(5.0 + 2.0 + 3.0 + 0.25).pose.translation.vector;
    assert!(
        (during - Vector3::new(0.57, 0.0, 0.07)).norm() < TOL,
        "{during}"
    );
    let end = plan.end_pose().translation.vector;
    assert!((end - Vector3::new(0.57, 0.0, 0.0)).norm() < TOL, "{end}");
}

#[test]
fn grasp_rules_pick_low_high_and_centre() {
    let obj = drawer();
    assert_eq!(select_grasp(&obj, &GraspRule::Lowest).unwrap().name, "low");
    assert_eq!(
        select_grasp(&obj, &GraspRule::Highest).unwrap().name,
        "high"
    );
    // Shape centre at z = 0.305: mid (0.33) is 0.025 away, low (0.25) 0.055.
    assert_eq!(
        select_grasp(&obj, &GraspRule::NearestCentre).unwrap().name,
        "mid"
    );
    assert_eq!(
        select_grasp(&obj, &GraspRule::Named("high".into()))
            .unwrap()
            .name,
        "high"
    );
    let e = select_grasp(&obj, &GraspRule::Named("top".into())).expect_err("unknown");
    assert!(
        e.message.contains("top") && e.message.contains("low, mid, high"),
        "{e}"
    );
}

#[test]
fn hand_poses_face_inward_and_follow_the_tilt() {
    let obj = drawer();
    let g = select_grasp(&obj, &GraspRule::Highest).unwrap();
    let conv = HandConvention::default();
    let [l, r] = hand_poses(obj.pose(), g, &conv);
    assert!((l.translation.vector - Vector3::new(0.35, 0.30, 0.55)).norm() < TOL);
    assert!((r.translation.vector - Vector3::new(0.35, -0.30, 0.55)).norm() < TOL);
    for h in [l, r] {
        // Forearm forward: hand z points back at the robot, hand x up, hand y left.
        assert!((h.rotation * Vector3::z() - -Vector3::x()).norm() < TOL);
        assert!((h.rotation * Vector3::x() - Vector3::z()).norm() < TOL);
        assert!((h.rotation * Vector3::y() - Vector3::y()).norm() < TOL);
    }
    // Tilted 0.1 rad about the front bottom edge: the hands pitch by the same 0.1 rad (eq. 16)
    // and move by the rotation of their point about the edge.
    let s = Strategy::from_yaml_str(
        "name: t\npriority: 1\ngrasp: highest\nmotion:\n  cycles: 1\n  steps:\n    - rotate: { about: front_bottom_edge, angle_rad: 0.1, duration_s: 1.0 }\n",
        "t",
    )
    .unwrap();
    let plan = MotionPlan::new(&s.motion, &obj, obj.pose(), 0.0).unwrap();
    let [l2, _] = hand_poses(&plan.end_pose(), g, &conv);
    let dpitch = (l.rotation.inverse() * l2.rotation).angle();
    assert!((dpitch - 0.1).abs() < TOL, "{dpitch}");
    // Point (dx, dz) = (-0.295, 0.55) from the edge: x' = dx cos + dz sin, z' = -dx sin + dz cos.
    let (dx, dz, b) = (-0.295f64, 0.55f64, 0.1f64);
    let expect = Vector3::new(
        0.645 + dx * b.cos() + dz * b.sin(),
        0.30,
        -dx * b.sin() + dz * b.cos(),
    );
    assert!(
        (l2.translation.vector - expect).norm() < TOL,
        "{}",
        l2.translation.vector
    );
}

#[test]
fn sampled_twist_matches_finite_differences_of_the_pose() {
    let s = set();
    let obj = drawer();
    let plan = MotionPlan::new(&s.get("pivot").unwrap().motion, &obj, obj.pose(), 0.0).unwrap();
    // Central differences with h = 1e-6 s: truncation error O(h² |r'''|), with |r'''| of order
    // angle x 60 / T³ ~ 20 rad/s³ here, i.e. ~1e-11, plus rounding ~1e-16 / 1e-6 = 1e-10: 1e-7
    // is a safe bound, and a wrong lever arm or sign would be off by ~1e-2.
    let h = 1e-6;
    for k in 1..60 {
        let t = k as f64 * 0.45 + 0.013;
        let (a, b, m) = (plan.sample(t - h), plan.sample(t + h), plan.sample(t));
        let v = (b.pose.translation.vector - a.pose.translation.vector) / (2.0 * h);
        let dq = b.pose.rotation * a.pose.rotation.inverse();
        let w = dq.scaled_axis() / (2.0 * h);
        assert!(
            (v - m.linear_m_s).norm() < 1e-7,
            "t {t}: {v} vs {}",
            m.linear_m_s
        );
        assert!(
            (w - m.angular_rad_s).norm() < 1e-7,
            "t {t}: {w} vs {}",
            m.angular_rad_s
        );
    }
}
