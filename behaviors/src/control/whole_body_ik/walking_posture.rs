//! The whole-body IK's posture while walking: the waist held at its height above the lower sole
//! ([`WholeBodyIk::hold_waist_height`]) and the knees kept bent
//! ([`IkConfig::walking_lower_bounds`]).

use nalgebra::{DMatrix, DVector};

use super::{IkConfig, IkError, L1_ROWS, L2_ROWS, WholeBodyIk};
use crate::model::RobotModel;

/// The lower position bounds that apply while walking: `lower`, raised for each joint of
/// [`IkConfig::walking_lower_bounds`]. A bound must be finite and at most the joint's upper limit.
pub(super) fn walking_lower(
    model: &RobotModel,
    config: &IkConfig,
    lower: &[f64],
    upper: &[f64],
) -> Result<Vec<f64>, IkError> {
    let mut walk_lower = lower.to_vec();
    for (name, bound) in &config.walking_lower_bounds {
        let i = model.joint_index(name)?;
        if !(bound.is_finite() && *bound <= upper[i]) {
            return Err(IkError::BadInput {
                what: format!(
                    "config.walking_lower_bounds: {name} = {bound} rad, must be finite and at \
                     most the joint's upper limit {}",
                    upper[i]
                ),
            });
        }
        walk_lower[i] = walk_lower[i].max(*bound);
    }
    Ok(walk_lower)
}

impl WholeBodyIk {
    /// With `hold`, holds the waist at its present height above the lower sole (level 2,
    /// posture weight per metre), else stops; used while walking, so that the height cannot
    /// drift in the null space of the other tasks. While it holds, the joints of
    /// [`IkConfig::walking_lower_bounds`] (the knees) stay above their walking bounds.
    pub fn hold_waist_height(&mut self, hold: bool) {
        self.walking = hold;
        let z = |id| self.state.frame_position(id).unwrap_or_default().z;
        let height = z(self.model_root) - z(self.feet[0]).min(z(self.feet[1]));
        self.waist_height_m = hold.then_some(height).filter(|h| h.is_finite());
        let rows = L2_ROWS + usize::from(self.waist_height_m.is_some());
        if self.e2.len() != rows {
            let nv = self.dx.len();
            self.j2 = DMatrix::zeros(rows, nv);
            self.e2 = DVector::zeros(rows);
            self.a2 = DMatrix::zeros(rows, nv);
            self.y1 = DMatrix::zeros(L1_ROWS, rows);
            self.m21 = DMatrix::zeros(rows, L1_ROWS);
            self.g2 = DMatrix::zeros(rows, rows);
            self.b = DMatrix::zeros(rows, nv);
        }
    }

    /// The lower position bound of joint `i` now: its walking bound while a walk holds the
    /// waist height, else its limit.
    pub(super) fn joint_lower(&self, i: usize) -> f64 {
        if self.walking {
            self.walk_lower[i]
        } else {
            self.lower[i]
        }
    }
}
