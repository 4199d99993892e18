//! `execute_strategy`: Fig. 12 for one strategy. It
//! 1. plans the object's pose sequence r(t) (eq. 1, [`MotionPlan`]) from its believed pose;
//! 2. turns it into hand poses with the geometric calculator ([`hand_poses`]), corrected by the
//!    fixed offset between the calculator's hands and the hands' actual commands at the start
//!    (so a grasp that landed a few millimetres off is carried along rigidly, not snapped back);
//! 3. hands them to the controller as sampled trajectories (whole-body IK checks every sample),
//!    impedance on, the target-force estimator of eq. (29) on along the operational direction,
//!    and the motion-error detector watching the object's expected displacement.
//!
//! With a goal, a cycle's `walk: {to: stance}` runs as a part of its own before the rest of the
//! cycle: the hands hold the object softly at zero target force while the robot steps back to
//! its stance ([`crate::leaves::cycle_hold`]), and the motion is planned from where the hands
//! say the object rests after the walk ([`Part`]).
//!
//! The strategy's cycles run one at a time: each cycle is planned from the object's believed
//! pose at its start, and at its end the believed pose is re-estimated from the held hands
//! ([`ExecuteStrategy`]'s `believed_after_cycle`), so what one cycle loses (a turn that fell
//! short, a base that slid) is not carried into the next as an error, and the motion-error
//! detector watches each cycle from where it began. Eq. (29)'s estimator keeps its target
//! force across cycles (its index j counts them).
//!
//! It is Running until the last cycle ends, then succeeds. It fails on a motion error or a hand
//! separation reported by the detector, or on a refused request, writing which to `failure`
//! (`motion_error`, `hand_separation`, `refused`).
//!
//! # Samples
//! `PoseReference::Samples` interpolates piecewise with a minimum-jerk phase, so samples sit at
//! the plan's step boundaries, where the plan itself is at rest; a rotation larger than
//! [`MAX_ROTATION_PIECE_RAD`] is cut into equal pieces (the hands then pause at each cut). The
//! chord error of interpolating a rotation piece θ about a pivot at distance d is
//! d (1 − cos(θ/2)) ≈ d θ²/8: 0.16 mm for θ = 0.1 rad, d = 0.5 m.

use std::rc::Rc;

mod ports;

use haul_engine::{In, Out, Status, TickCtx};
use nalgebra::Isometry3;

use crate::control::gait::footstep_planner::middle_frame;
use crate::control::motion_error::MotionEvent;
use crate::leaves::context::MissionContext;
use crate::leaves::cycle_hold::{StrategyHold, apply_stance_walk_hold};
use crate::leaves::fail;
use crate::leaves::probe_preload::{preload_note, preload_wait_s, request_preload};
use crate::leaves::strategy_cycle::{
    CyclePlan, CycleRefused, CycleWalking, Part, StanceWalkDue, begin_cycle, believed_after_cycle,
    believed_after_error, operational_direction, stance_walk_due, wrap_angle,
};
pub use crate::leaves::strategy_goal::parse_goal;
use crate::leaves::strategy_goal::{arrived, closer_stance};
use crate::robot_io::Side;
use crate::strategy::{HandConvention, MotionPlan, hand_poses};

/// Largest rotation between two hand samples, rad (chord error in the module doc).
pub const MAX_ROTATION_PIECE_RAD: f64 = 0.1;

/// Delay between the request and the start of the motion, s: one tree tick, so the first
/// sample is the hands' present command.
const START_DELAY_S: f64 = 0.01;

/// Time the hands hold still after a motion error before the object's pose is estimated from
/// them, s. A pushed object on casters (the drawer) is stopped by the held hands within a few
/// tenths of a second (measured: 60 N for 0.3 s); estimating at once would let a re-grasp
/// reach for where it was while it still rolled.
pub const SETTLE_S: f64 = 0.5;

/// The leaf.
pub struct ExecuteStrategy {
    strategy: In<Rc<str>>,
    grasp: In<Rc<str>>,
    estimator: In<bool>,
    failure_out: Out<Rc<str>>,
    cycles_done_in: In<i64>,
    cycles_done_out: Out<i64>,
    heading_in: In<f64>,
    heading_out: Out<f64>,
    goal: In<Rc<str>>,
    run: Option<Run>,
}

