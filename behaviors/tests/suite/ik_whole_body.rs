//! Whole-body IK on the project's HRP-2: reachable hand targets are reached within 1 mm and
//! 0.01 rad (the numbers) with the feet fixed and the CoM held over the support
//! polygon, inside the joint limits; an out-of-reach target is reported; one step respects the
//! velocity limits; a target beyond upright reach is met by leaning the chest; the waist stays
//! upright and facing the feet where the hands do not need it otherwise.

use std::sync::Arc;

use haul_behaviors::control::whole_body_ik::{
    HandTarget, IkConfig, IkError, IkTargets, WholeBodyIk,
};
use haul_behaviors::model::{BaseEstimator, KinematicState, RobotModel};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector2, Vector3};

use crate::common::{half_sitting, hrp2};

/// The robot standing at half-sitting on the world origin, and the IK started there.
fn standing() -> (Arc<RobotModel>, WholeBodyIk, [Isometry3<f64>; 2]) {
    let m = hrp2();
    let q = half_sitting(&m);
    let mut est = BaseEstimator::new(m.clone(), "IMU", ["LLEG_FT", "RLEG_FT"]).unwrap();
    let base = est.start(&q, &UnitQuaternion::identity()).unwrap();
    let mut ik = WholeBodyIk::new(m.clone(), IkConfig::hrp2()).unwrap();
    ik.reset(&base, &q).unwrap();
    let feet = [
        ik.kinematics().pose_of("LLEG_FT").unwrap(),
        ik.kinematics().pose_of("RLEG_FT").unwrap(),
    ];
    (m, ik, feet)
}

/// Half the distance between the hands. The shoulders are at y = +-0.28 m and the shoulder roll
/// stops at 0.1745 rad inward, so with the forearms pointing forward the hands cannot come much
/// closer than y = +-0.21 m (measured: +-0.20 m stays 1 cm short): +-0.25 m is a reachable
/// grasp width for a large object.
const HALF_WIDTH_M: f64 = 0.25;

/// Hands at (x, +-y, z) with the forearm pointing forward and the palms facing inward: the
/// grasp frame rotated -90 deg about y (its z axis, along the forearm, points backward; its y
/// axis, the palm normal of the right hand, stays on +y).
fn hands_at(x: f64, y: f64, z: f64) -> [Option<HandTarget>; 2] {
    let r = UnitQuaternion::from_euler_angles(0.0, -std::f64::consts::FRAC_PI_2, 0.0);
    let pose = |y: f64| Isometry3::from_parts(Translation3::new(x, y, z), r);
    [
        Some(HandTarget::new(pose(y))),
        Some(HandTarget::new(pose(-y))),
    ]
}

/// CoM target: the middle of the double-support polygon. Per foot x spans [-0.08, 0.11] m
/// about the ankle (FACTS.md, conservative polygon), so its middle is x = 0.015 m.
const COM_XY: [f64; 2] = [0.015, 0.0];

/// Independent check of a solution: fresh forward kinematics, targets, limits, polygon.
fn check_solution(m: &Arc<RobotModel>, ik: &WholeBodyIk, t: &IkTargets) {
    let (base, q) = ik.theta_all();
    let mut s = KinematicState::new(m.clone());
    s.update(&base, q).unwrap();
    for (side, frame) in ["LARM_GRASP", "RARM_GRASP"].iter().enumerate() {
        let p = s.pose_of(frame).unwrap();
        let target = t.hands[side].unwrap().pose;
        let dp = (p.translation.vector - target.translation.vector).norm();
        let da = p.rotation.angle_to(&target.rotation);
        assert!(dp < 1e-3 && da < 1e-2, "{frame}: {dp} m, {da} rad");
    }
    for (side, frame) in ["LLEG_FT", "RLEG_FT"].iter().enumerate() {
        let p = s.pose_of(frame).unwrap();
        let dp = (p.translation.vector - t.feet[side].translation.vector).norm();
        let da = p.rotation.angle_to(&t.feet[side].rotation);
        assert!(dp < 1e-3 && da < 1e-2, "{frame} moved: {dp} m, {da} rad");
    }
    // Over the support polygon: inside the rectangle spanned by the two feet's conservative
    // polygons, x in [-0.08, 0.11], y in [-0.095 - 0.045, 0.095 + 0.045].
    let c = s.com();
    assert!(c.x > -0.08 && c.x < 0.11 && c.y.abs() < 0.14, "CoM {c}");
    assert!(
        (Vector2::new(c.x, c.y) - Vector2::from(COM_XY)).norm() < 1e-3,
        "CoM {c}"
    );
    for (i, j) in m.joints().iter().enumerate() {
        assert!(
            q[i] >= j.lower && q[i] <= j.upper,
            "{} = {} outside [{}, {}]",
            j.name,
            q[i],
            j.lower,
            j.upper
        );
    }
}

