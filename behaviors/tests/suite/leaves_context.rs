//! The robot leaves without a simulator: the registry and the mission trees load, the
//! synchronous leaves decide from the strategy YAML and the object model, the robot-derived
//! thresholds follow eqs. (20) and (25), and failures leave a note saying why.

use std::path::PathBuf;
use std::sync::Arc;

use haul_behaviors::control::controller::{Controller, ControllerConfig};
use haul_behaviors::leaves::geometry::{hand_pitch_rad, reaching_convention};
use haul_behaviors::leaves::{MissionConfig, MissionContext};
use haul_behaviors::model::RobotModel;
use haul_behaviors::object_model::ObjectModel;
use haul_behaviors::registry::robot_registry;
use haul_behaviors::robot_io::{SensorFrame, Side};
use haul_behaviors::strategy::{StrategySet, hand_poses};
use haul_engine::{Loader, Status, Value};
use nalgebra::{Isometry3, UnitQuaternion, Vector3};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Legs bent as in FACTS.md's half-sitting, arms at zero: a standing configuration.
fn standing_frame(m: &RobotModel) -> SensorFrame {
    let mut q = vec![0.0; m.dof()];
    for leg in ["RLEG", "LLEG"] {
        for (i, v) in [0.0, 0.0, -0.4538, 0.8727, -0.4189, 0.0].iter().enumerate() {
            q[m.joint_index(&format!("{leg}_JOINT{i}")).unwrap()] = *v;
        }
    }
    SensorFrame {
        time_s: 0.0,
        dq: vec![0.0; m.dof()],
        q,
        ..SensorFrame::default()
    }
}

fn context(object: &str, config: MissionConfig, started: bool) -> MissionContext {
    let model = Arc::new(RobotModel::from_urdf_file(root().join("robots/hrp2/hrp2.urdf")).unwrap());
    let ctl = Controller::new(model.clone(), ControllerConfig::default()).unwrap();
    let src = std::fs::read_to_string(root().join(format!("objects/{object}.yaml"))).unwrap();
    let om = ObjectModel::from_catalog_yaml(&src, object).unwrap();
    let set = StrategySet::load_dir(&root().join("trees/strategies")).unwrap();
    let mut ctx = MissionContext::new(ctl, om, set, config).unwrap();
    if started {
        ctx.control_period(&standing_frame(&model)).unwrap();
    }
    ctx
}

/// Runs a one-tree YAML to completion (at most 10 ticks, these leaves are synchronous).
fn run(yaml: &str, ctx: &mut MissionContext) -> (Status, haul_engine::Tree<MissionContext>) {
    let reg = robot_registry().unwrap();
    let mut tree = Loader::new(&reg).load_str(yaml, "test.yaml").unwrap();
    let mut st = Status::Running;
    for k in 0..10 {
        st = tree.tick(k as f64 * 0.01, ctx);
        if st != Status::Running {
            break;
        }
    }
    (st, tree)
}

#[test]
fn every_robot_leaf_is_registered_and_the_mission_trees_load() {
    let reg = robot_registry().unwrap();
    let names: Vec<&str> = reg.leaves().map(|s| s.name).collect();
    for n in [
        "reach",
        "grasp",
        "release",
        "leaving_floor_spo",
        "tilt_slide_spo",
        "execute_strategy",
        "strategy_for_verdict",
        "select_grasp_point",
        "mission_failure",
        "strings_equal",
    ] {
        assert!(names.contains(&n), "`{n}` is not registered: {names:?}");
    }
    for spec in reg.leaves() {
        assert!(!spec.doc.is_empty(), "`{}` has no doc", spec.name);
        assert!(
            spec.ports.iter().all(|p| !p.doc.is_empty()),
            "`{}` has an undocumented port",
            spec.name
        );
    }
    for tree in ["trees/carry.yaml", "trees/tumble.yaml"] {
        if let Err(e) = Loader::new(&reg).load_file(&root().join(tree)) {
            panic!("{tree} does not load: {e}");
        }
    }
}

#[test]
fn grasp_points_follow_the_strategy_rules() {
    // cupboard: low at 0.90 m, high at 1.10 m; its shape centre is at 0.908 m.
    let mut ctx = context("cupboard", MissionConfig::default(), false);
    for (strategy, want) in [("push", "low"), ("pivot", "high"), ("lift", "low")] {
        let yaml = format!(
            "sequence: [{{select_grasp_point: {{strategy: {strategy}, grasp: \"{{g}}\"}}}}, {{check: {{key: \"{{g}}\", value: {want}}}}}]"
        );
        let (st, _) = run(&yaml, &mut ctx);
        assert_eq!(st, Status::Success, "{strategy} should pick {want}");
    }
    let (st, _) = run(
        "select_grasp_point: {strategy: juggle, grasp: \"{g}\"}",
        &mut ctx,
    );
    assert_eq!(st, Status::Failure);
    assert!(
        ctx.record
            .notes
            .last()
            .unwrap()
            .1
            .contains("unknown strategy `juggle`")
    );
}

