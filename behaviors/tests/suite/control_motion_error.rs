//! Motion-error detector: object motion from the hands vs the target, and hand separation.

use haul_behaviors::control::motion_error::{
    MotionErrorDetector, MotionErrorError, MotionErrorParams, MotionEvent,
};
use haul_behaviors::robot_io::Side;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

fn hands_at_start() -> [Isometry3<f64>; 2] {
    [
        Isometry3::from_parts(
            Translation3::new(0.45, 0.25, 0.8),
            UnitQuaternion::from_euler_angles(-1.5, 0.0, 0.0),
        ),
        Isometry3::from_parts(
            Translation3::new(0.45, -0.25, 0.8),
            UnitQuaternion::from_euler_angles(1.5, 0.0, 0.0),
        ),
    ]
}

/// The object (and with it the hands) tilts about its front bottom edge at x = 0.7 m by `theta`.
fn tilt(theta: f64) -> Isometry3<f64> {
    let edge = Translation3::new(0.7, 0.0, 0.0);
    edge * UnitQuaternion::from_euler_angles(0.0, theta, 0.0) * edge.inverse()
}

const PUSH: [Vector3<f64>; 2] = [Vector3::new(-20.0, 0.0, 0.0), Vector3::new(-20.0, 0.0, 0.0)];

#[test]
fn rigid_hands_following_the_plan_raise_nothing() {
    let h0 = hands_at_start();
    let mut det =
        MotionErrorDetector::new(MotionErrorParams::default(), 0.0, &h0, [true, true]).unwrap();
    let mut events = Vec::new();
    for k in 1..=1000 {
        let t = k as f64 * 0.001;
        let d = tilt(0.2 * t);
        let hands = [d * h0[0], d * h0[1]];
        det.update(t, &hands, &PUSH, &d, &mut events).unwrap();
        // Midpoint + slerp commute with the rigid motion: the estimate is the motion itself
        // (rounding of a few quaternion products: 1e-12).
        let est = det.estimated_motion().unwrap();
        assert!((est.to_homogeneous() - d.to_homogeneous()).abs().max() < 1e-12);
    }
    assert!(events.is_empty(), "{events:?}");
    assert!(det.last_error().0 < 1e-12 && det.last_error().1 < 1e-6);
}

#[test]
fn a_blocked_object_raises_a_debounced_motion_error() {
    // The plan tilts the object at 0.2 rad/s, but it hits an obstacle at t = 0.5 s and stays.
    let h0 = hands_at_start();
    let params = MotionErrorParams::default();
    let mut det = MotionErrorDetector::new(params, 0.0, &h0, [true, true]).unwrap();
    let mut events = Vec::new();
    let dt = 0.001;
    for k in 1..=2000 {
        let t = k as f64 * dt;
        let actual = tilt(0.2 * t.min(0.5));
        let hands = [actual * h0[0], actual * h0[1]];
        det.update(t, &hands, &PUSH, &tilt(0.2 * t), &mut events)
            .unwrap();
    }
    assert_eq!(events.len(), 1, "{events:?}");
    let MotionEvent::MotionError {
        time_s,
        angle_error_rad,
        ..
    } = events[0]
    else {
        panic!("{events:?}");
    };
    // The angle error 0.2 (t - 0.5) passes 0.05 rad at t = 0.75 s; the grasp point sits
    // 0.8 m above and 0.25 m behind the edge, so the position error 0.84 m * angle passes 3 cm
    // first, at angle 0.0357 rad, t = 0.679 s; then 50 ms of debounce.
    let lever = (0.8_f64 * 0.8 + 0.25 * 0.25).sqrt();
    let t_pos = 0.5 + 2.0 * (0.015 / lever).asin() / 0.2;
    let want = t_pos + params.error_debounce_s;
    // One control period of quantisation on each of onset and debounce.
    assert!(
        (time_s - want).abs() <= 2.0 * dt + 1e-9,
        "{time_s} vs {want}"
    );
    assert!(angle_error_rad > 0.03 && angle_error_rad < 0.05);
    assert!(det.motion_error_active());
}

