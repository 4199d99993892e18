//! Gravity torques `tau0`: the joint torques that hold the robot's own weight still in a given
//! configuration with given frames fixed (the supports), needed by eqs. (23)-(25).
//!
//! Sign: the torque each joint motor exerts on its child link, about the joint axis (positive
//! by the right-hand rule), in N*m (N for prismatic joints). For a joint whose child subtree
//! holds no support, the motor carries that subtree: `tau_i = -a_i . sum_k (c_k - o_i) x m_k g`
//! over the subtree (g = (0, 0, -[`GRAVITY_M_S2`]) in world, the project's one gravity, see
//! [`crate::robot_io`]). For a joint whose child subtree holds
//! every support, the motor carries everything on the parent side instead, and the sign flips
//! (the motor pushes on its parent with `-tau_i`). A joint with supports on both sides is
//! statically indeterminate and reported as an error.

use nalgebra::{DVector, Vector3};

use super::error::ModelError;
use super::kinematic_state::KinematicState;
use super::robot_model::{FrameId, JointKind};

pub use crate::control::zmp_modification::GRAVITY_M_S2;

/// Gravity torques of every joint (joint order) for the configuration of `state`, with the
/// frames in `supports` held fixed. See the module doc for signs. With `supports = [BODY]` every
/// arm joint gets the torque that holds its arm with the torso fixed.
pub fn gravity_torques(
    state: &KinematicState,
    supports: &[FrameId],
) -> Result<DVector<f64>, ModelError> {
    let model = state.model();
    let n = model.dof();
    let mut tau = DVector::zeros(n);
    let g = Vector3::new(0.0, 0.0, -GRAVITY_M_S2);
    for &s in supports {
        if s.0 >= model.frame_count() {
            return Err(ModelError::UnknownFrame {
                name: format!("#{}", s.0),
            });
        }
    }
    if supports.is_empty() {
        return Err(ModelError::WrongLength {
            what: "supports",
            expected: 1,
            got: 0,
        });
    }
    let total_m = model.total_mass_kg();
    let total_moment = state.com() * total_m;
    for (dof, joint) in model.joints().iter().enumerate() {
        let child = joint.child;
        let inside = supports
            .iter()
            .filter(|&&s| model.is_in_subtree(s, child))
            .count();
        let (Some((a, o)), Some((m_sub, c_sub))) =
            (state.joint_axis_world(dof), state.subtree_mass_com(child))
        else {
            continue;
        };
        // Mass and first moment of the side the motor carries, and the sign of its torque.
        let (m, moment, sign) = if inside == 0 {
            (m_sub, c_sub * m_sub, -1.0)
        } else if inside == supports.len() {
            (total_m - m_sub, total_moment - c_sub * m_sub, 1.0)
        } else {
            return Err(ModelError::IndeterminateSupport {
                joint: joint.name.clone(),
            });
        };
        tau[dof] = sign
            * match joint.kind {
                JointKind::Prismatic => a.dot(&(g * m)),
                JointKind::Revolute | JointKind::Continuous => a.dot(&(moment - o * m).cross(&g)),
            };
    }
    Ok(tau)
}
