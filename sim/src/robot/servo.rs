//! Position servos: force-based PD motors limited by the URDF effort, as on the real robot.
//!
//! Each joint's motor applies `tau = K (q_t - q) + D (dq_t - dq)`, clamped to the URDF effort,
//! solved implicitly by rapier (`MotorModel::ForceBased`; the default acceleration-based model
//! collapsed the standing robot, issue 5). `K` and `D` scale with the joint's effort so that a
//! strong joint is stiff and a wrist or the head is soft, like geared servos with current limits.
//! The target velocity `dq_t` is the finite difference of successive targets: a servo that is
//! told where to be next period also knows how fast the target moves, which removes the
//! steady lag `D dq / K` of a pure position loop.

use rapier3d_f64::prelude::{JointAxis, MotorModel, MultibodyJointHandle, MultibodyJointSet};

use crate::error::SimError;

use super::model::JointSpec;

/// Servo gains and reflected rotor inertia, scaled by each joint's URDF effort limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServoGains {
    /// Stiffness per unit of effort limit, 1/rad: `K = stiffness_per_effort * effort`.
    pub stiffness_per_effort: f64,
    /// Damping time constant, s: `D = damping_time_s * K`.
    pub damping_time_s: f64,
    /// Reflected rotor inertia per unit of effort limit, kg*m^2 per N*m (an HRP-2 joint has a
    /// geared motor; its rotor inertia times the squared gear ratio adds to the link inertia).
    pub armature_per_effort: f64,
}

impl Default for ServoGains {
    fn default() -> Self {
        ServoGains {
            stiffness_per_effort: 300.0,
            damping_time_s: 0.004,
            armature_per_effort: 1.0e-3,
        }
    }
}

impl ServoGains {
    /// Checks that every gain is finite and non-negative (stiffness positive).
    pub fn validate(&self) -> Result<(), SimError> {
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        if !(ok(self.stiffness_per_effort)
            && self.stiffness_per_effort > 0.0
            && ok(self.damping_time_s)
            && ok(self.armature_per_effort))
        {
            return Err(SimError::Config {
                message: format!("servo gains must be finite and non-negative, got {self:?}"),
            });
        }
        Ok(())
    }

    /// `(K, D)` of this joint, N*m/rad and N*m*s/rad.
    pub fn kd(&self, joint: &JointSpec) -> (f64, f64) {
        let k = self.stiffness_per_effort * joint.effort_nm;
        (k, self.damping_time_s * k)
    }
}

/// Writes one target per joint into the motors. Targets are clamped to the URDF limits.
pub(crate) fn set_targets(
    set: &mut MultibodyJointSet,
    handles: &[MultibodyJointHandle],
    joints: &[JointSpec],
    gains: &ServoGains,
    q_target: &[f64],
    dq_target: &[f64],
) {
    for (i, h) in handles.iter().enumerate() {
        let js = &joints[i];
        let (k, d) = gains.kd(js);
        let q = q_target[i].clamp(js.lower_rad, js.upper_rad);
        let dq = dq_target[i].clamp(-js.velocity_rad_s, js.velocity_rad_s);
        if let Some((mb, link_id)) = set.get_mut(*h)
            && let Some(link) = mb.link_mut(link_id)
        {
            link.joint
                .data
                .set_motor_model(JointAxis::AngX, MotorModel::ForceBased)
                .set_motor(JointAxis::AngX, q, dq, k, d)
                .set_motor_max_force(JointAxis::AngX, js.effort_nm);
        }
    }
}