#[test]
fn hand_separation_with_hysteresis_and_debounce() {
    let h0 = hands_at_start();
    let params = MotionErrorParams::default(); // release < 5 N, contact > 10 N, 50 ms
    let mut det = MotionErrorDetector::new(params, 0.0, &h0, [true, true]).unwrap();
    let mut events = Vec::new();
    let id = Isometry3::identity();
    let dt = 0.001;
    let mut t = 0.0;
    let mut run = |det: &mut MotionErrorDetector, left_n: f64, ms: usize, ev: &mut Vec<_>| {
        for _ in 0..ms {
            t += dt;
            let f = [Vector3::new(-left_n, 0.0, 0.0), PUSH[1]];
            det.update(t, &h0, &f, &id, ev).unwrap();
        }
        t
    };
    // A 30 ms dip below 5 N is shorter than the debounce: nothing.
    run(&mut det, 2.0, 30, &mut events);
    run(&mut det, 20.0, 100, &mut events);
    assert!(events.is_empty(), "{events:?}");
    // 7 N is inside the hysteresis band: still in contact.
    run(&mut det, 7.0, 200, &mut events);
    assert!(events.is_empty());
    // A lasting drop to 1 N separates the left hand after 50 ms.
    let t_drop = run(&mut det, 1.0, 100, &mut events);
    assert_eq!(events.len(), 1, "{events:?}");
    match events[0] {
        MotionEvent::HandSeparated {
            time_s,
            side,
            force_n,
        } => {
            assert_eq!(side, Side::Left);
            assert!((force_n - 1.0).abs() < 1e-12);
            let onset = t_drop - 0.1 + dt;
            assert!(
                (time_s - (onset + 0.05)).abs() < 1e-9,
                "{time_s} vs {onset}"
            );
        }
        e => panic!("{e:?}"),
    }
    assert_eq!(det.in_contact(), [false, true]);
    // Back to 7 N: inside the band, still separated; 15 N for 50 ms: contact again.
    run(&mut det, 7.0, 100, &mut events);
    assert_eq!(events.len(), 1);
    run(&mut det, 15.0, 100, &mut events);
    assert_eq!(events.len(), 2);
    assert!(matches!(
        events[1],
        MotionEvent::HandContact {
            side: Side::Left,
            ..
        }
    ));
    assert_eq!(det.in_contact(), [true, true]);
}

#[test]
fn estimate_stays_continuous_when_a_hand_leaves() {
    // After the left hand separates the estimate comes from the right hand alone, re-based so it
    // does not jump, and keeps following the object.
    let h0 = hands_at_start();
    let mut det =
        MotionErrorDetector::new(MotionErrorParams::default(), 0.0, &h0, [true, true]).unwrap();
    let mut events = Vec::new();
    let mut errors = Vec::new();
    let mut switch = None;
    for k in 1..=600 {
        let t = k as f64 * 0.001;
        let d = tilt(0.1 * t);
        // The left hand drifts away (slips) from t = 0.2 s, reading no force.
        let mut hands = [d * h0[0], d * h0[1]];
        let mut f = PUSH;
        if t > 0.2 {
            hands[0] = Translation3::new(-0.5 * (t - 0.2), 0.0, 0.0) * hands[0];
            f[0] = Vector3::zeros();
        }
        let before = events.len();
        det.update(t, &hands, &f, &d, &mut events).unwrap();
        if events.len() > before {
            switch = Some(errors.len());
        }
        errors.push(det.last_error().0);
    }
    assert!(matches!(
        events[..],
        [MotionEvent::HandSeparated {
            side: Side::Left,
            ..
        }]
    ));
    let s = switch.unwrap();
    // Until the separation is declared (51 ms after the slip begins) the midpoint estimate is
    // off by half the slipping hand's drift, 0.5 * 0.5 m/s * 0.051 s = 12.75 mm.
    // One control period of timing quantisation is worth 0.5 * 0.5 m/s * 1 ms = 0.25 mm.
    assert!(
        (errors[s - 1] - 0.5 * 0.5 * 0.051).abs() < 2.6e-4,
        "{}",
        errors[s - 1]
    );
    // At the switch to the right hand alone the estimate is re-based: no jump (without the
    // re-base it would jump by the offset from the midpoint to the right hand, 0.25 m). One
    // period of slip adds at most 0.25 mm.
    assert!(
        (errors[s] - errors[s - 1]).abs() < 3e-4,
        "{} -> {}",
        errors[s - 1],
        errors[s]
    );
    // Afterwards the left hand's further slip no longer enters: the frozen offset is only carried
    // along by the object's 0.035 rad of further rotation, which moves a 12.75 mm offset by
    // less than 0.035 * 12.75 mm = 0.45 mm.
    let last = *errors.last().unwrap();
    assert!((last - errors[s]).abs() < 4.5e-4, "{} -> {last}", errors[s]);
}

