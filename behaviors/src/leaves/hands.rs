//! The hand leaves: `reach` (pre-grasp, then grasp pose), `grasp`, `release`.

use std::rc::Rc;

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, PortIndex, PortSpec, PortType, Status, TickCtx, Value,
};

use crate::leaves::context::MissionContext;
use crate::leaves::fail;
use crate::leaves::geometry::{HandPair, grasp_and_pregrasp};
use crate::robot_io::{GripRequest, Side};

/// Sim time a gripper gets to report that it holds, or has let go, s.
const GRIP_TIMEOUT_S: f64 = 1.0;

/// Time after both grippers report holding before `grasp` succeeds, s: the grasp closes with a
/// force transient (measured up to 18 N on the wrist, decaying within a few tenths of a second)
/// that a probe must not take for a reaction.
const GRASP_SETTLE_S: f64 = 0.5;

/// Ramp of the hands' target forces to zero before a release opens the grippers, s.
const RELEASE_RAMP_S: f64 = 1.0;

/// `reach`: both hands to the pre-grasp then the grasp pose of a grasp pair.
pub struct Reach {
    pair: In<Rc<str>>,
    move_s: In<f64>,
    clearance: In<f64>,
    standoff: In<f64>,
    phase: u8,
}

impl Reach {
    /// The leaf's declaration.
    pub fn spec() -> LeafSpec {
        LeafSpec {
            name: "reach",
            doc: "Moves both hands to the pre-grasp, then the grasp pose of a grasp pair (whole-body IK checks reach).",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input("grasp", PortType::String, "grasp pair name of the object model, or {key}")
                    .with_default_key("grasp"),
                PortSpec::input("move_s", PortType::Float, "duration of each of the two moves, s")
                    .with_default(Value::Float(2.0)),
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
            clearance: p.input("clearance_m")?,
            standoff: p.input("standoff_m")?,
            phase: 0,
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
        self.phase = 1;
        Status::Running
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        let c = &ctx.user().controller;
        if !(c.hand_settled(Side::Left) && c.hand_settled(Side::Right)) {
            return Status::Running;
        }
        if self.phase == 2 {
            return Status::Success;
        }
        let (goals, dur) = match (self.goals(ctx), ctx.read(&self.move_s)) {
            (Ok(g), Ok(d)) => (g, d),
            (Err(e), _) => return fail(ctx, "reach", e),
            (_, Err(e)) => return fail(ctx, "reach", e.to_string()),
        };
        let (grasp, _) = goals;
        if let Err(e) = ctx
            .user()
            .controller
            .move_hands([Some(grasp[0]), Some(grasp[1])], dur)
        {
            return fail(ctx, "reach", format!("grasp pose: {e}"));
        }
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
    start_s: f64,
    held_since_s: Option<f64>,
    /// Release only: the hands' target forces are still ramping down.
    unloading: bool,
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
                "Closes both grippers; succeeds 0.5 s after both report holding, fails if they do not within 1 s."
            } else {
                "Ramps the hands' target forces to zero (1 s, after the preview window), then opens both grippers; succeeds when neither holds, fails 1 s after opening if one still does."
            },
            kind: LeafKind::Action,
            ports: vec![],
        }
    }

    /// Builds an instance.
    pub fn make(close: bool) -> Box<dyn Leaf<MissionContext>> {
        Box::new(Grip {
            close,
            start_s: 0.0,
            held_since_s: None,
            unloading: false,
            release_mid_m: None,
        })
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
            let c = &mut ctx.user().controller;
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
        if ctx.now_s() - self.start_s > GRIP_TIMEOUT_S {
            let what = if self.close { "grasp" } else { "release" };
            return fail(
                ctx,
                what,
                format!("grippers report holding {holding:?} after {GRIP_TIMEOUT_S} s"),
            );
        }
        Status::Running
    }
}
