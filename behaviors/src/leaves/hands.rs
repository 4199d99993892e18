//! The hand leaves: `reach` (pre-grasp, then grasp pose), `grasp`, `release`.

use std::rc::Rc;

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, PortIndex, PortSpec, PortType, Status, TickCtx, Value,
};

use crate::leaves::context::MissionContext;
use crate::leaves::fail;
use crate::leaves::geometry::{HandPair, grasp_and_pregrasp};
use crate::leaves::grasp_approach::{CONTACT_FORCE_N, GraspApproach, SEARCH_S};
use crate::robot_io::{GripRequest, Side};

/// Sim time a gripper gets to report that it holds, or has let go, s.
const GRIP_TIMEOUT_S: f64 = 1.0;

/// Time after both grippers report holding before `grasp` succeeds, s: the grasp closes with a
/// force transient (measured up to 18 N on the wrist, decaying within a few tenths of a second)
/// that a probe must not take for a reaction.
const GRASP_SETTLE_S: f64 = 0.5;

/// Ramp of the hands' target forces to zero before a release opens the grippers, s.
const RELEASE_RAMP_S: f64 = 1.0;

/// A release opens the grippers once each hand's force is below this, N, after the hands were
/// re-held where they are (see [`Grip`])...
const RELEASE_RELAXED_N: f64 = 3.0;

/// ... or after this long, s.
const RELEASE_RELAX_MAX_S: f64 = 1.0;

/// `reach` corrects the hands' grasp poses until the measured poses are within this of them, m...
const REACH_TOLERANCE_M: f64 = 0.001;

/// ... in at most this many corrections...
const REACH_CORRECTIONS: u8 = 3;

/// ... each a move of this long, s, measured this long after the move ends, s...
const REACH_CORRECTION_S: (f64, f64) = (0.3, 0.2);

/// ... and a correction must bring the larger hand error down to at most this fraction of what
/// it was, or the corrections end there. A servo's sag is taken up by the first correction (the
/// hand follows its command); an error the hand does not follow is not the servos'. Measured on
/// the cupboard after a 1 m approach: the hands sat 0.5 and 1.3 mm off, three corrections moved
/// neither hand (the whole-body IK turned the waist 12 mrad instead), and the third pressed the
/// right palm into the side face and turned the cupboard 10 mrad, so its re-grasp after the
/// probes missed. Half: a correction that follows removes nearly all of the error.
const REACH_CONVERGENCE: f64 = 0.5;

/// `reach`: both hands to the pre-grasp then the grasp pose of a grasp pair.
///
/// The joint servos do not put a hand exactly where the IK asks: measured at the cupboard's
/// re-grasp after its probes, both hands sat 5 mm to the robot's right of their commands (the
/// whole upper body, from the servos' compliance), so one palm pressed its face with 40 N and
/// the other stayed 13 mm out, beyond the gripper's 1 cm capture. So once at the grasp pose the
/// leaf measures the hands (encoders and IMU, [`crate::model::BaseEstimator`]) and moves each
/// command by its error, until every hand is within 1 mm of its grasp pose (at most three times,
/// and only while each correction halves the larger error, [`REACH_CONVERGENCE`]).
pub struct Reach {
    pair: In<Rc<str>>,
    move_s: In<f64>,
    approach_s: In<f64>,
    clearance: In<f64>,
    standoff: In<f64>,
    phase: u8,
    /// The grasp poses, and the commands that correct for the servos' error.
    grasp: Option<(HandPair, HandPair)>,
    corrections: u8,
    /// The larger hand error before the last correction, m.
    last_error_m: Option<f64>,
    settled_since_s: Option<f64>,
    /// Each hand's horizontal direction from its pre-grasp to its grasp pose (world), towards
    /// its face, once the approach has begun.
    approach_dir: [Option<nalgebra::Vector3<f64>>; 2],
    /// Hands stopped on the face during the approach or a correction (left where they are,
    /// not corrected again).
    stopped: [bool; 2],
}

