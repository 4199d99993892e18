//! The IK's feet where the robot measures them (closed-loop footholds).
//!
//! The whole-body IK is a kinematic model whose feet stand where the walk plan put them. The
//! real feet land a few millimetres off the plan (3-8 mm short per stance walk, measured on the
//! cupboard) and, under manipulation loads, the simulated feet creep in yaw while they support
//! (up to 4° over a mission, README, Known gaps). With the IK's feet on the plan, the IK's
//! world and the real one differ by those errors, and every hand target, which is a world pose,
//! is reached in the IK's world, so the real hands, and the object they hold, carry the
//! feet's errors: a light box carried 0.6 m turned 2.6° with the creeping feet and tripped the
//! motion error at its put-down (sweep seed 7, box 8).
//!
//! With this on, the IK's target for a supporting foot is where the base estimator says it is
//! (its anchor, [`crate::model::BaseEstimator`]: set where the IMU and the leg kinematics put
//! the foot when it came to carry load), so the IK's world is the measured one and the hands
//! reach their targets in it. A swinging foot starts
//! from where it really lifted off and lands on the plan's footstep: the offset of its anchor
//! from the plan at lift-off fades to zero over the swing along the swing's minimum-jerk
//! profile, so each landing corrects the errors made before it instead of carrying them on.
//!
//! Offsets are expressed in the foot's own frame (`plan⁻¹ · anchor`), so a small yaw error
//! turns the foot about itself, not about the world origin, and every change of the applied
//! offset is rate-limited ([`FeetOnEstimate::max_speed_m_s`], [`FeetOnEstimate::max_turn_rad_s`])
//! so that a landing's correction is not a 1 ms jump of the IK's feet.

use nalgebra::{Isometry3, Translation3, UnitQuaternion};

use crate::control::pose_reference::{interpolate, min_jerk};
use crate::robot_io::Side;

/// The IK's feet on the base estimate (see the module doc).
#[derive(Clone, Debug)]
pub struct FeetOnEstimate {
    /// Whether the feet follow the estimate; off, the IK's feet are the plan's.
    pub on: bool,
    /// Fastest change of the applied offset, m/s.
    pub max_speed_m_s: f64,
    /// Fastest turn of the applied offset, rad/s.
    pub max_turn_rad_s: f64,
    /// Offset applied to each foot, its own frame, `[left, right]`.
    applied: [Isometry3<f64>; 2],
    /// Offset each foot had when it last lost its anchor (lift-off).
    at_lift_off: [Isometry3<f64>; 2],
}

impl FeetOnEstimate {
    /// Off or on, with the default rate limits (0.05 m/s, 0.5 rad/s: a 5 mm landing error is
    /// taken in within 0.1 s, far faster than the feet's errors grow).
    pub fn new(on: bool) -> FeetOnEstimate {
        FeetOnEstimate {
            on,
            max_speed_m_s: 0.05,
            max_turn_rad_s: 0.5,
            applied: [Isometry3::identity(); 2],
            at_lift_off: [Isometry3::identity(); 2],
        }
    }

    /// Whether [`FeetOnEstimate::apply`] must run: on, or off with offsets still fading out.
    pub fn active(&self) -> bool {
        self.on || self.applied.iter().any(|a| *a != Isometry3::identity())
    }

    /// The IK's feet for this period (off: the offsets applied so far fade to none): `planned` (the plan's feet, world) moved onto `anchors`
    /// (the estimator's, `None` for a foot not in support) for the supporting feet, and by the
    /// fading lift-off offset for the foot that `swing` says swings (`(side, progress)`).
    pub fn apply(
        &mut self,
        planned: &[Isometry3<f64>; 2],
        anchors: &[Option<Isometry3<f64>>; 2],
        swing: Option<(Side, f64)>,
        dt_s: f64,
    ) -> [Isometry3<f64>; 2] {
        let mut out = *planned;
        for i in 0..2 {
            let wanted = match anchors[i] {
                // Switched off: the offsets fade back to the plan at the rate limits.
                _ if !self.on => Isometry3::identity(),
                Some(anchor) => {
                    let w = planned[i].inverse() * anchor;
                    self.at_lift_off[i] = self.applied[i];
                    w
                }
                None => {
                    let s = match swing {
                        Some((side, s)) if side.index() == i => min_jerk(s),
                        _ => 1.0,
                    };
                    interpolate(&self.at_lift_off[i], &Isometry3::identity(), s)
                }
            };
            self.applied[i] = toward(
                &self.applied[i],
                &wanted,
                self.max_speed_m_s * dt_s,
                self.max_turn_rad_s * dt_s,
            );
            out[i] = planned[i] * self.applied[i];
        }
        out
    }
}

/// `from` moved towards `to` by at most `max_m` and turned by at most `max_rad`.
fn toward(from: &Isometry3<f64>, to: &Isometry3<f64>, max_m: f64, max_rad: f64) -> Isometry3<f64> {
    let d = to.translation.vector - from.translation.vector;
    let n = d.norm();
    let t = if n > max_m {
        from.translation.vector + d * (max_m / n)
    } else {
        to.translation.vector
    };
    let rel = from.rotation.inverse() * to.rotation;
    let angle = rel.angle();
    let r = if angle > max_rad {
        from.rotation * UnitQuaternion::from_scaled_axis(rel.scaled_axis() * (max_rad / angle))
    } else {
        to.rotation
    };
    Isometry3::from_parts(Translation3::from(t), r)
}
