//! Small geometric helpers shared by the robot leaves (frames as in [`crate::robot_io`]).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::object_model::{GraspPair, ObjectModel};
use crate::strategy::{HandConvention, hand_poses};

/// Poses of both grasp frames in the world, `[left, right]`.
pub type HandPair = [Isometry3<f64>; 2];

/// Pitch of a grasp frame about world y, rad, relative to its orientation `in_contact` in an
/// untilted contact frame (a [`HandConvention`] entry): positive when the hand tips forward with
/// an object tipping forward (the sign of β, eq. 16). Exact for an object with zero roll and
/// pitch and any yaw is not needed: the catalog objects stand square to the robot.
pub fn hand_pitch_rad(hand: &Isometry3<f64>, in_contact: &UnitQuaternion<f64>) -> f64 {
    let rel = hand.rotation * in_contact.inverse();
    rel.euler_angles().1
}

/// A hand convention for side-face grasps that HRP-2's arms reach: from
/// [`HandConvention::forearm_forward`], each forearm turned inward by `inward_yaw_rad` about the
/// contact frame's z (up) and tipped down by `down_pitch_rad` about its y. Measured with the
/// whole-body IK reach check (`Controller::move_hands`) on the catalog grasp pairs: with the
/// forearms straight forward no pair was reachable (residual 1.3 to 6.5 cm, the hands stop
/// about 0.20 m from the mid-plane); with 0.4 rad inward and level forearms, garbage_box high,
/// drawer high, pc_case top and cupboard low/high are reachable (the pairs at 0.30 m are not:
/// they need the waist below 0.45 m). The palm then meets the face at 0.4 rad instead of flat:
/// the 0.02 m of hand beyond the grasp frame (URDF box) reaches 0.02 sin 0.4 = 7.8 mm into the
/// face, which the reach leaf's `standoff_m` (8 mm, inside the sim's 1 cm capture radius)
/// leaves out. A downward tip would add the hand's half width times sin(pitch) sin(yaw).
pub fn reaching_convention(inward_yaw_rad: f64, down_pitch_rad: f64) -> HandConvention {
    let base = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -std::f64::consts::FRAC_PI_2);
    let pitch = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), down_pitch_rad);
    let yaw =
        |sign: f64| UnitQuaternion::from_axis_angle(&Vector3::z_axis(), sign * inward_yaw_rad);
    // Left hand (+y face): inward is towards -y, a negative turn about z; the right mirrors it.
    HandConvention {
        hand_in_contact: [yaw(-1.0) * pitch * base, yaw(1.0) * pitch * base],
    }
}

/// Grasp poses `[left, right]` of `pair` on `object` at its believed pose, `standoff_m` out from
/// the point along each side face's outward normal (+y of the object for the left hand, −y for
/// the right), and the pre-grasp poses `clearance_m` farther out.
pub fn grasp_and_pregrasp(
    object: &ObjectModel,
    pair: &GraspPair,
    convention: &HandConvention,
    standoff_m: f64,
    clearance_m: f64,
) -> (HandPair, HandPair) {
    let at = hand_poses(object.pose(), pair, convention);
    let out = object.pose().rotation * Vector3::y();
    let shift = |d: f64| {
        [
            Translation3::from(out * d) * at[0],
            Translation3::from(-out * d) * at[1],
        ]
    };
    (shift(standoff_m), shift(standoff_m + clearance_m))
}
