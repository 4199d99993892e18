//! The reach check of [`Controller`]'s hand requests: a goal the whole-body IK cannot reach
//! from the current solution is refused before the hands move.

use nalgebra::Isometry3;

use super::{
    ControlError, Controller, REACH_CHECK_DT_S, REACH_CHECK_ITERATIONS, REACH_CHECK_TOLERANCE,
    Running,
};
use crate::control::whole_body_ik::{HandTarget, IkError, IkTargets};
use crate::robot_io::Side;

impl Controller {
    /// Refuses hand goals the whole-body IK cannot reach from the current solution; a hand
    /// without a goal is placed where its reference ends.
    pub(super) fn check_reach(
        &self,
        goals: [Option<Isometry3<f64>>; 2],
    ) -> Result<(), ControlError> {
        let Some(run) = &self.running else {
            return Err(ControlError::NotStarted);
        };
        let mut targets = self.ik_targets(run);
        for (i, goal) in goals.iter().enumerate() {
            let end = self.hands[i].end_s().unwrap_or(self.state.time_s);
            targets.hands[i] = goal
                .or_else(|| self.reference_at(i, end))
                .map(HandTarget::new);
        }
        // Reachability, not speed: a coarse 20 ms step lets joints travel v_max * 0.02 per
        // iteration, so 1000 iterations cover any joint's whole range (<= 4.9 rad at >= 2.2 rad/s).
        let (tol_lin, tol_ang) = REACH_CHECK_TOLERANCE;
        let tol_chest = run.ik.config().max_chest_tilt_rad.max(tol_ang);
        match run
            .ik
            .preview(&targets, REACH_CHECK_DT_S, REACH_CHECK_ITERATIONS)
        {
            Err(IkError::Unreachable { report }) if report.within(tol_lin, tol_ang, tol_chest) => {
                Ok(())
            }
            r => r.map(|_| ()),
        }
        .map_err(|e| {
            // Name the hand furthest from its goal, m + rad as the IK weighs it (a hand without
            // a goal cannot be it).
            let off = |i: usize| match &e {
                IkError::Unreachable { report } if goals[i].is_some() => {
                    report.hands[i].map_or(0.0, |(lin, ang)| lin + ang)
                }
                _ => 0.0,
            };
            let side = if goals[0].is_none() || off(1) > off(0) {
                Side::Right
            } else {
                Side::Left
            };
            ControlError::OutOfReach {
                side,
                detail: format!("{e}"),
            }
        })
    }

    pub(super) fn ik_targets(&self, run: &Running) -> IkTargets {
        let hand = |i: usize| self.reference_at(i, self.state.time_s).map(HandTarget::new);
        IkTargets {
            hands: [hand(0), hand(1)],
            feet: run.feet,
            com_xy_m: self.state.com_target_m,
        }
    }
}