impl Reach {
    /// The leaf's declaration.
    pub fn spec() -> LeafSpec {
        LeafSpec {
            name: "reach",
            doc: "Moves both hands to the pre-grasp, then the grasp pose of a grasp pair (whole-body IK checks reach), then corrects each hand's command by its measured error until within 1 mm (at most 3 times; a hand already pressing on something with over 8 N is left as it is). The move to the grasp pose and the corrections are guarded: a hand that pushes on its face with over 8 N along its approach stops where it is.",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input("grasp", PortType::String, "grasp pair name of the object model, or {key}")
                    .with_default_key("grasp"),
                PortSpec::input("move_s", PortType::Float, "duration of the move to the pre-grasp pose, s")
                    .with_default(Value::Float(2.0)),
                PortSpec::input("approach_s", PortType::Float, "duration of the move from the pre-grasp to the grasp pose (clearance_m + standoff_m, about 5 cm), s")
                    .with_default(Value::Float(0.8)),
                PortSpec::input("clearance_m", PortType::Float, "pre-grasp distance out from each side face, m")
                    .with_default(Value::Float(0.04)),
                PortSpec::input("standoff_m", PortType::Float, "grasp pose distance out from the grasp point, m (the palm tip of an inward-turned hand would otherwise press into the face; keep it inside the gripper's capture range)")
                    .with_default(Value::Float(0.008)),
            ],
        }
    }

    /// Builds an instance.
    pub fn make(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        Ok(Box::new(Reach {
            pair: p.input("grasp")?,
            move_s: p.input("move_s")?,
            approach_s: p.input("approach_s")?,
            clearance: p.input("clearance_m")?,
            standoff: p.input("standoff_m")?,
            phase: 0,
            grasp: None,
            corrections: 0,
            last_error_m: None,
            settled_since_s: None,
            approach_dir: [None, None],
            stopped: [false, false],
        }))
    }

    fn goals(&self, ctx: &mut TickCtx<'_, MissionContext>) -> Result<(HandPair, HandPair), String> {
        let name = ctx.read(&self.pair).map_err(|e| e.to_string())?;
        let clearance = ctx.read(&self.clearance).map_err(|e| e.to_string())?;
        let standoff = ctx.read(&self.standoff).map_err(|e| e.to_string())?;
        if !(clearance.is_finite() && clearance >= 0.0 && standoff.is_finite() && standoff >= 0.0) {
            return Err(format!(
                "clearance_m {clearance} and standoff_m {standoff} must be >= 0"
            ));
        }
        let m = ctx.user();
        let pair = m
            .object
            .grasp_pair(&name)
            .ok_or_else(|| format!("object `{}` has no grasp pair `{name}`", m.object.name()))?;
        Ok(grasp_and_pregrasp(
            &m.object,
            pair,
            &m.config.hand_convention,
            standoff,
            clearance,
        ))
    }
}