struct Run {
    plan: MotionPlan,
    /// The grasp pair and the hand convention the hand poses were computed with.
    pair: crate::object_model::GraspPair,
    conv: HandConvention,
    /// Fixed offsets of the hands' commands from the calculator's hand poses (module doc).
    corr: [Isometry3<f64>; 2],
    /// After a motion error: when it was seen, its kind and text. The hands hold where they
    /// are commanded (impedance on) for [`SETTLE_S`] so the object comes to rest against
    /// them before its pose is estimated from theirs.
    settling: Option<(f64, &'static str, String)>,
    /// Height of the object frame when the strategy started (standing on the floor), m.
    start_z_m: f64,
    end_s: f64,
    events_seen: usize,
    name: String,
    /// The strategy's motion, one cycle of it per plan.
    motion: crate::strategy::MotionSpec,
    /// The object's heading (yaw about world z) when the strategy started, rad.
    heading0_rad: f64,
    /// The cycle running now (1-based) and the number of cycles.
    cycle: usize,
    cycles: usize,
    /// The goal and the starting stance, for walk steps and `until_goal`.
    walking: CycleWalking,
    /// The part of the cycle running now.
    part: Part,
    /// The strategy's hold, restored after a stance walk.
    hold: StrategyHold,
    /// With a goal and `until_goal`: the object's believed distance from it when the running
    /// cycle began, m.
    goal_d_before: Option<f64>,
}

/// Whether a reported separation of `side` is one: the detector's force test means something
/// only while the target force exceeds its contact threshold (its module doc); a gripper that
/// no longer holds is a separation whatever the force.
fn separation_counts(c: &crate::control::controller::Controller, side: Side) -> bool {
    let i = side.index();
    let st = c.state();
    !st.holding[i] || st.target_wrench[i].force.norm() > c.config().motion_error.contact_force_n
}

impl ExecuteStrategy {
    fn start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Result<(), CycleRefused> {
        let name = ctx.read(&self.strategy).map_err(|e| e.to_string())?;
        let grasp = ctx.read(&self.grasp).map_err(|e| e.to_string())?;
        let estimator = ctx.read(&self.estimator).map_err(|e| e.to_string())?;
        // Unset: nothing done yet (the first run of the strategy in this scope).
        let done_before = ctx.read(&self.cycles_done_in).unwrap_or(0).max(0) as usize;
        let t0 = ctx.now_s() + START_DELAY_S;
        let m = ctx.user();
        let strat = m
            .strategies
            .get(&name)
            .ok_or_else(|| format!("unknown strategy `{name}`"))?
            .clone();
        // The motion waits for a `preload` of the target force (`probe_preload`).
        let t0 = t0 + preload_wait_s(m, &strat);
        let pair = m
            .object
            .grasp_pair(&grasp)
            .ok_or_else(|| format!("object `{}` has no grasp pair `{grasp}`", m.object.name()))?
            .clone();
        let pose0 = *m.object.pose();
        let conv: HandConvention = m.config.hand_convention;
        let heading0_rad = match ctx.read(&self.heading_in) {
            Ok(h) if done_before > 0 && h.is_finite() => h,
            _ => pose0.rotation.euler_angles().2,
        };
        let _ = ctx.write(&self.heading_out, heading0_rad);
        let goal = parse_goal(&ctx.read(&self.goal).map_err(|e| e.to_string())?)?;
        let m = ctx.user();
        let stance = m
            .controller
            .stance()
            .ok_or_else(|| "the controller has not started".to_string())?;
        let flat0 = Isometry3::from_parts(
            nalgebra::Translation3::from(pose0.translation.vector),
            crate::strategy::trajectory::heading_rotation(&pose0),
        );
        // The stance in the frame the object is believed in, the base estimate's (see
        // `strategy_cycle::stance_goal`).
        let feet = m.controller.estimated_feet().unwrap_or(stance);
        let mut walking = CycleWalking {
            goal,
            stance_in_object: flat0.inverse() * middle_frame(&feet),
            heading0_rad,
        };
        let CyclePlan {
            plan,
            corr,
            first_step_end_s,
        } = begin_cycle(
            m,
            &strat.motion,
            &pair,
            &conv,
            t0,
            true,
            &walking,
            Part::Motion,
        )?;
        let mean_hands = |pose: &Isometry3<f64>| {
            let hp = hand_poses(pose, &pair, &conv);
            0.5 * (hp[0].translation.vector + hp[1].translation.vector)
        };
        if goal.is_some() {
            walking.stance_in_object = closer_stance(&plan, &pose0, &mean_hands, &walking);
        }
        let dir = operational_direction(&plan, &pose0, first_step_end_s, &mean_hands);
        let grip_k = strat
            .hands
            .grip_compensation
            .then_some(m.config.grip_rot_stiffness_nm_rad);
        let hold = StrategyHold::of(
            &strat.hands,
            m.controller.config().impedance,
            estimator.then_some(dir),
            grip_k,
        );
        let c = &mut m.controller;
        if let Some(feet) = strat.feet {
            c.set_feet_on_estimate(feet == crate::strategy::FeetMode::Estimate);
        }
        hold.apply(c).map_err(|e| e.to_string())?;
        let events_seen = c.state().events.len();
        let preload_n = request_preload(m, &strat, &dir)?;
        let cycles = match (strat.motion.until_goal, walking.goal) {
            (Some(_), Some(_)) => strat.motion.goal_max_cycles,
            _ => strat.motion.cycles,
        };
        let first_cycle = done_before.min(cycles - 1) + 1;
        m.record.note(
            t0,
            format!(
                "execute_strategy: {name} with grasp `{grasp}`, cycle(s) {first_cycle}-{cycles} of {:.2} s, each planned from the believed pose, estimator {} along {:?}{}",
                plan.end_time_s() - t0,
                if estimator { "on" } else { "off" },
                [dir.x, dir.y, dir.z],
                preload_note(preload_n)
            ),
        );
        self.run = Some(Run {
            end_s: plan.end_time_s(),
            plan,
            pair,
            conv,
            corr,
            settling: None,
            start_z_m: pose0.translation.vector.z,
            events_seen,
            name: name.to_string(),
            motion: strat.motion.clone(),
            heading0_rad,
            cycle: first_cycle,
            cycles,
            walking,
            part: Part::Motion,
            hold,
            goal_d_before: None,
        });
        if let Some(run) = &mut self.run {
            run.goal_d_before = goal_left(run, &pose0).map(|g| g.0);
        }
        Ok(())
    }