#[test]
fn bad_inputs_are_errors() {
    let h0 = hands_at_start();
    let bad = MotionErrorParams {
        contact_force_n: 1.0,
        ..MotionErrorParams::default()
    };
    assert!(matches!(
        MotionErrorDetector::new(bad, 0.0, &h0, [true, true]),
        Err(MotionErrorError::BadParameter { .. })
    ));
    let mut det =
        MotionErrorDetector::new(MotionErrorParams::default(), 1.0, &h0, [true, true]).unwrap();
    let mut ev = Vec::new();
    assert!(matches!(
        det.update(0.5, &h0, &PUSH, &Isometry3::identity(), &mut ev),
        Err(MotionErrorError::TimeWentBackwards { .. })
    ));
}

/// The left hand carries almost nothing (1 N, under the 5 N release force) while the right
/// carries 20 N; the left hand alone is then displaced 0.08 m, the object's plan being to stay.
/// Returns the debounced contact state and the estimate's position error at the end, m.
fn low_force_left_hand_moved(holding: Option<[bool; 2]>) -> ([bool; 2], f64) {
    let h0 = hands_at_start();
    let mut det =
        MotionErrorDetector::new(MotionErrorParams::default(), 0.0, &h0, [true, true]).unwrap();
    let forces = [Vector3::new(-1.0, 0.0, 0.0), Vector3::new(-20.0, 0.0, 0.0)];
    let mut events = Vec::new();
    for k in 1..=300 {
        let t = k as f64 * 0.001;
        if let Some(h) = holding {
            det.set_holding(h);
        }
        // Still for 0.1 s (the left hand's separation debounces), then the left hand moves.
        let dx = if t < 0.1 {
            0.0
        } else {
            0.08 * ((t - 0.1) / 0.2).min(1.0)
        };
        let hands = [Translation3::new(dx, 0.0, 0.0) * h0[0], h0[1]];
        det.update(t, &hands, &forces, &Isometry3::identity(), &mut events)
            .unwrap();
    }
    (det.in_contact(), det.last_error().0)
}

#[test]
fn a_holding_hand_stays_in_the_estimate_whatever_its_force() {
    // Holding: both hands are the object's frame, whose midpoint moved 0.04 m off the plan.
    let (contact, err) = low_force_left_hand_moved(Some([true, true]));
    assert_eq!(contact, [true, true], "a holding hand has not separated");
    assert!((err - 0.04).abs() < 1e-9, "error {err} m");
    // Not holding (graspless, e.g. a push): the low-force hand has left the object and the
    // estimate follows the right hand alone, which did not move.
    let (contact, err) = low_force_left_hand_moved(Some([false, true]));
    assert_eq!(contact, [false, true]);
    assert!(err < 1e-9, "error {err} m");
    // Without being told, nothing is held: as above.
    let (_, err) = low_force_left_hand_moved(None);
    assert!(err < 1e-9, "error {err} m");
}

#[test]
fn a_holding_hand_separates_only_when_its_grip_lets_go() {
    // Both grippers hold; the left hand's force drops to 1 N at 0.1 s (its partner carries the
    // load), and its grip slips open at 0.2 s. Separated only after the slip, debounced 0.05 s.
    let h0 = hands_at_start();
    let mut det =
        MotionErrorDetector::new(MotionErrorParams::default(), 0.0, &h0, [true, true]).unwrap();
    let mut events = Vec::new();
    for k in 1..=300 {
        let t = k as f64 * 0.001;
        det.set_holding([t < 0.2, true]);
        let left = if t < 0.1 { -20.0 } else { -1.0 };
        let forces = [Vector3::new(left, 0.0, 0.0), Vector3::new(-20.0, 0.0, 0.0)];
        det.update(t, &h0, &forces, &Isometry3::identity(), &mut events)
            .unwrap();
    }
    let sep: Vec<f64> = events
        .iter()
        .filter_map(|e| match e {
            MotionEvent::HandSeparated { time_s, side, .. } if *side == Side::Left => Some(*time_s),
            _ => None,
        })
        .collect();
    assert_eq!(sep.len(), 1, "{events:?}");
    assert!((sep[0] - 0.25).abs() < 0.002, "separated at {} s", sep[0]);
}