impl Leaf<MissionContext> for Reach {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        let (goals, dur) = match (self.goals(ctx), ctx.read(&self.move_s)) {
            (Ok(g), Ok(d)) => (g, d),
            (Err(e), _) => return fail(ctx, "reach", e),
            (_, Err(e)) => return fail(ctx, "reach", e.to_string()),
        };
        let (_, pre) = goals;
        if let Err(e) = ctx
            .user()
            .controller
            .move_hands([Some(pre[0]), Some(pre[1])], dur)
        {
            return fail(ctx, "reach", format!("pre-grasp: {e}"));
        }
        self.approach_dir = [None, None];
        self.stopped = [false, false];
        self.phase = 1;
        Status::Running
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        // The approach is guarded: a hand that pushes on the face along its approach with more
        // than CONTACT_FORCE_N stops where it is (measured on the bookshelf's re-grasp after
        // its probes, unguarded: both palms pressed the side faces with 100-150 N and turned
        // the bookshelf 23 mrad, so the left hand then missed its grasp point by 12 mm).
        // So are the corrections after it (measured on the cupboard's re-grasp: a correction
        // that moved both hands by their errors pressed them into the faces with 60-100 N).
        let c = &mut ctx.user().controller;
        for s in Side::BOTH {
            let i = s.index();
            if let Some(dir) = self.approach_dir[i]
                && !self.stopped[i]
                && !c.hand_settled(s)
                && -c.state().hand_wrench[i].force.dot(&dir) > CONTACT_FORCE_N
            {
                c.hold_hand(s);
                self.stopped[i] = true;
            }
        }
        let c = &ctx.user().controller;
        if !(c.hand_settled(Side::Left) && c.hand_settled(Side::Right)) {
            return Status::Running;
        }
        if self.phase == 2 {
            let measured = c.state().hand_pose;
            let wrench = c.state().hand_wrench;
            let now = ctx.now_s();
            let since = *self.settled_since_s.get_or_insert(now);
            if now - since < REACH_CORRECTION_S.1 {
                return Status::Running;
            }
            let Some((goal, mut command)) = self.grasp else {
                return Status::Success;
            };
            // A hand that already presses on something is not pushed further: its grasp pose
            // is inside a face the belief put a little off (measured: 75 N on the speaker
            // cabinet's face when corrected anyway); the grasp's approach handles the rest.
            let error = [0, 1].map(|i| {
                if self.stopped[i] || wrench[i].force.norm() > CONTACT_FORCE_N {
                    nalgebra::Vector3::zeros()
                } else {
                    measured[i].translation.vector - goal[i].translation.vector
                }
            });
            let worst_m = error[0].norm().max(error[1].norm());
            let stalled = self
                .last_error_m
                .is_some_and(|before| worst_m > REACH_CONVERGENCE * before);
            if worst_m <= REACH_TOLERANCE_M || self.corrections >= REACH_CORRECTIONS || stalled {
                return Status::Success;
            }
            self.last_error_m = Some(worst_m);
            for (cmd, e) in command.iter_mut().zip(error) {
                cmd.translation.vector -= e;
            }
            if let Err(e) = ctx
                .user()
                .controller
                .move_hands([Some(command[0]), Some(command[1])], REACH_CORRECTION_S.0)
            {
                return fail(ctx, "reach", format!("grasp pose correction: {e}"));
            }
            self.grasp = Some((goal, command));
            self.corrections += 1;
            self.settled_since_s = None;
            return Status::Running;
        }
        let (goals, dur) = match (self.goals(ctx), ctx.read(&self.approach_s)) {
            (Ok(g), Ok(d)) => (g, d),
            (Err(e), _) => return fail(ctx, "reach", e),
            (_, Err(e)) => return fail(ctx, "reach", e.to_string()),
        };
        let (grasp, pre) = goals;
        if let Err(e) = ctx
            .user()
            .controller
            .move_hands([Some(grasp[0]), Some(grasp[1])], dur)
        {
            return fail(ctx, "reach", format!("grasp pose: {e}"));
        }
        self.stopped = [false, false];
        self.approach_dir = [0, 1].map(|i| {
            let mut d = grasp[i].translation.vector - pre[i].translation.vector;
            d.z = 0.0;
            d.try_normalize(1e-6)
        });
        self.grasp = Some((grasp, grasp));
        self.corrections = 0;
        self.last_error_m = None;
        self.settled_since_s = None;
        self.phase = 2;
        Status::Running
    }

    fn on_halted(&mut self, ctx: &mut TickCtx<'_, MissionContext>) {
        ctx.user().controller.hold();
        self.phase = 0;
    }
}

/// `grasp` / `release`: closes or opens both grippers and waits for the holding flags.
pub struct Grip {
    close: bool,
    /// Grasp only: how far a hand that has not caught may move on towards the other, m.
    approach_m: Option<In<f64>>,
    /// Grasp only: the guarded approach, once started, and the grasp's time-out, s.
    approach: Option<(GraspApproach, f64)>,
    start_s: f64,
    held_since_s: Option<f64>,
    /// Release only: the hands' target forces are still ramping down.
    unloading: bool,
    /// Release only: since when, s, the hands have been re-held where they are, to let the
    /// grasps relax before the grippers open.
    relaxing_since_s: Option<f64>,
    /// Release only: the held hands' midpoint when the release began, world frame, m.
    release_mid_m: Option<nalgebra::Vector3<f64>>,
}

/// The midpoint of the two hands' measured grasp frames if both grippers hold, world frame, m.
fn held_midpoint(c: &crate::control::controller::Controller) -> Option<nalgebra::Vector3<f64>> {
    let st = c.state();
    (st.holding[0] && st.holding[1])
        .then(|| 0.5 * (st.hand_pose[0].translation.vector + st.hand_pose[1].translation.vector))
}