    fn stop(ctx: &mut TickCtx<'_, MissionContext>) {
        let c = &mut ctx.user().controller;
        c.stop_watching();
        // Held at the reference: the impedance stays on (the next leaf, a release, unloads
        // under it), so its offset must not be added twice.
        c.hold_reference();
        for s in Side::BOTH {
            let _ = c.set_estimator(s, None);
            c.set_grip_compensation(s, None);
        }
    }

    fn step(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        let now = ctx.now_s();
        let Some(run) = &mut self.run else {
            return fail(ctx, "execute_strategy", "not started");
        };
        let controller = &ctx.user().controller;
        let events = &controller.state().events;
        let mut failure = None;
        for e in &events[run.events_seen..] {
            match *e {
                MotionEvent::MotionError {
                    time_s,
                    position_error_m,
                    angle_error_rad,
                } => {
                    failure = Some((
                        "motion_error",
                        format!(
                            "motion error at t = {time_s:.2} s: object off its motion by {position_error_m:.3} m, {angle_error_rad:.3} rad"
                        ),
                    ));
                }
                MotionEvent::HandSeparated {
                    time_s,
                    side,
                    force_n,
                } if separation_counts(controller, side) => {
                    failure = Some((
                        "hand_separation",
                        format!(
                            "{} hand separated at t = {time_s:.2} s ({force_n:.1} N)",
                            side.name()
                        ),
                    ));
                }
                _ => {}
            }
            if failure.is_some() {
                break;
            }
        }
        run.events_seen = events.len();
        if let Some((kind, text)) = failure
            && run.settling.is_none()
        {
            // The time of the error: the plan's pose then is the reference of the estimate.
            run.settling = Some((now, kind, text));
            let c = &mut ctx.user().controller;
            c.stop_watching();
            c.hold_reference();
            for s in Side::BOTH {
                let _ = c.set_estimator(s, None);
            }
            return Status::Running;
        }
        if let Some((t_err, kind, text)) = &run.settling {
            if now - t_err < SETTLE_S {
                return Status::Running;
            }
            let pose =
                believed_after_error(ctx.user(), &run.corr, &run.pair, &run.conv, run.start_z_m);
            let shift = pose.translation.vector - run.plan.sample(*t_err).pose.translation.vector;
            let (kind, text) = (
                *kind,
                format!(
                    "{text}; object believed at {:.3?} m from the held hands (plan's pose then + {:.3?} m)",
                    pose.translation.vector.as_slice(),
                    shift.as_slice()
                ),
            );
            let name = run.name.clone();
            ctx.user().set_object_pose(pose);
            Self::stop(ctx);
            self.run = None;
            let _ = ctx.write(&self.failure_out, Rc::from(kind));
            return fail(ctx, "execute_strategy", format!("{name}: {text}"));
        }
        let c = &ctx.user().controller;
        if now >= run.end_s
            && c.hand_settled(Side::Left)
            && c.hand_settled(Side::Right)
            && c.force_settled(Side::Left)
            && c.force_settled(Side::Right)
            && !c.walking()
        {
            return self.part_done(ctx, now);
        }
        Status::Running
    }

