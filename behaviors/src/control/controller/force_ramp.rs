//! A planned ramp of a hand's target wrench (see [`super::Controller::set_target_force`]).

use crate::control::pose_reference::min_jerk;
use crate::robot_io::Wrench;

/// A linear ramp of a hand's target wrench.
#[derive(Clone, Copy, Debug)]
pub(super) struct ForceRamp {
    pub(super) from: Wrench,
    pub(super) to: Wrench,
    pub(super) start_s: f64,
    pub(super) duration_s: f64,
}

impl ForceRamp {
    /// Minimum-jerk fraction of the ramp done at `time_s`, in [0, 1].
    pub(super) fn fraction(&self, time_s: f64) -> f64 {
        min_jerk((time_s - self.start_s) / self.duration_s)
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
