//! The guarded approach of `grasp`: a hand whose gripper has not caught its grasp point moves
//! on towards the other hand (the two palms face each other across the object) at a constant
//! speed until it catches, feels the face, or has gone its allowance.
//!
//! Why: `reach` puts each grasp frame `standoff_m` (8 mm) out from its grasp point and the
//! gripper catches within 1 cm of it, so a belief or a base estimate off by more than 2 mm along
//! the face normal missed (measured: the cupboard's re-grasp after its probes had the right
//! hand 8.2 mm out in one run, just over 10 mm in a run 20 ms apart in tick phase). A robot's
//! gripper closes on contact, not on a pose; so does this one.

use nalgebra::Vector3;

use crate::control::controller::Controller;
use crate::robot_io::Side;

/// Approach speed, m/s: slow enough that the contact guard stops a hand within 0.1 mm of the
/// 10 ms tick at which it first feels the face.
pub const APPROACH_SPEED_M_S: f64 = 0.01;

/// A hand that pushes on the face with more than this along its approach stops, N (the wrist
/// sensor's reading is the object's push on the hand, so the test is `-f . dir`).
pub const CONTACT_FORCE_N: f64 = 8.0;

/// One grasp's guarded approach.
#[derive(Clone, Debug)]
pub struct GraspApproach {
    /// Each approaching hand's unit direction (world, horizontal); `None` once it stopped.
    dir: [Option<Vector3<f64>>; 2],
}

impl GraspApproach {
    /// Starts moving the hands that do not hold (`holding`, `[left, right]`) up to
    /// `allowance_m` on towards the other hand, horizontally. Returns the approach and its
    /// duration, s.
    pub fn start(
        c: &mut Controller,
        holding: [bool; 2],
        allowance_m: f64,
    ) -> Result<(Self, f64), String> {
        let duration_s = allowance_m / APPROACH_SPEED_M_S;
        let mut dir = [None, None];
        if allowance_m <= 0.0 {
            return Ok((GraspApproach { dir }, 0.0));
        }
        let cmd = c.state().hand_command;
        for s in Side::BOTH {
            let i = s.index();
            if holding[i] {
                continue;
            }
            let mut d = cmd[1 - i].translation.vector - cmd[i].translation.vector;
            d.z = 0.0;
            let Some(n) = d.try_normalize(1e-6) else {
                continue;
            };
            let mut to = cmd[i];
            to.translation.vector += n * allowance_m;
            c.move_hand(s, to, duration_s)
                .map_err(|e| format!("approach: {e}"))?;
            dir[i] = Some(n);
        }
        Ok((GraspApproach { dir }, duration_s))
    }

    /// Stops every hand that has caught or feels the face; returns the sides still approaching.
    pub fn update(&mut self, c: &mut Controller, holding: [bool; 2]) -> [bool; 2] {
        for s in Side::BOTH {
            let i = s.index();
            let Some(n) = self.dir[i] else { continue };
            let push_n = -c.state().hand_wrench[i].force.dot(&n);
            if holding[i] || push_n > CONTACT_FORCE_N {
                c.hold_hand(s);
                self.dir[i] = None;
            }
        }
        [self.dir[0].is_some(), self.dir[1].is_some()]
    }
}
