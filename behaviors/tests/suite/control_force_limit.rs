//! Eqs. (23)-(25) on a two-link planar arm computed by hand.

use haul_behaviors::control::force_limit::{ForceLimitError, hand_force_limit, printed_eq25_bound};
use haul_behaviors::control::zmp_modification::GRAVITY_M_S2;
use nalgebra::{DMatrix, DVector};

// Two-link arm in the vertical x-y plane (gravity along -y), links 0.3 m and 0.25 m, link
// masses 2 kg and 1.5 kg at mid-link, posture q = (0, pi/2): upper arm horizontal, forearm up.
const L1: f64 = 0.3;
const L2: f64 = 0.25;
const M1: f64 = 2.0;
const M2: f64 = 1.5;

fn arm(q1: f64, q2: f64) -> (DMatrix<f64>, DVector<f64>) {
    let (s1, c1) = q1.sin_cos();
    let (s12, c12) = (q1 + q2).sin_cos();
    let j = DMatrix::from_row_slice(
        2,
        2,
        &[-L1 * s1 - L2 * s12, -L2 * s12, L1 * c1 + L2 * c12, L2 * c12],
    );
    // Motor torque holding the arm: dV/dq with V = g (m1 y1 + m2 y2).
    let tau0 = DVector::from_vec(vec![
        GRAVITY_M_S2 * (M1 * L1 / 2.0 * c1 + M2 * (L1 * c1 + L2 / 2.0 * c12)),
        GRAVITY_M_S2 * M2 * L2 / 2.0 * c12,
    ]);
    (j, tau0)
}

/// Independent check: the motor torques tau0 - s J^T r for a given s.
fn torques(j: &DMatrix<f64>, tau0: &DVector<f64>, r: &DVector<f64>, s: f64) -> DVector<f64> {
    tau0 - j.transpose() * r * s
}

#[test]
fn two_link_arm_by_hand() {
    let (j, tau0) = arm(0.0, std::f64::consts::FRAC_PI_2);
    // By hand at this posture: J = [[-0.25, -0.25], [0.3, 0]], tau0 = [g (0.3 + 0.45), 0].
    assert!((j[(0, 0)] + 0.25).abs() < 1e-15 && (j[(1, 1)]).abs() < 1e-15);
    let tau0_1 = GRAVITY_M_S2 * 0.75;
    assert!((tau0[0] - tau0_1).abs() < 1e-12 && tau0[1].abs() < 1e-12);
    let tau_max = DVector::from_vec(vec![20.0, 10.0]);

    // Lifting: the object pulls the hand down, r = (0, -1). J^T r = (-0.3, 0): joint 1 is driven
    // towards +tau_max: s <= (20 - 7.355) / 0.3 = 42.150 N; joint 2 unloaded.
    let down = DVector::from_vec(vec![0.0, -1.0]);
    let lim = hand_force_limit(&j, &tau0, &tau_max, &down).unwrap();
    let want = (20.0 - tau0_1) / 0.3;
    // Closed form vs code: a few operations, 1e-12 N.
    assert!((lim.max_force_n - want).abs() < 1e-12, "{lim:?} vs {want}");
    assert_eq!(lim.limiting_joint, Some(0));
    let t = torques(&j, &tau0, &down, lim.max_force_n);
    assert!((t[0] - 20.0).abs() < 1e-12);
    // The printed (25) divides by the negative (J^T r)_1 and gives a meaningless negative bound.
    let printed = printed_eq25_bound(&j, &tau0, &tau_max, &down).unwrap();
    assert!((printed - (20.0 + tau0_1) / -0.3).abs() < 1e-12 && printed < 0.0);

    // Pushing: the object pushes the hand back, r = (-1, 0). J^T r = (0.25, 0.25) > 0: both
    // joints head for -tau_max, so (25) applies as printed: min((20 + 7.355)/0.25,
    // (10 + 0)/0.25) = min(109.42, 40) = 40 N, joint 2.
    let back = DVector::from_vec(vec![-1.0, 0.0]);
    let lim = hand_force_limit(&j, &tau0, &tau_max, &back).unwrap();
    assert!((lim.max_force_n - 40.0).abs() < 1e-12, "{lim:?}");
    assert_eq!(lim.limiting_joint, Some(1));
    let printed = printed_eq25_bound(&j, &tau0, &tau_max, &back).unwrap();
    assert!((printed - 40.0).abs() < 1e-12);
    let t = torques(&j, &tau0, &back, 40.0);
    assert!((t[1] + 10.0).abs() < 1e-12);
}

#[test]
fn bound_is_tight_against_a_scan() {
    // At a generic posture and direction, the torques are within limits just below the bound
    // and one of them is violated just above it (0.1 % steps).
    let (j, tau0) = arm(0.4, 1.1);
    let tau_max = DVector::from_vec(vec![25.0, 12.0]);
    for angle in [0.3_f64, 1.9, 3.5, 5.0] {
        let r = DVector::from_vec(vec![angle.cos(), angle.sin()]);
        let lim = hand_force_limit(&j, &tau0, &tau_max, &r).unwrap();
        assert!(lim.max_force_n.is_finite() && lim.max_force_n > 0.0);
        let ok = |s: f64| {
            torques(&j, &tau0, &r, s)
                .iter()
                .zip(tau_max.iter())
                .all(|(t, m)| t.abs() <= *m)
        };
        assert!(ok(0.999 * lim.max_force_n), "angle {angle}");
        assert!(!ok(1.001 * lim.max_force_n), "angle {angle}");
    }
}

#[test]
fn six_row_jacobian_unloaded_joint_and_errors() {
    // 6 x 2 Jacobian whose second joint only rotates about z: a pure force along x loads joint 1
    // only; joint 2 is unloaded and sets no bound.
    let mut j = DMatrix::zeros(6, 2);
    j[(0, 0)] = 0.5;
    j[(5, 1)] = 1.0;
    let tau0 = DVector::from_vec(vec![1.0, 0.0]);
    let tau_max = DVector::from_vec(vec![11.0, 5.0]);
    let mut r = DVector::zeros(6);
    r[0] = 1.0;
    let lim = hand_force_limit(&j, &tau0, &tau_max, &r).unwrap();
    assert!((lim.max_force_n - 24.0).abs() < 1e-12); // (11 + 1) / 0.5
    let mut rz = DVector::zeros(6);
    rz[2] = 1.0;
    let free = hand_force_limit(&j, &tau0, &tau_max, &rz).unwrap();
    assert_eq!(free.max_force_n, f64::INFINITY);
    assert_eq!(free.limiting_joint, None);

    let short = DVector::from_vec(vec![1.0, 0.0]);
    assert!(matches!(
        hand_force_limit(&j, &tau0, &tau_max, &short),
        Err(ForceLimitError::DimensionMismatch { what: "r", .. })
    ));
    let long = r.clone() * 2.0;
    assert!(matches!(
        hand_force_limit(&j, &tau0, &tau_max, &long),
        Err(ForceLimitError::NotUnitDirection { .. })
    ));
    let heavy = DVector::from_vec(vec![12.0, 0.0]);
    assert!(matches!(
        hand_force_limit(&j, &heavy, &tau_max, &r),
        Err(ForceLimitError::LimitExceededAtRest { joint: 0, .. })
    ));
}