#[test]
fn verdicts_map_to_strategies_from_the_yaml_and_still_proves_nothing() {
    let mut ctx = context("drawer", MissionConfig::default(), false);
    for (probe, verdict, want) in [
        ("tilt_slide", "slide", Some("push")),
        ("tilt_slide", "tilt", Some("pivot")),
        ("leaving_floor", "lifted", Some("lift")),
        ("tilt_slide", "still", None),
        ("leaving_floor", "still", None),
    ] {
        let yaml = format!(
            "strategy_for_verdict: {{probe: {probe}, verdict: {verdict}, strategy: \"{{s}}\"}}"
        );
        let (st, tree) = run(&yaml, &mut ctx);
        match want {
            Some(w) => {
                assert_eq!(st, Status::Success, "{probe}/{verdict}");
                assert_eq!(
                    tree.blackboard().get_by_name("s"),
                    Some(&Value::Str(w.into()))
                );
            }
            None => {
                assert_eq!(st, Status::Failure, "{probe}/{verdict}");
                assert!(
                    ctx.record
                        .notes
                        .last()
                        .unwrap()
                        .1
                        .contains("no strategy proved")
                );
            }
        }
    }
}

#[test]
fn mission_failure_and_bad_grasp_names_say_why() {
    let mut ctx = context("drawer", MissionConfig::default(), true);
    let (st, _) = run("mission_failure: {reason: nothing moved}", &mut ctx);
    assert_eq!(st, Status::Failure);
    assert_eq!(
        ctx.record.notes.last().unwrap().1,
        "mission_failure: nothing moved"
    );
    let (st, _) = run("reach: {grasp: middle}", &mut ctx);
    assert_eq!(st, Status::Failure);
    assert!(
        ctx.record
            .notes
            .last()
            .unwrap()
            .1
            .contains("no grasp pair `middle`"),
        "{:?}",
        ctx.record.notes
    );
}

#[test]
fn force_limit_is_eq25_capped_and_refused_before_the_first_frame() {
    let down = Vector3::new(0.0, 0.0, -1.0);
    let cold = context("garbage_box", MissionConfig::default(), false);
    assert!(cold.hand_force_limit_n(Side::Left, down).is_err());

    let uncapped = context(
        "garbage_box",
        MissionConfig {
            force_cap_n: 1e9,
            ..MissionConfig::default()
        },
        true,
    );
    let capped = context("garbage_box", MissionConfig::default(), true);
    for s in Side::BOTH {
        let raw = uncapped.hand_force_limit_n(s, down).unwrap();
        assert!(
            raw.is_finite() && raw > 0.0,
            "{s:?}: raw eq. (25) limit {raw}"
        );
        let c = capped.hand_force_limit_n(s, down).unwrap();
        // The cap is a min: exactly one of the two values, no rounding involved.
        assert_eq!(c, raw.min(20.0), "{s:?}");
    }
    // The two arms mirror each other at a mirrored configuration: same limit to rounding
    // (1e-9 relative covers the float sums of a 30-joint Jacobian product).
    let l = uncapped.hand_force_limit_n(Side::Left, down).unwrap();
    let r = uncapped.hand_force_limit_n(Side::Right, down).unwrap();
    assert!((l - r).abs() <= 1e-9 * l, "left {l} N, right {r} N");
    assert!(
        uncapped
            .hand_force_limit_n(Side::Left, Vector3::zeros())
            .is_err()
    );
}

#[test]
fn tilt_slide_thresholds_are_eq20_corrected() {
    let ctx = context("drawer", MissionConfig::default(), false);
    // (θ_th + θ_mrg) h + x_mrg = (0.175 + 0.025) 0.5 + 0.025 = 0.125 m; exact in binary to 1e-15.
    let th = ctx.tilt_slide_thresholds(0.5).unwrap();
    assert!((th.x_threshold_m - 0.125).abs() < 1e-15, "{th:?}");
    assert_eq!(th.theta_threshold_rad, 0.175);
    assert!(ctx.tilt_slide_thresholds(-0.1).is_err());
}

#[test]
fn hand_pitch_is_the_object_tilt() {
    // Hands on a cupboard tilted forward by β about its front bottom edge's direction (world y):
    // the measured pitch must be β, whatever the inward yaw of the convention (module doc of
    // leaves::geometry). Exact up to rounding of a few rotations, 1e-12.
    let src = std::fs::read_to_string(root().join("objects/cupboard.yaml")).unwrap();
    let om = ObjectModel::from_catalog_yaml(&src, "cupboard").unwrap();
    let pair = om.grasp_pair("high").unwrap().clone();
    for yaw in [0.0, 0.4] {
        let conv = reaching_convention(yaw, 0.0);
        for beta in [-0.1, 0.05, 0.3] {
            let tilted = Isometry3::from_parts(
                om.pose().translation,
                UnitQuaternion::from_axis_angle(&Vector3::y_axis(), beta),
            );
            let h = hand_poses(&tilted, &pair, &conv);
            for (i, (hand, hic)) in h.iter().zip(&conv.hand_in_contact).enumerate() {
                let p = hand_pitch_rad(hand, hic);
                assert!(
                    (p - beta).abs() < 1e-12,
                    "yaw {yaw} beta {beta} hand {i}: {p}"
                );
            }
        }
    }
}

#[test]
fn reaching_convention_mirrors_the_hands() {
    // Mirror in the x-z plane: the right hand's forearm direction is the left's with y negated.
    let c = reaching_convention(0.4, 0.2);
    let fore = |q: &UnitQuaternion<f64>| q * Vector3::new(0.0, 0.0, -1.0);
    let (l, r) = (fore(&c.hand_in_contact[0]), fore(&c.hand_in_contact[1]));
    assert!((l.x - r.x).abs() < 1e-12 && (l.y + r.y).abs() < 1e-12 && (l.z - r.z).abs() < 1e-12);
    // Left forearm points forward, inward (-y) by 0.4 rad, down by 0.2 rad.
    assert!(l.x > 0.0 && l.y < 0.0 && l.z < 0.0, "{l:?}");
    assert!((l.y.atan2(l.x) + 0.4).abs() < 1e-12, "{l:?}");
}
