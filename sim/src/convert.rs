//! Conversions between rapier's glam-based maths types and the nalgebra 0.35 types of the public API.

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use rapier3d_f64::math::{Pose, Rotation, Vector};

/// rapier vector to nalgebra.
pub(crate) fn to_na(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

/// nalgebra vector to rapier.
pub(crate) fn from_na(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// rapier rotation to nalgebra.
pub(crate) fn rot_to_na(r: Rotation) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(r.w, r.x, r.y, r.z))
}

/// nalgebra rotation to rapier.
pub(crate) fn rot_from_na(r: &UnitQuaternion<f64>) -> Rotation {
    let q = r.quaternion();
    Rotation::from_xyzw(q.i, q.j, q.k, q.w).normalize()
}

/// rapier pose to nalgebra.
pub(crate) fn pose_to_na(p: &Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(to_na(p.translation)),
        rot_to_na(p.rotation),
    )
}

/// nalgebra pose to rapier.
pub(crate) fn pose_from_na(p: &Isometry3<f64>) -> Pose {
    Pose::from_parts(from_na(&p.translation.vector), rot_from_na(&p.rotation))
}
