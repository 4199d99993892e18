//! The wrist sensors read a held 5 kg mass within 2 % (issue 5), with torques consistent with the
//! load's lever arm within 5 %; release drops the reading to zero.

use crate::common;
use haul_sim::{GripCommand, ObjectSource, World};
use nalgebra::Vector3;

#[test]
fn held_five_kilograms_reads_its_weight() {
    let mut cfg = common::config();
    cfg.object = Some(ObjectSource::Spec(Box::new(common::test_box(5.0))));
    cfg.hold_object_at_start = true;
    let mut world = World::new(cfg).expect("world");
    let q = world.initial_q_rad();
    common::hold(&mut world, &q, 1.5, 0.0, [GripCommand::Grasp; 2]);
    assert_eq!(world.held(), [true, true]);
    // Average 0.5 s of readings: the statics hold for the mean, while the load still sways a
    // little (a 0.2 m/s^2 sway of 5 kg is 1 N at any instant).
    let mut f = Vector3::zeros();
    let mut t = Vector3::zeros();
    let n = 500;
    for _ in 0..n {
        common::hold(&mut world, &q, 0.001, 0.0, [GripCommand::Keep; 2]);
        let s = world.sensors();
        assert_eq!(s.holding, [true, true]);
        let obj = world.ground_truth().object.expect("object");
        assert!(obj.floor.points == 0, "held clear of the floor");
        // Both wrist wrenches in the world, torques about the object's CoM.
        let com = obj.pose * nalgebra::Point3::new(0.0, 0.0, 0.15);
        for (w, name) in s.wrist.iter().zip(["LARM_FT", "RARM_FT"]) {
            let pose = world.frame_pose(name).expect("sensor frame");
            let fw = pose.rotation * w.force_n;
            f += fw / n as f64;
            t += (pose.rotation * w.torque_nm + (pose.translation.vector - com.coords).cross(&fw))
                / n as f64;
        }
    }
    let weight = 5.0 * haul_sim::world::GRAVITY_M_S2;
    eprintln!(
        "held 5 kg: mean wrist force {f:?} N (weight {weight:.3} N), torque about CoM {t:?} N m"
    );
    // Statics of the held load: the hands carry its weight, -m g on z (robot_io sign: the load
    // pulls the hand down). 2 % (issue 5).
    assert!(
        (f.z + weight).abs() < 0.02 * weight,
        "sum of wrist forces {f:?}, weight {weight}"
    );
    assert!(f.xy().norm() < 0.02 * weight, "horizontal residual {f:?}");
    // The weight acts through the CoM, so the wrenches' torque about it vanishes; 5 % of the
    // torque scale m g * (half the hand spacing, 0.15 m) bounds what remains.
    assert!(
        t.norm() < 0.05 * weight * 0.15,
        "torque about the CoM {t:?}"
    );

    // Release, then spread the arms (shoulder rolls 0.3 rad outwards over 0.3 s): the load falls
    // clear of the hands (0.5 m: 0.32 s), which then read zero again.
    let names = world.joint_names();
    let roll = |n: &str| names.iter().position(|x| x == n).expect("joint");
    let (l, r) = (roll("LARM_JOINT1"), roll("RARM_JOINT1"));
    common::hold(&mut world, &q, 0.001, 0.0, [GripCommand::Release; 2]);
    assert_eq!(world.sensors().holding, [false, false]);
    for k in 1..=300 {
        let mut qk = q.clone();
        qk[l] += 0.3 * k as f64 / 300.0;
        qk[r] -= 0.3 * k as f64 / 300.0;
        common::hold(&mut world, &qk, 0.001, 0.0, [GripCommand::Keep; 2]);
    }
    let mut open = q.clone();
    open[l] += 0.3;
    open[r] -= 0.3;
    common::hold(&mut world, &open, 0.7, 0.0, [GripCommand::Keep; 2]);
    let obj = world.ground_truth().object.expect("object");
    assert!(obj.floor.points > 0, "the released load is on the floor");
    let s = world.sensors();
    assert_eq!(s.holding, [false, false]);
    for w in &s.wrist {
        assert!(
            w.force_n.norm() < 1.0,
            "released hand reads {:?}",
            w.force_n
        );
    }
}
