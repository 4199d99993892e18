//! The project's HRP-2 URDF through the model: joint order, masses, the half-sitting geometry
//! of /work/shared/hrp2/FACTS.md, Jacobians against finite differences, and base estimation.

use haul_behaviors::model::{
    BaseEstimator, FrameId, GRAVITY_M_S2, KinematicState, gravity_torques, integrate_base,
};
use nalgebra::{DVector, Isometry3, Matrix6xX, Translation3, UnitQuaternion, Vector3};

use crate::common::{half_sitting, hrp2};

#[test]
fn joint_order_masses_and_frames() {
    let m = hrp2();
    let mut expected = Vec::new();
    for (prefix, count) in [
        ("RLEG", 6),
        ("LLEG", 6),
        ("CHEST", 2),
        ("HEAD", 2),
        ("RARM", 7),
        ("LARM", 7),
    ] {
        for i in 0..count {
            expected.push(format!("{prefix}_JOINT{i}"));
        }
    }
    assert_eq!(m.joint_names(), expected);
    assert_eq!(m.frame_name(m.root()), Some("BODY"));
    // FACTS.md: 58 kg; the URDF's masses sum to it up to the rounding of 3-digit values.
    assert!(
        (m.total_mass_kg() - 58.0).abs() < 0.01,
        "{}",
        m.total_mass_kg()
    );
    for f in [
        "RLEG_FT",
        "LLEG_FT",
        "RARM_FT",
        "LARM_FT",
        "IMU",
        "RARM_GRASP",
        "LARM_GRASP",
    ] {
        m.frame_id(f).unwrap();
    }
    let knee = &m.joints()[m.joint_index("RLEG_JOINT3").unwrap()];
    assert_eq!(
        (knee.lower, knee.upper, knee.velocity, knee.effort),
        (-0.0349, 2.618, 3.98, 168.0)
    );
}

#[test]
fn half_sitting_geometry_matches_the_published_numbers() {
    let m = hrp2();
    let q = half_sitting(&m);
    let mut est = BaseEstimator::new(m.clone(), "IMU", ["LLEG_FT", "RLEG_FT"]).unwrap();
    let base = est.start(&q, &UnitQuaternion::identity()).unwrap();
    // FACTS.md: waist height 0.648702 m at half-sitting. The joint angles are given to 1e-4 rad;
    // that moves the 0.3 m thigh and shank ends by 0.3 * 1e-4 * (1 + 1) ~ 6e-5 m.
    assert!(
        (base.translation.z - 0.648702).abs() < 1e-4,
        "waist z {}",
        base.translation.z
    );
    // Closed form of the same chain: thigh at 0.4538 rad forward, shank at 0.4189 rad back,
    // sole 0.105 m under the ankle; the waist sits behind the ankles by the difference.
    let (t, k) = (0.4538_f64, 0.4189_f64);
    let z = 0.105 + 0.3 * t.cos() + 0.3 * k.cos();
    let x = -(0.3 * t.sin() - 0.3 * k.sin());
    // One chain of ~8 products of unit-scale numbers: round-off ~1e-15.
    assert!((base.translation.z - z).abs() < 1e-12 && (base.translation.x - x).abs() < 1e-12);
    assert!(base.translation.y.abs() < 1e-12);
    let mut s = KinematicState::new(m.clone());
    s.update(&base, &q).unwrap();
    let lf = s.pose_of("LLEG_FT").unwrap();
    let rf = s.pose_of("RLEG_FT").unwrap();
    // Ankle spacing y = +-0.095 m (FACTS.md), the soles on the floor and flat: the pitch
    // angles sum to -0.4538 + 0.8727 - 0.4189 = 0.
    assert!((lf.translation.y - 0.095).abs() < 1e-9 && (rf.translation.y + 0.095).abs() < 1e-9);
    assert!(lf.translation.z.abs() < 1e-9 && rf.translation.z.abs() < 1e-9);
    assert!(lf.rotation.angle() < 1e-12 && rf.rotation.angle() < 1e-12);
    println!("half-sitting CoM {:?}", s.com());
}

