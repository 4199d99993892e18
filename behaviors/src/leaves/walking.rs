//! The walking leaves (issue 13): `walk_to` (a goal pose for the feet's middle frame, in the
//! world, relative to the robot, or relative to the object) and `step` (one footstep).
//!
//! Both hand the footsteps to the controller's gait ([`crate::control::gait`]) and succeed when
//! the walk's plan is over (the CoM settled over both feet). A halted walk is not cut short:
//! a robot cannot stop in mid-swing, so the plan under way finishes while the tree moves on,
//! and the next walk request waits for it (it fails with "a walk is already under way").

use std::rc::Rc;

use haul_engine::{
    In, Leaf, LeafKind, LeafSpec, PortIndex, PortSpec, PortType, Status, TickCtx, Value,
};
use nalgebra::{Isometry3, Translation3, UnitQuaternion};

use crate::control::gait::Footstep;
use crate::control::gait::footstep_planner::{middle_frame, yaw_of};
use crate::leaves::context::MissionContext;
use crate::leaves::fail;
use crate::robot_io::Side;

/// Frames a `walk_to` goal may be given in.
const FRAMES: &[&str] = &["world", "robot", "object", "grasp", "near_face"];

/// `walk_to`: walks the feet's middle frame to a goal pose.
pub struct WalkTo {
    x: In<f64>,
    y: In<f64>,
    yaw: In<f64>,
    frame: In<Rc<str>>,
    grasp: In<Rc<str>>,
    carry: In<bool>,
}

impl WalkTo {
    /// The leaf's declaration.
    pub fn spec() -> LeafSpec {
        LeafSpec {
            name: "walk_to",
            doc: "Walks so that the middle frame of the feet (halfway between the soles, facing their mean yaw) ends at (x_m, y_m) facing yaw_rad, in the world, relative to where the robot stands now (`robot`: x forward, y left), relative to the object's believed frame (`object`), relative to a grasp pair (`grasp`: origin on the floor under the midpoint of its two points, axes the object's heading), or relative to the object's near face (`near_face`: origin on the floor at the middle of the face of its boxes nearest the robot, axes the object's heading), e.g. the probing stance `{frame: near_face, x_m: -0.28}`. Footsteps are planned within the gait's stride, side and turn limits; success when the robot stands still at the goal, at once if it already stands there. With carry: true the hands' references move with the body (a held object is carried, a pushed one is pushed along).",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input(
                    "x_m",
                    PortType::Float,
                    "goal x of the feet's middle frame, m (in `frame`)",
                )
                .with_default(Value::Float(0.0)),
                PortSpec::input("y_m", PortType::Float, "goal y, m (in `frame`)")
                    .with_default(Value::Float(0.0)),
                PortSpec::input(
                    "yaw_rad",
                    PortType::Float,
                    "goal heading about z, rad, counter-clockwise (in `frame`)",
                )
                .with_default(Value::Float(0.0)),
                PortSpec::input(
                    "frame",
                    PortType::Enum(FRAMES),
                    "frame of the goal: world | robot | object | grasp | near_face",
                )
                .with_default(Value::Str("world".into())),
                PortSpec::input(
                    "grasp",
                    PortType::String,
                    "grasp pair of the object model, for frame: grasp",
                )
                .with_default(Value::Str("".into())),
                PortSpec::input(
                    "carry",
                    PortType::Bool,
                    "move the hands' references with the body while walking",
                )
                .with_default(Value::Bool(false)),
            ],
        }
    }

    /// Builds an instance.
    pub fn make(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        Ok(Box::new(WalkTo {
            x: p.input("x_m")?,
            y: p.input("y_m")?,
            yaw: p.input("yaw_rad")?,
            frame: p.input("frame")?,
            grasp: p.input("grasp")?,
            carry: p.input("carry")?,
        }))
    }

    fn goal(
        &self,
        ctx: &mut TickCtx<'_, MissionContext>,
    ) -> Result<(Isometry3<f64>, bool), String> {
        let r = |e: haul_engine::PortError| e.to_string();
        let x = ctx.read(&self.x).map_err(r)?;
        let y = ctx.read(&self.y).map_err(r)?;
        let yaw = ctx.read(&self.yaw).map_err(r)?;
        let frame = ctx.read(&self.frame).map_err(r)?;
        let carry = ctx.read(&self.carry).map_err(r)?;
        let grasp = ctx.read(&self.grasp).map_err(r)?;
        let local = flat_pose(x, y, yaw);
        let m = ctx.user();
        let base = match &*frame {
            "world" => Isometry3::identity(),
            "robot" => {
                let feet = m
                    .controller
                    .stance()
                    .ok_or("the controller has not started")?;
                middle_frame(&feet)
            }
            "object" => {
                let p = m.object.pose();
                flat_pose(p.translation.x, p.translation.y, yaw_of(p))
            }
            "near_face" => {
                // The face of the object's boxes nearest the robot: the least x of any box in
                // the object frame (x points away from a robot that faces it).
                let p = *m.object.pose();
                let near = m
                    .object
                    .boxes()
                    .iter()
                    .map(|b| b.center[0] - 0.5 * b.size[0])
                    .fold(f64::INFINITY, f64::min);
                if !near.is_finite() {
                    return Err("there is no object in this world to walk up to".into());
                }
                let w = p * nalgebra::Point3::new(near, 0.0, 0.0);
                flat_pose(w.x, w.y, yaw_of(&p))
            }
            _ => {
                let pair = m.object.grasp_pair(&grasp).ok_or_else(|| {
                    format!("object `{}` has no grasp pair `{grasp}`", m.object.name())
                })?;
                let p = m.object.pose();
                let mid = nalgebra::Point3::from(
                    (nalgebra::Vector3::from(pair.left) + nalgebra::Vector3::from(pair.right))
                        * 0.5,
                );
                let w = p * mid;
                flat_pose(w.x, w.y, yaw_of(p))
            }
        };
        Ok((base * local, carry))
    }
}