#[test]
fn reaches_both_hands_in_front_of_the_waist() {
    let (m, mut ik, feet) = standing();
    let t = IkTargets {
        hands: hands_at(0.35, HALF_WIDTH_M, 0.75),
        feet,
        com_xy_m: Vector2::from(COM_XY),
    };
    // dt = 0.01 s: joints move at most v_max * 0.01 ~ 0.02-0.09 rad per step.
    let report = ik.solve_to_convergence(&t, 0.01, 3000).expect("reachable");
    println!("front target: {report:?}");
    check_solution(&m, &ik, &t);
}

#[test]
fn reaches_a_low_target_by_bending_the_legs() {
    let (m, mut ik, feet) = standing();
    let base0 = ik.theta_all().0;
    let t = IkTargets {
        hands: hands_at(0.35, HALF_WIDTH_M, 0.45),
        feet,
        com_xy_m: Vector2::from(COM_XY),
    };
    let report = ik.solve_to_convergence(&t, 0.01, 5000).expect("reachable");
    println!("low target: {report:?}");
    check_solution(&m, &ik, &t);
    let (base, q) = ik.theta_all();
    let knee = q[m.joint_index("RLEG_JOINT3").unwrap()];
    // The shoulder (~1.18 m up) is 0.79 m from the target, the arm reaches 0.67 m: the waist
    // must come down.
    assert!(
        base.translation.z < base0.translation.z - 0.05,
        "waist at {}",
        base.translation.z
    );
    assert!(knee > 0.8727, "knee {knee}");
}

