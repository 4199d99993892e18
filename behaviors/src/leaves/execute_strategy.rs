//! `execute_strategy`: Fig. 12 for one strategy. It
//! 1. plans the object's pose sequence r(t) (eq. 1, [`MotionPlan`]) from its believed pose;
//! 2. turns it into hand poses with the geometric calculator ([`hand_poses`]), corrected by the
//!    fixed offset between the calculator's hands and the hands' actual commands at the start
//!    (so a grasp that landed a few millimetres off is carried along rigidly, not snapped back);
//! 3. hands them to the controller as sampled trajectories (whole-body IK checks every sample),
//!    impedance on, the target-force estimator of eq. (29) on along the operational direction,
//!    and the motion-error detector watching the object's expected displacement.
//!
//! It is Running until the motion ends, then updates the believed object pose and succeeds. It
//! fails on a motion error or a hand separation reported by the detector, or on a refused
//! request, writing which to `failure` (`motion_error`, `hand_separation`, `refused`).
//!
//! # Samples
//! `PoseReference::Samples` interpolates piecewise with a minimum-jerk phase, so samples sit at
//! the plan's step boundaries, where the plan itself is at rest; a rotation larger than
//! [`MAX_ROTATION_PIECE_RAD`] is cut into equal pieces (the hands then pause at each cut). The
//! chord error of interpolating a rotation piece θ about a pivot at distance d is
//! d (1 − cos(θ/2)) ≈ d θ²/8: 0.16 mm for θ = 0.1 rad, d = 0.5 m.

use std::rc::Rc;

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, Out, PortIndex, PortSpec, PortType, Status, TickCtx,
};
use nalgebra::{Isometry3, Vector3};

use crate::control::motion_error::MotionEvent;
use crate::control::pose_reference::PoseReference;
use crate::leaves::context::MissionContext;
use crate::leaves::fail;
use crate::robot_io::Side;
use crate::strategy::{HandConvention, MotionPlan, Step, hand_poses};

/// Largest rotation between two hand samples, rad (chord error in the module doc).
pub const MAX_ROTATION_PIECE_RAD: f64 = 0.1;

/// Delay between the request and the start of the motion, s: one tree tick, so the first
/// sample is the hands' present command.
const START_DELAY_S: f64 = 0.01;

/// The leaf.
pub struct ExecuteStrategy {
    strategy: In<Rc<str>>,
    grasp: In<Rc<str>>,
    failure_out: Out<Rc<str>>,
    run: Option<Run>,
}

struct Run {
    plan: MotionPlan,
    end_s: f64,
    events_seen: usize,
    name: String,
}