/// Running while the controller walks, then success (the plan's final hold is over).
fn until_walked(ctx: &mut TickCtx<'_, MissionContext>) -> Status {
    if ctx.user().controller.walking() {
        Status::Running
    } else {
        Status::Success
    }
}

/// A flat pose at (x, y) facing `yaw_rad`.
fn flat_pose(x: f64, y: f64, yaw_rad: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(x, y, 0.0),
        UnitQuaternion::from_euler_angles(0.0, 0.0, yaw_rad),
    )
}

impl Leaf<MissionContext> for WalkTo {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        let (goal, carry) = match self.goal(ctx) {
            Ok(g) => g,
            Err(e) => return fail(ctx, "walk_to", e),
        };
        let c = &mut ctx.user().controller;
        match c.walk_to(goal.translation.x, goal.translation.y, yaw_of(&goal), carry) {
            Ok(0) => Status::Success,
            Ok(n) => {
                tracing::info!(target: "haul_behaviors::leaves", steps = n, "walk_to: walking");
                Status::Running
            }
            Err(e) => fail(ctx, "walk_to", e.to_string()),
        }
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        until_walked(ctx)
    }

    fn on_halted(&mut self, _ctx: &mut TickCtx<'_, MissionContext>) {}
}

/// `step`: one footstep.
pub struct Step {
    side: In<Rc<str>>,
    dx: In<f64>,
    dy: In<f64>,
    dyaw: In<f64>,
    carry: In<bool>,
}

impl Step {
    /// The leaf's declaration.
    pub fn spec() -> LeafSpec {
        LeafSpec {
            name: "step",
            doc: "One footstep: the `side` foot moves by (dx_m, dy_m) and turns by dyaw_rad from where it stands, in the axes of the feet's middle frame (x forward, y left). The other foot stays. Success when the robot stands still on both feet again.",
            kind: LeafKind::Action,
            ports: vec![
                PortSpec::input(
                    "side",
                    PortType::Enum(&["left", "right"]),
                    "the foot that steps: left | right",
                ),
                PortSpec::input(
                    "dx_m",
                    PortType::Float,
                    "forward displacement of the foot, m",
                )
                .with_default(Value::Float(0.0)),
                PortSpec::input(
                    "dy_m",
                    PortType::Float,
                    "leftward displacement of the foot, m",
                )
                .with_default(Value::Float(0.0)),
                PortSpec::input(
                    "dyaw_rad",
                    PortType::Float,
                    "turn of the foot, rad, counter-clockwise",
                )
                .with_default(Value::Float(0.0)),
                PortSpec::input(
                    "carry",
                    PortType::Bool,
                    "move the hands' references with the body",
                )
                .with_default(Value::Bool(false)),
            ],
        }
    }

    /// Builds an instance.
    pub fn make(p: &PortIndex<'_>) -> Result<Box<dyn Leaf<MissionContext>>, String> {
        Ok(Box::new(Step {
            side: p.input("side")?,
            dx: p.input("dx_m")?,
            dy: p.input("dy_m")?,
            dyaw: p.input("dyaw_rad")?,
            carry: p.input("carry")?,
        }))
    }

    fn footstep(&self, ctx: &mut TickCtx<'_, MissionContext>) -> Result<(Footstep, bool), String> {
        let r = |e: haul_engine::PortError| e.to_string();
        let side = match &*ctx.read(&self.side).map_err(r)? {
            "left" => Side::Left,
            _ => Side::Right,
        };
        let (dx, dy, dyaw) = (
            ctx.read(&self.dx).map_err(r)?,
            ctx.read(&self.dy).map_err(r)?,
            ctx.read(&self.dyaw).map_err(r)?,
        );
        let carry = ctx.read(&self.carry).map_err(r)?;
        let gait = ctx.user().controller.config().gait;
        if dx.abs() > gait.max_stride_m
            || dy.abs() > gait.max_side_m
            || dyaw.abs() > gait.max_turn_rad
        {
            return Err(format!(
                "a step of ({dx} m, {dy} m, {dyaw} rad) is beyond the gait's limits ({} m, {} m, {} rad)",
                gait.max_stride_m, gait.max_side_m, gait.max_turn_rad
            ));
        }
        let feet = ctx
            .user()
            .controller
            .stance()
            .ok_or("the controller has not started")?;
        let mid = middle_frame(&feet);
        let foot = feet[side.index()];
        let shift = mid.rotation * nalgebra::Vector3::new(dx, dy, 0.0);
        let pose = Isometry3::from_parts(
            Translation3::from(foot.translation.vector + shift),
            UnitQuaternion::from_euler_angles(0.0, 0.0, dyaw) * foot.rotation,
        );
        Ok((Footstep { side, pose }, carry))
    }
}

impl Leaf<MissionContext> for Step {
    fn on_start(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        let (fs, carry) = match self.footstep(ctx) {
            Ok(f) => f,
            Err(e) => return fail(ctx, "step", e),
        };
        match ctx.user().controller.walk(vec![fs], carry) {
            Ok(()) => Status::Running,
            Err(e) => fail(ctx, "step", e.to_string()),
        }
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_, MissionContext>) -> Status {
        until_walked(ctx)
    }

    fn on_halted(&mut self, _ctx: &mut TickCtx<'_, MissionContext>) {}
}
