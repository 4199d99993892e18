//! Holding the hands: at their commands ([`Controller::hold`]) or at their references under an
//! impedance that stays on ([`Controller::hold_reference`]), and reading the reference.

use nalgebra::Isometry3;

use super::{ControlError, Controller};
use crate::control::pose_reference::PoseReference;
use crate::robot_io::Side;

impl Controller {
    /// A hand's reference pose now (world frame): the trajectory or hold it follows, before the
    /// impedance offset of eq. (27) and the grip compensation are added to make the command.
    /// `None` for a free hand.
    pub fn hand_reference(&self, side: Side) -> Option<Isometry3<f64>> {
        self.reference_at(side.index(), self.state.time_s)
    }

    /// Holds every hand where it is now while its impedance stays on: the hold is the hand's
    /// reference now (with the grip compensation's turn), so the impedance offset of eq. (27)
    /// stays on top of it and the command does not move. [`Controller::hold`] holds the command
    /// itself, which is right when the impedance is rebuilt or switched off next (its offset
    /// restarts from zero), but adds the offset twice while it stays on: after a motion error
    /// under 43 N against a 24 N target at 400 N/m, a 4.8 cm jump, and both grasps slipped
    /// (Fig. 16's push, measured).
    pub fn hold_reference(&mut self) {
        let t = self.state.time_s;
        for s in Side::BOTH {
            let i = s.index();
            if matches!(self.hands[i], PoseReference::Free) {
                continue;
            }
            let command = self.state.hand_command[i];
            let pose = match (self.reference_at(i, t), &self.impedance[i]) {
                (Some(reference), Some(imp)) => {
                    let with_offset = imp.apply_offset(&reference);
                    let turn = command.rotation * with_offset.rotation.inverse();
                    Isometry3::from_parts(reference.translation, turn * reference.rotation)
                }
                _ => command,
            };
            self.hands[i] = PoseReference::Hold(self.uncarried(pose));
        }
    }

    /// Holds every hand where it is commanded now (see [`Controller::hold_reference`] for a
    /// hold under an impedance that stays on).
    pub fn hold(&mut self) {
        for s in Side::BOTH {
            self.hold_hand(s);
        }
    }

    /// Holds one hand where it is commanded now (a free hand stays free).
    pub fn hold_hand(&mut self, side: Side) {
        let i = side.index();
        if !matches!(self.hands[i], PoseReference::Free) {
            self.hands[i] = PoseReference::Hold(self.uncarried(self.state.hand_command[i]));
        }
    }

    /// Holds every held hand where it is commanded now, grip compensation off (the command
    /// already has its turn), and restarts its impedance at the configured gains from a zero
    /// offset: the command does not move, and from here the hand gives way to its force error
    /// at the default stiffness. Before unloading a held object: at a strategy's stiff hold
    /// (the pivot's 6000 N/m) the measured force followed a target ramped to zero poorly, the
    /// CoM moved back with the target (eq. (28)) while the object still pulled, and the ZMP
    /// reached the heel (the cupboard, measured: both feet slid 2.4 cm).
    pub fn soften_hold(&mut self) -> Result<(), ControlError> {
        self.hold();
        for s in Side::BOTH {
            if matches!(self.hands[s.index()], PoseReference::Free) {
                continue;
            }
            self.set_grip_compensation(s, None);
            self.set_impedance(s, true)?;
        }
        Ok(())
    }
}
