//! A planned ramp of a hand's target wrench (see [`super::Controller::set_target_force`]).

use crate::control::pose_reference::min_jerk;
use crate::robot_io::Wrench;

/// How a force ramp goes from its start to its target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RampProfile {
    /// Minimum jerk: zero rate at both ends, 1.875 times the mean rate midway (smooth for
    /// eq. (28)'s CoM shift; the default for every request).
    MinJerk,
    /// Constant rate from start to end (the probes: a force test needs the commanded slope it
    /// compares with to stay at its nominal value wherever the object may respond, issue 12).
    Linear,
}

/// A planned ramp of a hand's target wrench.
#[derive(Clone, Copy, Debug)]
pub(super) struct ForceRamp {
    pub(super) from: Wrench,
    pub(super) to: Wrench,
    pub(super) start_s: f64,
    pub(super) duration_s: f64,
    pub(super) profile: RampProfile,
}

impl ForceRamp {
    /// Fraction of the ramp done at `time_s`, in [0, 1], along its profile.
    pub(super) fn fraction(&self, time_s: f64) -> f64 {
        let u = (time_s - self.start_s) / self.duration_s;
        match self.profile {
            RampProfile::MinJerk => min_jerk(u),
            RampProfile::Linear => u.clamp(0.0, 1.0),
        }
    }

    /// The wrench at `time_s`, and whether the ramp is over.
    pub(super) fn at(&self, time_s: f64) -> (Wrench, bool) {
        let a = self.fraction(time_s);
        let w = Wrench {
            force: self.from.force.lerp(&self.to.force, a),
            torque: self.from.torque.lerp(&self.to.torque, a),
        };
        (w, time_s >= self.start_s + self.duration_s)
    }
}