#[test]
fn an_out_of_reach_target_is_reported_with_its_residual() {
    let (m, mut ik, feet) = standing();
    let t = IkTargets {
        hands: hands_at(1.5, HALF_WIDTH_M, 0.9),
        feet,
        com_xy_m: Vector2::from(COM_XY),
    };
    match ik.solve_to_convergence(&t, 0.01, 3000) {
        Err(IkError::Unreachable { report }) => {
            let (lin, _) = report.hands[0].unwrap();
            // 1.5 m ahead, the arm (0.67 m) plus a waist that must keep the CoM over the
            // feet cannot come within 0.4 m.
            assert!(lin > 0.4, "residual {lin}");
            // Balance and contacts hold even so: feet within 1 mm, CoM on target.
            assert!(
                report.feet.iter().all(|f| f.0 < 1e-3 && f.1 < 1e-2),
                "{report:?}"
            );
            assert!(report.com_m < 1e-3, "{report:?}");
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
    let (_, q) = ik.theta_all();
    for (i, j) in m.joints().iter().enumerate() {
        assert!(
            q[i] >= j.lower && q[i] <= j.upper,
            "{} outside its limits",
            j.name
        );
    }
    // The preview of the same request leaves the solver untouched.
    let before = ik.theta_all().1.to_vec();
    assert!(ik.preview(&t, 0.01, 500).is_err());
    assert_eq!(ik.theta_all().1, &before[..]);
}

#[test]
fn one_step_respects_joint_velocity_limits() {
    let (m, mut ik, feet) = standing();
    let t = IkTargets {
        hands: hands_at(0.35, HALF_WIDTH_M, 0.45),
        feet,
        com_xy_m: Vector2::from(COM_XY),
    };
    let dt = 0.002;
    for _ in 0..20 {
        let q0 = ik.theta_all().1.to_vec();
        let r = ik.step(&t, dt).unwrap();
        let q1 = ik.theta_all().1;
        for (i, j) in m.joints().iter().enumerate() {
            // The step is scaled to v_max * dt exactly; 1e-12 covers the division's round-off.
            assert!(
                (q1[i] - q0[i]).abs() <= j.velocity * dt * (1.0 + 1e-12),
                "{} moved too fast",
                j.name
            );
        }
        assert!(r.velocity_scale >= 1.0);
    }
}

#[test]
fn incremental_steps_at_the_control_period_converge() {
    // The controller's use: one step per 2 ms period. The largest joint excursion to the front
    // target is about 1.5 rad (shoulder pitch) at 4.17 rad/s, and the elbow's 1.2 rad at
    // 2.24 rad/s takes 0.54 s; 1.5 s of periods (750 steps) leaves room for the Gauss-Newton
    // tail.
    let (m, mut ik, feet) = standing();
    let t = IkTargets {
        hands: hands_at(0.35, HALF_WIDTH_M, 0.75),
        feet,
        com_xy_m: Vector2::from(COM_XY),
    };
    for _ in 0..750 {
        ik.step(&t, 0.002).unwrap();
    }
    check_solution(&m, &ik, &t);
}

#[test]
fn follows_a_lifted_foot_with_the_com_over_the_other() {
    // A foot-trajectory sample: right sole 5 cm up and 5 cm forward, the CoM over the left
    // ankle (y = +0.095 m, the middle of its polygon in x), hands free (no target).
    let (m, mut ik, feet) = standing();
    let mut lifted = feet;
    lifted[1].translation.vector += Vector3::new(0.05, 0.0, 0.05);
    let t = IkTargets {
        hands: [None, None],
        feet: lifted,
        com_xy_m: Vector2::new(COM_XY[0], 0.095),
    };
    let report = ik.solve_to_convergence(&t, 0.01, 3000).expect("reachable");
    assert!(report.hands == [None, None]);
    let (base, q) = ik.theta_all();
    let mut s = KinematicState::new(m.clone());
    s.update(&base, q).unwrap();
    for (side, frame) in ["LLEG_FT", "RLEG_FT"].iter().enumerate() {
        let p = s.pose_of(frame).unwrap();
        let dp = (p.translation.vector - t.feet[side].translation.vector).norm();
        assert!(
            dp < 1e-3 && p.rotation.angle_to(&t.feet[side].rotation) < 1e-2,
            "{frame}"
        );
    }
    let c = s.com();
    assert!(
        (c.x - COM_XY[0]).abs() < 1e-3 && (c.y - 0.095).abs() < 1e-3,
        "CoM {c}"
    );
    for (i, j) in m.joints().iter().enumerate() {
        assert!(
            q[i] >= j.lower && q[i] <= j.upper,
            "{} outside its limits",
            j.name
        );
    }
}

#[test]
fn bad_targets_are_errors() {
    let (_, mut ik, feet) = standing();
    let mut t = IkTargets {
        hands: hands_at(0.35, HALF_WIDTH_M, 0.75),
        feet,
        com_xy_m: Vector2::new(f64::NAN, 0.0),
    };
    assert!(matches!(ik.step(&t, 0.002), Err(IkError::BadInput { .. })));
    t.com_xy_m = Vector2::from(COM_XY);
    assert!(matches!(ik.step(&t, 0.0), Err(IkError::BadInput { .. })));
    assert!(matches!(
        ik.reset(&Isometry3::identity(), &[0.0; 3]),
        Err(IkError::Model(_))
    ));
    let mut cfg = IkConfig::hrp2();
    cfg.chest_frame = "NO_SUCH_LINK".into();
    assert!(matches!(
        WholeBodyIk::new(hrp2(), cfg),
        Err(IkError::Model(_))
    ));
}

/// The IK started at half-sitting with `config`.
fn standing_with(config: IkConfig) -> WholeBodyIk {
    let (m, ik0, _) = standing();
    let (base, q) = ik0.theta_all();
    let mut ik = WholeBodyIk::new(m, config).unwrap();
    ik.reset(&base, q).unwrap();
    ik
}

#[test]
fn a_hand_beyond_upright_reach_is_reached_by_leaning_the_chest() {
    // Both hands 0.65 m ahead at 1.0 m: with the chest held upright (weight 1, no lean allowed,
    // the solver before) they stay 1.5 cm short; the default lets the chest lean up to
    // 0.25 rad, and the targets are met within 1 mm, the feet and the CoM held.
    let (m, _, feet) = standing();
    let t = IkTargets {
        hands: hands_at(0.65, HALF_WIDTH_M, 1.0),
        feet,
        com_xy_m: Vector2::from(COM_XY),
    };
    let mut ik = standing_with(IkConfig::hrp2());
    let report = ik
        .solve_to_convergence(&t, 0.01, 3000)
        .expect("reachable leaning");
    check_solution(&m, &ik, &t);
    assert!(
        report.chest_tilt_rad > 0.05 && report.chest_tilt_rad <= 0.25,
        "chest tilt {} rad",
        report.chest_tilt_rad
    );
    let upright = IkConfig {
        chest_weight: 1.0,
        max_chest_tilt_rad: 0.0,
        ..IkConfig::hrp2()
    };
    match standing_with(upright).solve_to_convergence(&t, 0.01, 3000) {
        Err(IkError::Unreachable { report }) => {
            let (lin, _) = report.hands[0].unwrap();
            assert!(lin > 0.01, "upright residual {lin} m");
        }
        other => panic!("upright, expected Unreachable, got {other:?}"),
    }
}

#[test]
fn the_waist_stays_upright_and_facing_the_feet_where_the_hands_do_not_need_it() {
    // The hands go 0.12 m to the left and 0.45 m ahead, then back to the middle, 3 s each at
    // the 1 ms control period. The waist's posture rows keep it upright and facing the feet
    // throughout (within 0.025 rad on the side, 0.01 rad back in the middle). Without them
    // (weight 0) the same motion is met by turning the waist 0.49 rad, and back in the middle
    // it stays pitched by 0.32 rad: a drift in the hands' null space, which the controller
    // met during pivots (0.5 rad of waist yaw, measured).
    let (_, _, feet) = standing();
    let hands = |dy: f64, x: f64| {
        let mut h = hands_at(x, HALF_WIDTH_M, 0.9);
        for t in h.iter_mut().flatten() {
            t.pose.translation.y += dy;
        }
        h
    };
    let side = IkTargets {
        hands: hands(0.12, 0.45),
        feet,
        com_xy_m: Vector2::from(COM_XY),
    };
    let middle = IkTargets {
        hands: hands(0.0, 0.35),
        ..side
    };
    let run = |weight: f64| {
        let mut ik = standing_with(IkConfig {
            posture_weight: weight,
            ..IkConfig::hrp2()
        });
        for _ in 0..3000 {
            ik.step(&side, 0.001).unwrap();
        }
        let on_side = ik.theta_all().0.rotation.euler_angles();
        let mut report = None;
        for _ in 0..3000 {
            report = Some(ik.step(&middle, 0.001).unwrap());
        }
        let back = ik.theta_all().0.rotation.euler_angles();
        (on_side, back, report.unwrap())
    };
    let max = |(r, p, y): (f64, f64, f64)| r.abs().max(p.abs()).max(y.abs());
    let (on_side, back, report) = run(IkConfig::hrp2().posture_weight);
    assert!(max(on_side) < 0.025, "waist rpy on the side {on_side:?}");
    assert!(max(back) < 0.01, "waist rpy back in the middle {back:?}");
    assert!(
        report
            .hands
            .iter()
            .flatten()
            .all(|h| h.0 < 1e-3 && h.1 < 1e-2),
        "{report:?}"
    );
    let (on_side, back, _) = run(0.0);
    println!("without the posture rows: waist rpy {on_side:?} on the side, {back:?} back");
    assert!(max(on_side) > 0.2 && max(back) > 0.2, "no drift to show");
}

#[test]
fn the_hip_and_chest_yaws_turn_no_faster_than_their_speed_limits() {
    // Both hands jump 0.12 m to the side, 0.45 m ahead: beyond what the arms reach from a
    // waist facing the feet, so the step hands part of the error to the yaw joints (the
    // posture rows off, so that only the hands ask). At their rated speeds (3.54 and 4.4
    // rad/s) the full-step solve turns them faster than 1 rad/s; with the default
    // `speed_limits` none of them turns faster than 1 rad/s in any 1 ms step, and the hands
    // still get there.
    let (m, _, feet) = standing();
    let mut hands = hands_at(0.45, HALF_WIDTH_M, 0.9);
    for t in hands.iter_mut().flatten() {
        t.pose.translation.y += 0.12;
    }
    let t = IkTargets {
        hands,
        feet,
        com_xy_m: Vector2::from(COM_XY),
    };
    let yaws = ["LLEG_JOINT0", "RLEG_JOINT0", "CHEST_JOINT0"].map(|j| m.joint_index(j).unwrap());
    let run = |config: IkConfig| {
        let mut ik = standing_with(IkConfig {
            posture_weight: 0.0,
            ..config
        });
        let mut fastest: f64 = 0.0;
        let mut report = None;
        for _ in 0..3000 {
            let before = ik.theta_all().1.to_vec();
            report = Some(ik.step(&t, 0.001).unwrap());
            let q = ik.theta_all().1;
            for &j in &yaws {
                fastest = fastest.max((q[j] - before[j]).abs() / 0.001);
            }
        }
        (fastest, report.unwrap())
    };
    let (rated, _) = run(IkConfig {
        speed_limits: Vec::new(),
        ..IkConfig::hrp2()
    });
    let (capped, report) = run(IkConfig::hrp2());
    println!("fastest yaw: {rated:.2} rad/s at the rated speeds, {capped:.3} rad/s capped");
    assert!(
        rated > 1.5,
        "the step did not need fast yaws: {rated} rad/s"
    );
    assert!(capped <= 1.0 + 1e-9, "a yaw turned at {capped} rad/s");
    assert!(
        report.hands.iter().flatten().all(|h| h.0 < 1e-3),
        "{report:?}"
    );
}

#[test]
fn walking_keeps_the_knees_bent_where_the_hands_would_straighten_them() {
    // The hands rise to 1.3 m, 0.3 m ahead (forearms forward), 3 s at the 1 ms period, with
    // the waist height held as a walk holds it. The waist's height row is weak (the posture
    // weight), so without walking bounds the hands get there by standing up: the knees
    // straighten to 0.05 rad, near their -0.035 rad stop. With the default bounds they stop
    // at 0.3 rad of flexion and the hands get there as closely by leaning the chest further
    // (measured: 0.244 against 0.224 rad). Outside a walk the same motion straightens them as
    // before.
    let (m, _, feet) = standing();
    let t = IkTargets {
        hands: hands_at(0.3, HALF_WIDTH_M, 1.3),
        feet,
        com_xy_m: Vector2::from(COM_XY),
    };
    let knees = [
        m.joint_index("LLEG_JOINT3").unwrap(),
        m.joint_index("RLEG_JOINT3").unwrap(),
    ];
    let run = |config: IkConfig, walking: bool| {
        let mut ik = standing_with(config);
        ik.hold_waist_height(walking);
        let mut least = f64::INFINITY;
        let mut report = None;
        for _ in 0..3000 {
            report = Some(ik.step(&t, 0.001).unwrap());
            let q = ik.theta_all().1;
            least = least.min(q[knees[0]]).min(q[knees[1]]);
        }
        (least, report.unwrap())
    };
    let (free, free_report) = run(
        IkConfig {
            walking_lower_bounds: Vec::new(),
            ..IkConfig::hrp2()
        },
        true,
    );
    println!("without walking bounds: knees down to {free} rad, {free_report:?}");
    assert!(
        free < 0.15,
        "the hands did not need straight knees: {free} rad"
    );
    let (bounded, report) = run(IkConfig::hrp2(), true);
    println!("with them: knees down to {bounded} rad, {report:?}");
    assert!(bounded >= 0.3 - 1e-12, "knee at {bounded} rad");
    assert!(
        report.hands.iter().flatten().all(|h| h.0 < 2e-3),
        "{report:?}"
    );
    assert!(
        report.chest_tilt_rad > free_report.chest_tilt_rad,
        "{report:?}"
    );
    let (standing_still, _) = run(IkConfig::hrp2(), false);
    assert!(
        standing_still < 0.15,
        "not walking: knees at {standing_still} rad"
    );
}

#[test]
fn a_speed_limit_must_be_positive_and_name_a_joint() {
    let with = |limits: Vec<(String, f64)>| {
        WholeBodyIk::new(
            hrp2(),
            IkConfig {
                speed_limits: limits,
                ..IkConfig::hrp2()
            },
        )
    };
    for bad in [0.0, -1.0, f64::NAN] {
        match with(vec![("CHEST_JOINT0".into(), bad)]) {
            Err(IkError::BadInput { what }) => assert!(
                what.contains("speed_limits: CHEST_JOINT0") && what.contains("must be positive"),
                "{what}"
            ),
            other => panic!("{bad}: {:?}", other.map(|_| ())),
        }
    }
    assert!(with(vec![("CHEST_JOINT9".into(), 1.0)]).is_err());
    assert!(with(vec![("CHEST_JOINT0".into(), 0.5)]).is_ok());
}
