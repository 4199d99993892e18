//! The IK's feet on the base estimate (`gait::feet_on_estimate`): a supporting foot goes where
//! it is measured, rate-limited; a swinging foot starts where it lifted off and lands on the
//! plan's footstep.

use haul_behaviors::control::gait::FeetOnEstimate;
use haul_behaviors::robot_io::Side;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

fn foot(x: f64, y: f64, yaw: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(x, y, 0.0),
        UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
    )
}

const DT: f64 = 0.001;

#[test]
fn feet_measured_where_the_plan_put_them_stay_on_the_plan() {
    let f = FeetOnEstimate::new(false);
    assert!(
        !f.on,
        "off is off (the controller then uses the plan's feet)"
    );
    let mut f = FeetOnEstimate::new(true);
    let plan = [foot(0.3, 0.095, 0.2), foot(0.3, -0.095, 0.2)];
    for _ in 0..100 {
        let out = f.apply(&plan, &[Some(plan[0]), Some(plan[1])], None, DT);
        for i in 0..2 {
            assert!((out[i].translation.vector - plan[i].translation.vector).norm() < 1e-12);
            assert!((out[i].rotation.inverse() * plan[i].rotation).angle() < 1e-12);
        }
    }
}

#[test]
fn a_supporting_foot_moves_onto_its_anchor_at_the_rate_limit() {
    let mut f = FeetOnEstimate::new(true);
    let plan = [foot(1.0, 0.095, 0.0), foot(1.0, -0.095, 0.0)];
    // The left foot landed 5 mm short and 2 degrees turned.
    let anchor = foot(0.995, 0.095, 2f64.to_radians());
    let anchors = [Some(anchor), Some(plan[1])];
    let first = f.apply(&plan, &anchors, None, DT);
    // One period moves at most 0.05 m/s x 1 ms = 0.05 mm and turns 0.5 mrad.
    let moved = (first[0].translation.vector - plan[0].translation.vector).norm();
    assert!((moved - 0.05e-3).abs() < 1e-9, "moved {moved} m");
    let turned = (plan[0].rotation.inverse() * first[0].rotation).angle();
    assert!((turned - 0.5e-3).abs() < 1e-9, "turned {turned} rad");
    assert_eq!(first[1], plan[1], "a foot on its plan stays");
    // 5 mm at 0.05 m/s and 35 mrad at 0.5 rad/s: there within 0.1 s.
    let mut out = first;
    for _ in 0..99 {
        out = f.apply(&plan, &anchors, None, DT);
    }
    let err = (out[0].translation.vector - anchor.translation.vector).norm();
    let turn = (out[0].rotation.inverse() * anchor.rotation).angle();
    assert!(
        err < 1e-9 && turn < 1e-9,
        "{err} m, {turn} rad from the anchor"
    );
}

#[test]
fn a_swinging_foot_lifts_off_where_it_stood_and_lands_on_the_plan() {
    let mut f = FeetOnEstimate::new(true);
    let stand = [foot(0.0, 0.095, 0.0), foot(0.0, -0.095, 0.0)];
    // The left foot stands 4 mm to the side of its plan, 1 degree turned: taken in first.
    let anchor = foot(0.0, 0.099, 1f64.to_radians());
    for _ in 0..200 {
        f.apply(&stand, &[Some(anchor), Some(stand[1])], None, DT);
    }
    // Lift-off: the plan's swing starts at the plan's footstep; the IK's foot starts at the
    // anchor.
    let at_lift = f.apply(&stand, &[None, Some(stand[1])], Some((Side::Left, 0.0)), DT);
    assert!((at_lift[0].translation.vector - anchor.translation.vector).norm() < 1e-9);
    // A 0.6 s swing to 0.2 m ahead: the offset fades along the minimum-jerk profile (half at
    // mid-swing; its fastest, 1.875 x 4 mm / 0.6 s = 12.5 mm/s, is within the rate limit).
    let target = foot(0.2, 0.095, 0.0);
    let n = 600;
    let mut out = at_lift;
    for k in 1..=n {
        let s = k as f64 / n as f64;
        let plan = [
            Isometry3::from_parts(
                Translation3::from(
                    stand[0].translation.vector * (1.0 - s) + target.translation.vector * s,
                ),
                UnitQuaternion::identity(),
            ),
            stand[1],
        ];
        out = f.apply(&plan, &[None, Some(stand[1])], Some((Side::Left, s)), DT);
        if k == n / 2 {
            let off = plan[0].inverse() * out[0];
            assert!(
                (off.translation.vector - Vector3::new(0.0, 0.002, 0.0)).norm() < 1e-9,
                "offset mid-swing {:?}",
                off.translation.vector
            );
            let turn = off.rotation.angle();
            assert!(
                (turn - 0.5f64.to_radians()).abs() < 1e-9,
                "turn mid-swing {turn}"
            );
        }
    }
    // Landing: on the plan's footstep.
    assert!((out[0].translation.vector - target.translation.vector).norm() < 1e-9);
    assert!((out[0].rotation.inverse() * target.rotation).angle() < 1e-9);
}