    /// A part of a cycle is over: believe the object where the hands hold it, then go on with
    /// the cycle's motion after a stance walk, or start the next cycle, or end.
    fn part_done(&mut self, ctx: &mut TickCtx<'_, MissionContext>, now: f64) -> Status {
        let Some(run) = &mut self.run else {
            return fail(ctx, "execute_strategy", "not started");
        };
        let pose = believed_after_cycle(ctx.user(), &run.plan, &run.corr, &run.pair);
        ctx.user().set_object_pose(pose);
        if run.part == Part::StanceWalk {
            let moved = pose.translation.vector - run.plan.end_pose().translation.vector;
            ctx.user().record.note(
                now,
                format!(
                    "execute_strategy: {}: cycle {} walked to its stance; object believed {:+.3} m, {:+.3} m from before the walk; its motion planned from there",
                    run.name, run.cycle, moved.x, moved.y
                ),
            );
            return self.begin_part(ctx, now, Part::Motion);
        }
        // `until_goal`: arrived (`strategy_goal::arrived`), or out of cycles short of it.
        let goal_left = goal_left(run, &pose).map(|(d, within)| {
            let last = run.cycle >= run.cycles;
            (d, within && (last || arrived(run.goal_d_before, d)))
        });
        run.goal_d_before = goal_left.map(|g| g.0);
        if let Some((d, false)) = goal_left
            && run.cycle >= run.cycles
        {
            let text = format!(
                "{}: {} cycles done, the object is believed {d:.3} m from the goal",
                run.name, run.cycles
            );
            return self.end(ctx, "goal_not_reached", Some(text));
        }
        let arrived = matches!(goal_left, Some((_, true)));
        if arrived {
            ctx.user().record.note(
                now,
                format!(
                    "execute_strategy: {}: the object is believed within {:.3} m of the goal after cycle {}",
                    run.name,
                    goal_left.map_or(0.0, |g| g.0),
                    run.cycle
                ),
            );
        }
        if run.cycle < run.cycles && !arrived {
            let off = pose.translation.vector - run.plan.end_pose().translation.vector;
            let dyaw = (pose.rotation * run.plan.end_pose().rotation.inverse())
                .euler_angles()
                .2;
            let part = match stance_walk_due(ctx.user(), &run.motion, &run.walking) {
                Ok(StanceWalkDue::Yes) => Part::StanceWalk,
                Ok(StanceWalkDue::No | StanceWalkDue::Skippable) => Part::Motion,
                Err(e) => return self.end(ctx, "refused", Some(e.message)),
            };
            ctx.user().record.note(
                now,
                format!(
                    "execute_strategy: {}: cycle {} of {} done, object believed {:+.3} m, {:+.3} m, {:+.3} rad off its plan (heading {:+.3} rad from the start); cycle {} planned from there{}",
                    run.name,
                    run.cycle,
                    run.cycles,
                    off.x,
                    off.y,
                    dyaw,
                    wrap_angle(pose.rotation.euler_angles().2 - run.heading0_rad),
                    run.cycle + 1,
                    if part == Part::StanceWalk {
                        ", after a walk to its stance"
                    } else {
                        ""
                    }
                ),
            );
            return self.begin_part(ctx, now, part);
        }
        if run.cycle == run.cycles {
            let off = pose.translation.vector - run.plan.end_pose().translation.vector;
            ctx.user().record.note(
                now,
                format!(
                    "execute_strategy: {}: cycle {} of {} done, the strategy is complete; object believed {:+.3} m, {:+.3} m off its plan",
                    run.name, run.cycle, run.cycles, off.x, off.y
                ),
            );
        }
        self.end(ctx, "none", None)
    }

