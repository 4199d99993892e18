//! The geometric calculator of Fig. 12 (i): object pose + grasp pair -> hand poses p_h.
//!
//! # Hand-frame convention
//! Each hand target is the pose of the hand's grasp frame (`LARM_GRASP` / `RARM_GRASP`, see
//! [`crate::robot_io::GRASP_FRAMES`]) in the world. It is built in two steps:
//!
//! 1. The *contact frame* C of a grasp point: origin at the point, axes parallel to the object
//!    frame (x_C along the side face away from the robot, y_C = object +y, z_C = object up). The
//!    face normal pointing into the object is -y_C for the left hand (on the +y face) and +y_C
//!    for the right hand; C moves rigidly with the object, so a tilting object tilts the hands
//!    (θ_h ≈ β, eq. 16).
//! 2. The hand frame H = C · `hand_in_contact`. The default, [`HandConvention::forearm_forward`],
//!    is a rotation of −π/2 about y_C: x_H = z_C (up), y_H = y_C, z_H = −x_C (towards the robot,
//!    i.e. the forearm, from wrist to grasp point along −z_H, points forward into the grasp).
//!    With the URDF's grasp frame parallel to the wrist link (x forward, y left, z up at the
//!    zero pose, arms hanging, palms towards the thighs), the palm normal is −y_H for the left
//!    hand and +y_H for the right one: both palms face the side faces, inward.

use crate::object_model::GraspPair;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

/// The fixed rotation from each contact frame to the hand grasp frame, `[left, right]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandConvention {
    /// Rotation of the hand frame in the contact frame, `[left, right]`.
    pub hand_in_contact: [UnitQuaternion<f64>; 2],
}

impl HandConvention {
    /// Forearms pointing forward, palms inward (the module doc's default).
    pub fn forearm_forward() -> HandConvention {
        let r = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -std::f64::consts::FRAC_PI_2);
        HandConvention {
            hand_in_contact: [r, r],
        }
    }
}

impl Default for HandConvention {
    fn default() -> Self {
        HandConvention::forearm_forward()
    }
}

/// Hand grasp-frame poses in the world, `[left, right]`, for the object at `object_pose` (world)
/// held at `grasp`. A pure function.
pub fn hand_poses(
    object_pose: &Isometry3<f64>,
    grasp: &GraspPair,
    convention: &HandConvention,
) -> [Isometry3<f64>; 2] {
    let points = [grasp.left, grasp.right];
    std::array::from_fn(|i| {
        let p = object_pose * Point3::from(points[i]);
        Isometry3::from_parts(
            Translation3::from(p.coords),
            object_pose.rotation * convention.hand_in_contact[i],
        )
    })
}
