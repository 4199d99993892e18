//! The half-sitting pose (FACTS, sources S1/S5) and the start placement of the robot.

use nalgebra::{Isometry3, Translation3, Vector3};

use super::model::RobotModel;

/// Half-sitting angle of a joint by URDF name, rad (0 for joints not listed).
// The angles are FACTS' printed 4-digit values (0.5236 is 30 degrees as published, not pi/6).
#[allow(clippy::approx_constant)]
pub fn half_sitting_angle(joint: &str) -> f64 {
    const LEG: [f64; 6] = [0.0, 0.0, -0.4538, 0.8727, -0.4189, 0.0];
    const RARM: [f64; 7] = [0.2618, -0.1745, 0.0, -0.5236, 0.0, 0.0, 0.1];
    const LARM: [f64; 7] = [0.2618, 0.1745, 0.0, -0.5236, 0.0, 0.0, 0.1];
    let idx = |prefix: &str| -> Option<usize> {
        joint
            .strip_prefix(prefix)
            .and_then(|s| s.strip_prefix("_JOINT"))
            .and_then(|n| n.parse::<usize>().ok())
    };
    if let Some(i) = idx("RLEG").or_else(|| idx("LLEG")) {
        return LEG.get(i).copied().unwrap_or(0.0);
    }
    if let Some(i) = idx("RARM") {
        return RARM.get(i).copied().unwrap_or(0.0);
    }
    if let Some(i) = idx("LARM") {
        return LARM.get(i).copied().unwrap_or(0.0);
    }
    0.0
}

/// Half-sitting joint angles in URDF order, rad.
pub fn half_sitting(model: &RobotModel) -> Vec<f64> {
    model
        .joints
        .iter()
        .map(|j| half_sitting_angle(&j.name))
        .collect()
}

/// Pose of the root link `BODY` that puts the robot upright at `q_rad` with the two ankle
/// sensor frames (`RLEG_FT`, `LLEG_FT`, on the soles) centred on the world origin: the world
/// frame of `robot_io.rs`. Falls back to the root at 0.648702 m if the frames are missing.
pub fn start_base_pose(model: &RobotModel, q_rad: &[f64]) -> Isometry3<f64> {
    let ident = Isometry3::identity();
    let poses = model.forward_kinematics(&ident, q_rad);
    let sole = |name: &str| {
        model
            .frame(name)
            .map(|f| (poses[f.link] * f.origin).translation.vector)
    };
    match (sole("RLEG_FT"), sole("LLEG_FT")) {
        (Some(r), Some(l)) => {
            let mid: Vector3<f64> = (r + l) / 2.0;
            Isometry3::from_parts(Translation3::from(-mid), ident.rotation)
        }
        _ => Isometry3::translation(0.0, 0.0, 0.648702),
    }
}