#[test]
fn hrp2_jacobians_match_finite_differences() {
    // Central differences, h = 1e-6: truncation h^2/6 |f'''| < 1e-12 for a 1.5 m robot, round-off
    // eps * 2 m / h ~ 4e-10; 1e-8 leaves a 25x margin (see model_kinematics.rs).
    let m = hrp2();
    let mut q = half_sitting(&m);
    for (i, v) in q.iter_mut().enumerate() {
        *v += 0.05 * ((i as f64) * 0.7).sin();
    }
    let base = Isometry3::from_parts(
        Translation3::new(0.1, -0.05, 0.64),
        UnitQuaternion::from_euler_angles(0.05, 0.1, -0.3),
    );
    let mut s = KinematicState::new(m.clone());
    s.update(&base, &q).unwrap();
    let h = 1e-6;
    let frames: Vec<FrameId> = [
        "RARM_GRASP",
        "LARM_GRASP",
        "RLEG_FT",
        "LLEG_FT",
        "IMU",
        "HEAD_LINK1",
    ]
    .iter()
    .map(|f| m.frame_id(f).unwrap())
    .collect();
    let jacs: Vec<Matrix6xX<f64>> = frames
        .iter()
        .map(|&f| s.frame_jacobian(f).unwrap())
        .collect();
    let jc = s.com_jacobian().clone();
    let mut probe = KinematicState::new(m.clone());
    let eval = |probe: &mut KinematicState, d: &DVector<f64>| {
        let b = integrate_base(
            &base,
            &Vector3::new(d[0], d[1], d[2]),
            &Vector3::new(d[3], d[4], d[5]),
            1.0,
        );
        let qd: Vec<f64> = q.iter().enumerate().map(|(i, v)| v + d[6 + i]).collect();
        probe.update(&b, &qd).unwrap();
    };
    for k in 0..m.nv() {
        let mut d = DVector::zeros(m.nv());
        d[k] = h;
        eval(&mut probe, &d);
        let plus: Vec<Isometry3<f64>> = frames
            .iter()
            .map(|&f| probe.frame_pose(f).unwrap())
            .collect();
        let cp = probe.com();
        eval(&mut probe, &(-d));
        let minus: Vec<Isometry3<f64>> = frames
            .iter()
            .map(|&f| probe.frame_pose(f).unwrap())
            .collect();
        let cm = probe.com();
        for (fi, j) in jacs.iter().enumerate() {
            let lin = (plus[fi].translation.vector - minus[fi].translation.vector) / (2.0 * h);
            let ang = (plus[fi].rotation * minus[fi].rotation.inverse()).scaled_axis() / (2.0 * h);
            let err = (j.fixed_view::<3, 1>(0, k) - lin)
                .norm()
                .max((j.fixed_view::<3, 1>(3, k) - ang).norm());
            assert!(err < 1e-8, "frame {fi} column {k}: error {err:e}");
        }
        let errc = (jc.column(k) - (cp - cm) / (2.0 * h)).norm();
        assert!(errc < 1e-8, "CoM column {k}: error {errc:e}");
    }
}

#[test]
fn arm_gravity_torques_with_torso_fixed() {
    // Arms hanging straight down (q = 0): every arm CoM is on the shoulder-pitch axis's
    // vertical, so the pitch torque vanishes. Arm pitched forward by 90 deg: the shoulder
    // holds (arm mass) x g x (its CoM distance from the shoulder).
    let m = hrp2();
    let mut s = KinematicState::new(m.clone());
    let mut q = vec![0.0; m.dof()];
    s.update(&Isometry3::identity(), &q).unwrap();
    let tau = gravity_torques(&s, &[m.root()]).unwrap();
    let sp = m.joint_index("RARM_JOINT0").unwrap();
    let arm = m.frame_id("RARM_LINK0").unwrap();
    let (_, c0) = s.subtree_mass_com(arm).unwrap();
    let (axis, o) = s.joint_axis_world(sp).unwrap();
    // tau = -a . ((c - o) x m g): zero when (c - o) has no x component (y axis, z gravity).
    let expect0 = -axis.dot(&((c0 - o).cross(&Vector3::new(0.0, 0.0, -GRAVITY_M_S2))))
        * s.subtree_mass_com(arm).unwrap().0;
    assert!((tau[sp] - expect0).abs() < 1e-12);
    q[sp] = -std::f64::consts::FRAC_PI_2;
    s.update(&Isometry3::identity(), &q).unwrap();
    let tau = gravity_torques(&s, &[m.root()]).unwrap();
    let (m_arm, c) = s.subtree_mass_com(arm).unwrap();
    let lever = c.x - o.x;
    assert!(lever > 0.1, "arm CoM {lever} m in front of the shoulder");
    // Rotating -90 deg about y brings the arm forward; gravity then pitches it down (+y), and
    // the motor holds with -m g x.
    assert!(
        (tau[sp] + m_arm * GRAVITY_M_S2 * lever).abs() < 1e-9,
        "{} vs {}",
        tau[sp],
        -m_arm * GRAVITY_M_S2 * lever
    );
}

#[test]
fn base_estimator_recovers_a_consistent_pose() {
    let m = hrp2();
    let mut s = KinematicState::new(m.clone());
    let q0 = half_sitting(&m);
    let mut est = BaseEstimator::new(m.clone(), "IMU", ["LLEG_FT", "RLEG_FT"]).unwrap();
    let base0 = est.start(&q0, &UnitQuaternion::identity()).unwrap();
    s.update(&base0, &q0).unwrap();
    let left_foot = s.pose_of("LLEG_FT").unwrap();
    // New joint angles with the left foot still where it was (single support): the true base
    // is placed so the left sole stays put; the IMU reads the true chest orientation.
    let mut q1 = q0.clone();
    for (i, v) in q1.iter_mut().enumerate() {
        *v += 0.08 * ((i as f64) * 1.3).cos();
    }
    s.update(&Isometry3::identity(), &q1).unwrap();
    let foot_in_base = s.pose_of("LLEG_FT").unwrap();
    let true_base = left_foot * foot_in_base.inverse();
    s.update(&true_base, &q1).unwrap();
    let imu = s.pose_of("IMU").unwrap().rotation;
    let got = est.update(&q1, &imu, [true, false]).unwrap();
    // Two chains of ~15 rigid transforms: round-off ~1e-15 each.
    assert!((got.translation.vector - true_base.translation.vector).norm() < 1e-12);
    assert!(got.rotation.angle_to(&true_base.rotation) < 1e-12);
    // Both feet supporting while the estimate is consistent: still exact.
    let both = est
        .update(&q0, &UnitQuaternion::identity(), [true, true])
        .unwrap();
    assert!((both.translation.vector - base0.translation.vector).norm() < 1e-12);
    assert!(
        est.update(&q0, &UnitQuaternion::identity(), [false, false])
            .is_err()
    );
}