impl Grip {
    /// The declaration of `grasp` (`close`) or `release`.
    pub fn spec(close: bool) -> LeafSpec {
        LeafSpec {
            name: if close { "grasp" } else { "release" },
            doc: if close {
                "Closes both grippers; a hand that does not catch at once moves on towards the other (approach_m, 1 cm/s) until it catches or presses the face with 8 N; one that presses the face without catching slides along it, 12 mm to each side at 1 cm/s, until it catches. Succeeds 0.5 s after both report holding, fails if they do not within 1 s after the approach and the search."
            } else {
                "Re-holds the hands where they are at the default impedance, ramps their target forces to zero (over 1 s, starting 1 s after the request; at once if already zero), lets them give way until each feels under 3 N (at most 1 s), then opens both grippers; succeeds when neither holds, fails 1 s after opening if one still does."
            },
            kind: LeafKind::Action,
            ports: if close {
                vec![PortSpec::input("approach_m", PortType::Float, "how far a hand whose gripper has not caught may move on towards the other hand, at 1 cm/s, until it catches or pushes the face with 8 N, m (0: no approach)")
                    .with_default(Value::Float(0.012))]
            } else {
                vec![]
            },
        }
    }

    /// Builds a `grasp`.
    pub fn make_grasp(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        let mut g = Grip::new(true);
        g.approach_m = Some(p.input("approach_m")?);
        Ok(Box::new(g))
    }

    /// Builds a `release` (`close` false), or a `grasp` without the guarded approach (`close`
    /// true; [`Grip::make_grasp`] reads the approach from its port).
    pub fn make(close: bool) -> Box<dyn Leaf<MissionContext>> {
        Box::new(Grip::new(close))
    }

    fn new(close: bool) -> Grip {
        Grip {
            close,
            approach_m: None,
            approach: None,
            start_s: 0.0,
            held_since_s: None,
            unloading: false,
            relaxing_since_s: None,
            release_mid_m: None,
        }
    }
}

