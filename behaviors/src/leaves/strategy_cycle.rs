//! One cycle of a strategy's motion for `execute_strategy`: planning it from the object's
//! believed pose and handing it to the controller ([`begin_cycle`]), and believing where the
//! object is when it ends ([`believed_after_cycle`]).

use nalgebra::{Isometry3, Vector3};

use crate::control::controller::ControlError;
use crate::control::pose_reference::PoseReference;
use crate::leaves::context::MissionContext;
use crate::leaves::execute_strategy::MAX_ROTATION_PIECE_RAD;
use crate::object_model::GraspPair;
use crate::robot_io::Side;
use crate::strategy::{AxisSpec, HandConvention, MotionPlan, MotionSpec, Step, hand_poses};

/// One cycle's plan, with the hands' trajectories and the motion watch handed to the controller.
pub(crate) struct CyclePlan {
    /// The cycle's object motion.
    pub plan: MotionPlan,
    /// Fixed offsets of the hands' references from the calculator's hand poses.
    pub corr: [Isometry3<f64>; 2],
}

/// Why a cycle could not start.
pub(crate) struct CycleRefused {
    /// The whole-body IK found a hand pose of the cycle out of reach.
    pub out_of_reach: bool,
    /// What refused it.
    pub message: String,
}

impl From<String> for CycleRefused {
    fn from(message: String) -> Self {
        CycleRefused {
            out_of_reach: false,
            message,
        }
    }
}

/// Plans one cycle of `motion` from the object's believed pose, starting at `t0`, and hands it
/// to the controller: the hands' sampled trajectories and the motion-error watch.
pub(crate) fn begin_cycle(
    m: &mut MissionContext,
    motion: &MotionSpec,
    heading0_rad: f64,
    pair: &GraspPair,
    conv: &HandConvention,
    t0: f64,
    first: bool,
) -> Result<CyclePlan, CycleRefused> {
    let pose0 = *m.object.pose();
    let mut steps = motion.steps.clone();
    if motion.keep_heading {
        // The heading lost since the strategy started, taken back by the cycle's last turn
        // about the vertical, at most half of it (its reach was planned for that turn).
        let lost = wrap_angle(pose0.rotation.euler_angles().2 - heading0_rad);
        if let Some(Step::Rotate(r)) = steps
            .iter_mut()
            .rev()
            .find(|s| matches!(s, Step::Rotate(r) if r.axis == AxisSpec::Vertical))
        {
            let cap = 0.5 * r.angle_rad.abs();
            r.angle_rad -= lost.clamp(-cap, cap);
        }
    }
    let one = MotionSpec {
        cycles: 1,
        steps,
        ..motion.clone()
    };
    let plan = MotionPlan::new(&one, &m.object, &pose0, t0)
        .map_err(|e| CycleRefused::from(e.to_string()))?;
    let nominal0 = hand_poses(&pose0, pair, conv);
    // Where the new trajectory starts. The first cycle starts at the hands' commands: the
    // strategy's impedance is built afresh right after, with a zero offset, so the command is
    // where the reference must begin. A later cycle starts at the hands' references: the
    // running impedance keeps its offset of eq. (27) and adds it on top of the new trajectory
    // (starting at the command, a cycle that ended under 20 N at 2000 N/m jumped 1 cm and the
    // grasp slipped, measured).
    let c = &m.controller;
    let cmd0: [Isometry3<f64>; 2] = std::array::from_fn(|i| {
        let s = if i == 0 { Side::Left } else { Side::Right };
        let command = c.state().hand_command[i];
        if first {
            command
        } else {
            c.hand_reference(s).unwrap_or(command)
        }
    });
    let corr: [Isometry3<f64>; 2] = std::array::from_fn(|i| nominal0[i].inverse() * cmd0[i]);
    let times = sample_times(t0, &one.steps, 1);
    let mut hands: [Vec<(f64, Isometry3<f64>)>; 2] = [Vec::new(), Vec::new()];
    let mut displacement = Vec::with_capacity(times.len());
    for &t in &times {
        let pose = plan.sample(t).pose;
        let hp = hand_poses(&pose, pair, conv);
        for (i, h) in hands.iter_mut().enumerate() {
            h.push((t, hp[i] * corr[i]));
        }
        displacement.push((t, pose * pose0.inverse()));
    }
    let c = &mut m.controller;
    c.follow_hand_trajectories(hands)
        .map_err(|e| CycleRefused {
            out_of_reach: matches!(e, ControlError::OutOfReach { .. }),
            message: format!("hands: {e}"),
        })?;
    c.watch_motion(PoseReference::Samples(displacement))
        .map_err(|e| CycleRefused::from(e.to_string()))?;
    Ok(CyclePlan { plan, corr })
}

/// `a` wrapped into (−π, π], rad.
pub(crate) fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(std::f64::consts::TAU);
    if w > std::f64::consts::PI {
        w - std::f64::consts::TAU
    } else {
        w
    }
}

/// The object's pose at the end of a cycle, from the held hands: the plan's end pose turned
/// about the vertical by the heading error of the line between the two hands, and moved to
/// where the hands hold the grasp points. Tilt and height stay the plan's: a hand's orientation
/// and height carry the grasp's compliance (a 0.02 rad give at a grasp 1 m up would misplace
/// the base by 2 cm), while the two hands' positions fix the heading and the horizontal place.
pub(crate) fn believed_after_cycle(
    m: &MissionContext,
    plan: &MotionPlan,
    corr: &[Isometry3<f64>; 2],
    pair: &GraspPair,
) -> Isometry3<f64> {
    let plan_end = plan.end_pose();
    let measured = m.controller.state().hand_pose;
    let held: [Vector3<f64>; 2] =
        std::array::from_fn(|i| (measured[i] * corr[i].inverse()).translation.vector);
    let points = [Vector3::from(pair.left), Vector3::from(pair.right)];
    let planned = plan_end.rotation * (points[0] - points[1]);
    let seen = held[0] - held[1];
    let dyaw =
        (planned.x * seen.y - planned.y * seen.x).atan2(planned.x * seen.x + planned.y * seen.y);
    let rot =
        nalgebra::UnitQuaternion::from_axis_angle(&Vector3::z_axis(), dyaw) * plan_end.rotation;
    let mut t = 0.5
        * (0..2)
            .map(|i| held[i] - rot * points[i])
            .sum::<Vector3<f64>>();
    t.z = plan_end.translation.vector.z;
    Isometry3::from_parts(nalgebra::Translation3::from(t), rot)
}

/// Sample times of the plan: step boundaries, rotations cut into pieces.
pub(crate) fn sample_times(plan_t0: f64, steps: &[Step], cycles: usize) -> Vec<f64> {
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