/// Sample times of the plan: step boundaries, rotations cut into pieces.
fn sample_times(plan_t0: f64, steps: &[Step], cycles: usize) -> Vec<f64> {
    let mut t = plan_t0;
    let mut out = vec![t];
    for _ in 0..cycles {
        for s in steps {
            let d = s.duration_s();
            let pieces = match s {
                Step::Rotate(r) => {
                    (r.angle_rad.abs() / MAX_ROTATION_PIECE_RAD).ceil().max(1.0) as usize
                }
                _ => 1,
            };
            for k in 1..=pieces {
                out.push(t + d * k as f64 / pieces as f64);
            }
            t += d;
        }
    }
    out.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    out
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
    /// The leaf's declaration.
    pub fn spec() -> LeafSpec {
        LeafSpec {
            name: "execute_strategy",
            doc: "Fig. 12: object motion r(t) (eq. 1) -> hand poses -> whole-body IK, estimator (eq. 29) on; fails on motion error or hand separation.",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input("strategy", PortType::String, "strategy name")
                    .with_default_key("strategy"),
                PortSpec::input("grasp", PortType::String, "grasp pair in use")
                    .with_default_key("grasp"),
                PortSpec::output(
                    "failure",
                    PortType::String,
                    "why it failed: motion_error, hand_separation or refused; none after success",
                )
                .with_default_key("exec_failure"),
            ],
        }
    }

    /// Builds an instance.
    pub fn make(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        Ok(Box::new(ExecuteStrategy {
            strategy: p.input("strategy")?,
            grasp: p.input("grasp")?,
            failure_out: p.output("failure")?,
            run: None,
        }))
    }

    fn start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Result<(), String> {
        let name = ctx.read(&self.strategy).map_err(|e| e.to_string())?;
        let grasp = ctx.read(&self.grasp).map_err(|e| e.to_string())?;
        let t0 = ctx.now_s() + START_DELAY_S;
        let m = ctx.user();
        let strat = m
            .strategies
            .get(&name)
            .ok_or_else(|| format!("unknown strategy `{name}`"))?
            .clone();
        let pair = m
            .object
            .grasp_pair(&grasp)
            .ok_or_else(|| format!("object `{}` has no grasp pair `{grasp}`", m.object.name()))?
            .clone();
        let pose0 = *m.object.pose();
        let plan =
            MotionPlan::new(&strat.motion, &m.object, &pose0, t0).map_err(|e| e.to_string())?;
        let conv: HandConvention = m.config.hand_convention;
        let nominal0 = hand_poses(&pose0, &pair, &conv);
        let cmd0 = m.controller.state().hand_command;
        let corr: [Isometry3<f64>; 2] = std::array::from_fn(|i| nominal0[i].inverse() * cmd0[i]);
        let times = sample_times(t0, &strat.motion.steps, strat.motion.cycles);
        let mut hands: [Vec<(f64, Isometry3<f64>)>; 2] = [Vec::new(), Vec::new()];
        let mut displacement = Vec::with_capacity(times.len());
        for &t in &times {
            let pose = plan.sample(t).pose;
            let hp = hand_poses(&pose, &pair, &conv);
            for (i, h) in hands.iter_mut().enumerate() {
                h.push((t, hp[i] * corr[i]));
            }
            displacement.push((t, pose * pose0.inverse()));
        }
        // Operational direction of eq. (29): the load already carried (a lifted object's
        // weight), else the net displacement of the motion, else up.
        let target = m.controller.state().target_wrench;
        let load = target[0].force + target[1].force;
        let net = plan.end_pose().translation.vector - pose0.translation.vector;
        let dir = if load.norm() > 1.0 {
            load.normalize()
        } else if net.norm() > 1e-3 {
            -net.normalize()
        } else {
            Vector3::z()
        };
        let c = &mut m.controller;
        let [left, right] = hands;
        c.follow_hand_trajectory(Side::Left, left)
            .map_err(|e| format!("left hand: {e}"))?;
        c.follow_hand_trajectory(Side::Right, right)
            .map_err(|e| format!("right hand: {e}"))?;
        for s in Side::BOTH {
            c.set_impedance(s, true).map_err(|e| e.to_string())?;
            c.set_estimator(s, Some(dir)).map_err(|e| e.to_string())?;
        }
        c.watch_motion(PoseReference::Samples(displacement))
            .map_err(|e| e.to_string())?;
        let events_seen = c.state().events.len();
        m.record.note(
            t0,
            format!(
                "execute_strategy: {name} with grasp `{grasp}`, {} samples until t = {:.2} s, estimator along {:?}",
                times.len(),
                plan.end_time_s(),
                [dir.x, dir.y, dir.z]
            ),
        );
        self.run = Some(Run {
            end_s: plan.end_time_s(),
            plan,
            events_seen,
            name: name.to_string(),
        });
        Ok(())
    }

    fn stop(ctx: &mut TickCtx<'_, MissionContext>) {
        let c = &mut ctx.user().controller;
        c.stop_watching();
        c.hold();
        for s in Side::BOTH {
            let _ = c.set_estimator(s, None);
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
        if let Some((kind, text)) = failure {
            // The object followed the plan until about now: believe it is there.
            let pose = run.plan.sample(now).pose;
            let name = run.name.clone();
            ctx.user().set_object_pose(pose);
            Self::stop(ctx);
            self.run = None;
            let _ = ctx.write(&self.failure_out, Rc::from(kind));
            return fail(ctx, "execute_strategy", format!("{name}: {text}"));
        }
        let c = &ctx.user().controller;
        if now >= run.end_s && c.hand_settled(Side::Left) && c.hand_settled(Side::Right) {
            let pose = run.plan.end_pose();
            ctx.user().set_object_pose(pose);
            Self::stop(ctx);
            self.run = None;
            let _ = ctx.write(&self.failure_out, Rc::from("none"));
            return Status::Success;
        }
        Status::Running
    }
}

impl haul_engine::Leaf<MissionContext> for ExecuteStrategy {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        self.run = None;
        if let Err(e) = self.start(ctx) {
            Self::stop(ctx);
            let _ = ctx.write(&self.failure_out, Rc::from("refused"));
            return fail(ctx, "execute_strategy", e);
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
