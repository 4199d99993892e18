//! Eq. (28) against hand-computed cases, and its composition with the cart-table model.

use haul_behaviors::control::zmp_modification::{GRAVITY_M_S2, HandWrench, ZmpError, ZmpModifier};
use haul_behaviors::robot_io::Wrench;
use nalgebra::{Vector2, Vector3};

const MASS_KG: f64 = 58.0; // HRP-2, FACTS.md
// Hand arithmetic below is exact up to rounding of a handful of operations on O(1e3) numbers:
// 1e-12 m is far below any physical effect and far above f64 rounding (~1e-16 relative).
const TOL_M: f64 = 1e-12;

fn hand(x: f64, y: f64, z: f64, force: Vector3<f64>) -> HandWrench {
    HandWrench {
        point_m: Vector3::new(x, y, z),
        wrench: Wrench {
            force,
            torque: Vector3::zeros(),
        },
    }
}

#[test]
fn pushing_forward_60n_at_1m_needs_the_com_forward() {
    // Both hands push forward with 30 N each at 1 m: the object pushes back, F_x = -30 N each.
    let hands = [
        hand(0.4, 0.2, 1.0, Vector3::new(-30.0, 0.0, 0.0)),
        hand(0.4, -0.2, 1.0, Vector3::new(-30.0, 0.0, 0.0)),
    ];
    let zmp = ZmpModifier::new(MASS_KG).unwrap();
    // By hand: x_g = p_ref - (z_h F_x)/(M g) = 0 - (1.0 * -60)/(58 * 9.80665) = +0.105486 m.
    let com = zmp.static_com(&Vector2::zeros(), &hands).unwrap();
    let want = 60.0 / (MASS_KG * GRAVITY_M_S2);
    assert!((com.x - want).abs() < TOL_M, "com {com}");
    assert!(com.x > 0.1 && com.x < 0.11);
    assert!(com.y.abs() < TOL_M);
    // With the CoM upright over the ZMP reference the push moves the ZMP back by the same amount.
    let p = zmp
        .zmp(&Vector3::new(0.0, 0.0, 0.8), &Vector2::zeros(), &hands)
        .unwrap();
    assert!((p.x + want).abs() < TOL_M, "zmp {p}");
}

#[test]
fn a_load_held_in_front_needs_the_com_backwards() {
    // 2.5 kg held 0.3 m in front: the hands read F_z = -24.52 N in total (robot_io sign).
    let w = 2.5 * GRAVITY_M_S2;
    let hands = [
        hand(0.3, 0.15, 0.9, Vector3::new(0.0, 0.0, -w / 2.0)),
        hand(0.3, -0.15, 0.9, Vector3::new(0.0, 0.0, -w / 2.0)),
    ];
    let zmp = ZmpModifier::new(MASS_KG).unwrap();
    // By hand, p_ref = 0: x_g = -(-x_h F_z)/(M g) = -(0.3 * 24.517)/(568.79) = -0.012931 m.
    let com = zmp.static_com(&Vector2::zeros(), &hands).unwrap();
    let want = -0.3 * w / (MASS_KG * GRAVITY_M_S2);
    assert!((com.x - want).abs() < TOL_M, "com {com}");
    assert!(com.x < -0.0129 && com.x > -0.0130);
    // And the ZMP of that CoM under that load is the reference again (eq. 28 forward).
    let p = zmp
        .zmp(&Vector3::new(com.x, com.y, 0.8), &Vector2::zeros(), &hands)
        .unwrap();
    assert!(p.norm() < TOL_M, "zmp {p}");
}

#[test]
fn lateral_axis_torque_and_nonzero_reference() {
    // One hand at y = 0.3 carrying 10 N down plus a torque about x of +2 N*m, reference at
    // (0.02, 0.05). y: p_y (Mg - F_z) = M g y_g + (z F_y - y F_z - tau_x).
    let hands = [HandWrench {
        point_m: Vector3::new(0.3, 0.3, 0.9),
        wrench: Wrench {
            force: Vector3::new(0.0, 0.0, -10.0),
            torque: Vector3::new(2.0, 0.0, 0.0),
        },
    }];
    let zmp = ZmpModifier::new(MASS_KG).unwrap();
    let mg = MASS_KG * GRAVITY_M_S2;
    let p_ref = Vector2::new(0.02, 0.05);
    let com = zmp.static_com(&p_ref, &hands).unwrap();
    let want_y = (p_ref.y * (mg + 10.0) - (-0.3 * -10.0 - 2.0)) / mg;
    let want_x = (p_ref.x * (mg + 10.0) - (-0.3 * -10.0)) / mg;
    assert!((com.y - want_y).abs() < TOL_M, "{} vs {want_y}", com.y);
    assert!((com.x - want_x).abs() < TOL_M, "{} vs {want_x}", com.x);
    let p = zmp
        .zmp(&Vector3::new(com.x, com.y, 0.8), &Vector2::zeros(), &hands)
        .unwrap();
    assert!((p - p_ref).norm() < TOL_M);
}

#[test]
fn modified_reference_composes_with_cart_table_dynamics() {
    // If the cart-table ZMP x_g - (z_g/g) xdd_g equals the modified reference, eq. (28) with that
    // acceleration puts the ZMP on the reference, for any acceleration.
    let hands = [hand(0.35, 0.2, 1.0, Vector3::new(-25.0, 3.0, -8.0))];
    let zmp = ZmpModifier::new(MASS_KG).unwrap();
    let p_ref = Vector2::new(0.03, -0.01);
    let p_mod = zmp.modified_zmp_reference(&p_ref, &hands).unwrap();
    let z_g = 0.814;
    for acc in [Vector2::new(0.5, -0.2), Vector2::new(-1.0, 0.7)] {
        let com = p_mod + acc * (z_g / GRAVITY_M_S2);
        let p = zmp
            .zmp(&Vector3::new(com.x, com.y, z_g), &acc, &hands)
            .unwrap();
        assert!((p - p_ref).norm() < TOL_M, "acc {acc}: zmp {p}");
    }
}

#[test]
fn no_floor_load_and_bad_inputs_are_errors() {
    let zmp = ZmpModifier::new(MASS_KG).unwrap();
    let lift_robot = [hand(0.3, 0.0, 1.0, Vector3::new(0.0, 0.0, 600.0))];
    assert!(matches!(
        zmp.static_com(&Vector2::zeros(), &lift_robot),
        Err(ZmpError::NoFloorLoad { .. })
    ));
    assert!(matches!(
        ZmpModifier::new(0.0),
        Err(ZmpError::BadParameter { .. })
    ));
    let nan = [hand(f64::NAN, 0.0, 1.0, Vector3::zeros())];
    assert!(matches!(
        zmp.static_com(&Vector2::zeros(), &nan),
        Err(ZmpError::NonFiniteInput { .. })
    ));
}