impl Leaf<MissionContext> for Grip {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        self.start_s = ctx.now_s();
        self.held_since_s = None;
        let req = if self.close {
            GripRequest::Grasp
        } else {
            GripRequest::Release
        };
        let c = &mut ctx.user().controller;
        self.unloading = !self.close;
        self.relaxing_since_s = None;
        if !self.close
            && let Err(e) = c.soften_hold()
        {
            return fail(ctx, "release", e.to_string());
        }
        self.approach = None;
        self.release_mid_m = if self.close { None } else { held_midpoint(c) };
        for s in Side::BOTH {
            if self.close {
                c.grip(s, req);
            } else {
                // Unload before opening: the target force ramps to zero (eq. (28) moves the
                // CoM back with it, along the planned ramp preview control sees); opening at
                // once under load let the CoM target jump by f h / (m g) (measured: the robot
                // fell releasing the paper carton after a 100 N disturbance).
                let _ = c.set_estimator(s, None);
                if let Err(e) = c.set_target_force(s, Default::default(), RELEASE_RAMP_S) {
                    return fail(ctx, "release", e.to_string());
                }
            }
        }
        Status::Running
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        if self.unloading {
            let now = ctx.now_s();
            let c = &mut ctx.user().controller;
            if !(c.force_settled(Side::Left) && c.force_settled(Side::Right)) {
                return Status::Running;
            }
            self.unloading = false;
            self.start_s = now;
            // While the forces ramped down the object moved with the held hands (a low-friction
            // carton slid 4 cm, measured): carry the belief along by the hands' horizontal
            // travel, so a re-grasp reaches for where it is now.
            if let (Some(m0), Some(m1)) = (self.release_mid_m, held_midpoint(c)) {
                let mut d = m1 - m0;
                d.z = 0.0;
                let m = ctx.user();
                let pose = nalgebra::Translation3::from(d) * *m.object.pose();
                m.set_object_pose(pose);
                if d.norm() > 1e-3 {
                    m.record.note(
                        now,
                        format!(
                            "release: the object moved {:+.3} m, {:+.3} m with the hands while they unloaded",
                            d.x, d.y
                        ),
                    );
                }
            }
            // With the target at zero the impedance offset of eq. (27) still holds the hands
            // off their references, by as much as the held object's friction allows (2.85 cm
            // after Fig. 16's push: 11.4 N per hand at 400 N/m). Dropping it as the grippers
            // open sprang the hands back by that much in one period, which jerked the whole
            // body (a foot lifted 2.6 cm and slid back 4.5 cm, measured, and the re-grasp then
            // reached 4.5 cm short). So the hands are first re-held where they are commanded,
            // with a fresh impedance (offset zero) and a zero target: each gives way to what
            // its grasp still pulls until the force is gone, then the grippers open with
            // nothing to spring back.
            if let Err(e) = ctx.user().controller.soften_hold() {
                return fail(ctx, "release", e.to_string());
            }
            self.relaxing_since_s = Some(now);
            return Status::Running;
        }
        if let Some(since) = self.relaxing_since_s {
            let now = ctx.now_s();
            let c = &mut ctx.user().controller;
            let relaxed = Side::BOTH
                .iter()
                .all(|s| c.state().hand_wrench[s.index()].force.norm() < RELEASE_RELAXED_N);
            if !relaxed && now - since < RELEASE_RELAX_MAX_S {
                return Status::Running;
            }
            self.relaxing_since_s = None;
            self.start_s = now;
            // The hands stay held at their commands, now with the small offset they relaxed by.
            c.hold();
            for s in Side::BOTH {
                let _ = c.set_impedance(s, false);
                c.grip(s, GripRequest::Release);
            }
            return Status::Running;
        }
        let holding = ctx.user().controller.state().holding;
        // A grip request lasts one control period: repeat it until the grippers answer.
        let req = if self.close {
            GripRequest::Grasp
        } else {
            GripRequest::Release
        };
        for s in Side::BOTH {
            if holding[s.index()] != self.close {
                ctx.user().controller.grip(s, req);
            }
        }
        let mut timeout_s = GRIP_TIMEOUT_S;
        if self.close {
            // A hand that did not catch at once approaches on (grasp_approach).
            if self.approach.is_none() {
                let allowance_m = match &self.approach_m {
                    Some(port) => match ctx.read(port) {
                        Ok(v) if v.is_finite() && v >= 0.0 => v,
                        Ok(v) => return fail(ctx, "grasp", format!("approach_m {v} must be >= 0")),
                        Err(e) => return fail(ctx, "grasp", e.to_string()),
                    },
                    None => 0.0,
                };
                match GraspApproach::start(&mut ctx.user().controller, holding, allowance_m) {
                    Ok((a, duration_s)) => {
                        self.approach = Some((a, GRIP_TIMEOUT_S + duration_s + SEARCH_S))
                    }
                    Err(e) => return fail(ctx, "grasp", e),
                }
            }
            if let Some((a, t)) = &mut self.approach {
                a.update(&mut ctx.user().controller, holding);
                timeout_s = *t;
            }
        }
        let done = if self.close {
            holding.iter().all(|h| *h)
        } else {
            holding.iter().all(|h| !*h)
        };
        if done && !self.close {
            return Status::Success;
        }
        if done {
            if self.held_since_s.is_none() {
                // The grasp spring closes at the measured hand pose while the servos still
                // converge on the commanded one: a few tenths of a millimetre against the
                // grasp's stiffness is tens of newtons of squeeze. Impedance on with a zero
                // target (eq. 27) lets the hands give way to it during the settle time, so a
                // probe starts from a relaxed grasp.
                for s in Side::BOTH {
                    if let Err(e) = ctx.user().controller.set_impedance(s, true) {
                        return fail(ctx, "grasp", e.to_string());
                    }
                }
            }
            let since = *self.held_since_s.get_or_insert(ctx.now_s());
            return if ctx.now_s() - since >= GRASP_SETTLE_S {
                Status::Success
            } else {
                Status::Running
            };
        }
        self.held_since_s = None;
        if ctx.now_s() - self.start_s > timeout_s {
            let what = if self.close { "grasp" } else { "release" };
            return fail(
                ctx,
                what,
                format!("grippers report holding {holding:?} after {timeout_s} s"),
            );
        }
        Status::Running
    }
}