    /// Starts `part`: the part after a stance walk is the same cycle's motion, any other part
    /// starts the next cycle. A stance walk, and the motion after it, hold the hands afresh
    /// ([`crate::leaves::cycle_hold`]).
    fn begin_part(
        &mut self,
        ctx: &mut TickCtx<'_, MissionContext>,
        now: f64,
        part: Part,
    ) -> Status {
        let Some(run) = &mut self.run else {
            return fail(ctx, "execute_strategy", "not started");
        };
        let m = ctx.user();
        let t0 = now + START_DELAY_S;
        let after_walk = run.part == Part::StanceWalk;
        let restart = part == Part::StanceWalk || after_walk;
        let held = if part == Part::StanceWalk {
            apply_stance_walk_hold(&mut m.controller)
        } else if after_walk {
            run.hold.apply(&mut m.controller)
        } else {
            Ok(())
        };
        let started = held
            .map_err(|e| CycleRefused::from(e.to_string()))
            .and_then(|()| {
                begin_cycle(
                    m,
                    &run.motion,
                    &run.pair,
                    &run.conv,
                    t0,
                    restart,
                    &run.walking,
                    part,
                )
            });
        match started {
            Ok(CyclePlan { plan, corr, .. }) => {
                run.end_s = plan.end_time_s();
                run.plan = plan;
                run.corr = corr;
                run.events_seen = m.controller.state().events.len();
                if !after_walk {
                    let done = run.cycle as i64;
                    run.cycle += 1;
                    let _ = ctx.write(&self.cycles_done_out, done);
                }
                run.part = part;
                Status::Running
            }
            // A stance walk left out (`skip_within_m`) is taken after all when the cycle is
            // out of reach from where the feet stand.
            Err(e)
                if e.out_of_reach
                    && part == Part::Motion
                    && !after_walk
                    && stance_walk_due(m, &run.motion, &run.walking)
                        .is_ok_and(|d| d != StanceWalkDue::No) =>
            {
                m.record.note(
                    now,
                    format!(
                        "execute_strategy: {}: cycle {} is out of the arms' reach from where the feet stand; walking to its stance first",
                        run.name,
                        run.cycle + 1
                    ),
                );
                self.begin_part(ctx, now, Part::StanceWalk)
            }
            Err(e) if e.out_of_reach && run.motion.until_out_of_reach => {
                let cycle = if after_walk { run.cycle } else { run.cycle + 1 };
                let done = cycle - 1;
                m.record.note(
                    now,
                    format!(
                        "execute_strategy: {}: cycle {cycle} of {} is out of the arms' reach ({}); the strategy ends after {done} cycle(s){}",
                        run.name,
                        run.cycles,
                        e.message,
                        if run.walking.goal.is_none() {
                            " (a robot that steps would step here)"
                        } else {
                            ""
                        }
                    ),
                );
                // With a goal, ending short of it is not success.
                let pose = *m.object.pose();
                if let Some((d, false)) = goal_left(run, &pose) {
                    let text = format!("{}: out of reach {d:.3} m short of the goal", run.name);
                    return self.end(ctx, "goal_not_reached", Some(text));
                }
                self.end(ctx, "none", None)
            }
            Err(e) => {
                let kind = if e.out_of_reach {
                    "out_of_reach"
                } else {
                    "refused"
                };
                let text = format!("{}: {}", run.name, e.message);
                self.end(ctx, kind, Some(text))
            }
        }
    }

    /// Ends the strategy: `failure` is written (`none`: success; then `cycles_done` is 0 again)
    /// and a failure's `text` noted.
    fn end(
        &mut self,
        ctx: &mut TickCtx<'_, MissionContext>,
        failure: &str,
        text: Option<String>,
    ) -> Status {
        Self::stop(ctx);
        self.run = None;
        let _ = ctx.write(&self.failure_out, Rc::from(failure));
        match text {
            Some(t) => fail(ctx, "execute_strategy", t),
            None => {
                let _ = ctx.write(&self.cycles_done_out, 0);
                Status::Success
            }
        }
    }
}

fn goal_left(run: &Run, pose: &Isometry3<f64>) -> Option<(f64, bool)> {
    crate::leaves::strategy_goal::goal_left(run.motion.until_goal, run.walking.goal, pose)
}

impl haul_engine::Leaf<MissionContext> for ExecuteStrategy {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        self.run = None;
        if let Err(e) = self.start(ctx) {
            Self::stop(ctx);
            let kind = if e.out_of_reach {
                "out_of_reach"
            } else {
                "refused"
            };
            let _ = ctx.write(&self.failure_out, Rc::from(kind));
            return fail(ctx, "execute_strategy", e.message);
        }
        self.step(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        self.step(ctx)
    }

    fn on_halted(&mut self, ctx: &mut TickCtx<'_, MissionContext>) {
        self.run = None;
        Self::stop(ctx);
    }
}
