//! Walking requests of [`Controller`] (issue 13): a footstep plan, or a goal for the feet's
//! middle frame that the footstep planner turns into one, and hands that move with the body.
//!
//! While a walk carries the hands, every hand reference is moved with the walk's carried frame
//! `M(t)` ([`WalkPlan::carried_frame`]: the feet's middle frame moving from the walk's start to
//! its end at the CoM's steady pace): the reference a leaf set, `ξ_ref(t)`, becomes
//! `M(t) M(t₀)⁻¹ ξ_ref(t)`, and so does the motion-error detector's expected displacement. An
//! object held in both hands travels with the body without the CoM's side-to-side sway. When
//! the walk is over the transform is folded into the references, which are in the world again.

use nalgebra::Isometry3;

use super::{ControlError, Controller, Running};
use crate::control::gait::footstep_planner::{middle_frame, plan_footsteps};
use crate::control::gait::{Footstep, WalkPlan};

impl Controller {
    /// Starts walking `steps` (in order, feet alternating as given) `GaitParams::plan_ahead_s`
    /// from now (standing still until then, so that preview control sees the walk coming);
    /// with `carry_hands` the hand references move with the body (module doc). Refused while
    /// another walk is under way or before the first sensor frame.
    pub fn walk(&mut self, steps: Vec<Footstep>, carry_hands: bool) -> Result<(), ControlError> {
        self.walk_at(
            self.state.time_s + self.config.gait.plan_ahead_s,
            steps,
            carry_hands,
        )
    }

    /// As [`Controller::walk`], starting at sim time `start_s` (not before now): a walk planned
    /// ahead, which preview control sees coming through its window.
    pub fn walk_at(
        &mut self,
        start_s: f64,
        steps: Vec<Footstep>,
        carry_hands: bool,
    ) -> Result<(), ControlError> {
        if !(start_s.is_finite() && start_s >= self.state.time_s) {
            return Err(ControlError::BadRequest(format!(
                "walk start {start_s} s is not a finite time from now ({} s) on",
                self.state.time_s
            )));
        }
        let Some(run) = &self.running else {
            return Err(ControlError::NotStarted);
        };
        if self.walk.is_some() {
            return Err(ControlError::BadRequest(
                "a walk is already under way".into(),
            ));
        }
        for s in &steps {
            if !(s.pose.translation.vector.iter().all(|v| v.is_finite())
                && s.pose.rotation.coords.iter().all(|v| v.is_finite()))
            {
                return Err(ControlError::BadRequest(format!(
                    "footstep of the {} foot is not finite",
                    s.side.name()
                )));
            }
        }
        let plan = WalkPlan::new(
            start_s,
            run.feet,
            run.zmp_ref_m,
            self.config.zmp_offset_m,
            steps,
            self.config.gait,
        )
        .map_err(ControlError::BadRequest)?;
        self.carry_from = carry_hands.then(|| middle_frame(&run.feet));
        self.walk = Some(plan);
        if let Some(run) = self.running.as_mut() {
            // The waist keeps its height over the walk (`WholeBodyIk::hold_waist_height`).
            run.ik.hold_waist_height(true);
        }
        self.state.walking = true;
        Ok(())
    }

    /// Plans footsteps that bring the feet's middle frame to `(x, y)` m facing `yaw_rad`
    /// (world) and starts walking them (see [`Controller::walk`]). Returns the number of
    /// footsteps (0: the feet already stand there, and nothing starts).
    pub fn walk_to(
        &mut self,
        x_m: f64,
        y_m: f64,
        yaw_rad: f64,
        carry_hands: bool,
    ) -> Result<usize, ControlError> {
        let Some(run) = &self.running else {
            return Err(ControlError::NotStarted);
        };
        let steps = plan_footsteps(&run.feet, x_m, y_m, yaw_rad, &self.config.gait)
            .map_err(|e| ControlError::BadRequest(e.to_string()))?;
        let n = steps.len();
        if n > 0 {
            self.walk(steps, carry_hands)?;
        }
        Ok(n)
    }

    /// The product of every carry transform folded in so far (what carried walks have moved
    /// the hands' references by, world), identity if none.
    pub fn carried(&self) -> Isometry3<f64> {
        self.carried
    }

    /// Whether a walk is under way (or planned to start).
    pub fn walking(&self) -> bool {
        self.walk.is_some()
    }

    /// The walk under way, if any.
    pub fn walk_plan(&self) -> Option<&WalkPlan> {
        self.walk.as_ref()
    }

    /// Where the feet stand (the planned soles, `[left, right]`, world; during a walk, where
    /// they stood when it began). `None` before the first frame.
    pub fn stance(&self) -> Option<[Isometry3<f64>; 2]> {
        self.running.as_ref().map(|r| r.feet)
    }

    /// Where the base estimate puts the feet, `[left, right]` (world): each sole's anchor, set
    /// where the leg kinematics put it when it came to carry load, made flat. It differs from
    /// [`Controller::stance`], the feet the plan put down, by where the steps really landed
    /// (measured on the cupboard's stance walks: 3-8 mm short of the plan per walk, adding
    /// up). `None` before the first frame or while a foot is in the air.
    pub fn estimated_feet(&self) -> Option<[Isometry3<f64>; 2]> {
        let a = self.running.as_ref()?.base_estimator.anchors();
        Some([a[0]?, a[1]?])
    }

    /// Turns the walking stabilizer on or off.
    pub fn set_stabilizer(&mut self, on: bool) {
        self.config.stabilizer.on = on;
        self.stabilizer.set_on(on);
    }

    /// The transform the carried hand references are moved by at `time_s` (identity when no
    /// walk carries them).
    pub(super) fn carry_transform(&self, time_s: f64) -> Option<Isometry3<f64>> {
        let (from, plan) = (self.carry_from.as_ref()?, self.walk.as_ref()?);
        Some(plan.carried_frame(time_s) * from.inverse())
    }

    /// Hand `i`'s reference at `time_s`, world (carried along by a walk that carries it).
    pub(super) fn reference_at(&self, i: usize, time_s: f64) -> Option<Isometry3<f64>> {
        let r = self.hands[i].at(time_s)?;
        Some(match self.carry_transform(time_s) {
            Some(c) => c * r,
            None => r,
        })
    }

    /// A world pose as a reference to store while a walk carries the hands (the inverse of the
    /// carry transform now applied).
    pub(super) fn uncarried(&self, pose: Isometry3<f64>) -> Isometry3<f64> {
        match self.carry_transform(self.state.time_s) {
            Some(c) => c.inverse() * pose,
            None => pose,
        }
    }

    /// Ends a walk whose plan is over at `time_s`: the feet stand on their last footsteps, the
    /// standing ZMP reference moves under them, and carried references are folded into the
    /// world.
    pub(super) fn finish_walk(&mut self, run: &mut Running, time_s: f64) {
        let Some(plan) = &self.walk else {
            return;
        };
        if !plan.done(time_s) {
            return;
        }
        let end = plan.end_s();
        run.feet = plan.final_feet();
        run.zmp_ref_m = plan.zmp_m(end);
        self.steps_before_walk += plan.footsteps().len();
        if let Some(c) = self.carry_transform(end) {
            for h in &mut self.hands {
                *h = h.transformed(&c);
            }
            if let Some((_, target)) = &mut self.detector {
                *target = target.transformed(&c);
            }
            self.carried = c * self.carried;
        }
        self.walk = None;
        self.carry_from = None;
        run.ik.hold_waist_height(false);
        self.state.walking = false;
        self.state.steps = self.steps_before_walk;
    }
}
