//! One cycle of a strategy's motion for `execute_strategy`: planning it from the object's
//! believed pose and handing it to the controller ([`begin_cycle`]), and believing where the
//! object is when it ends ([`believed_after_cycle`]).

use nalgebra::{Isometry3, Vector3};

use crate::control::controller::ControlError;
use crate::control::gait::footstep_planner::{middle_frame, plan_footsteps, yaw_of};
use crate::control::pose_reference::PoseReference;
use crate::leaves::context::MissionContext;
use crate::leaves::execute_strategy::MAX_ROTATION_PIECE_RAD;
use crate::object_model::GraspPair;
use crate::robot_io::Side;
use crate::strategy::{
    AxisSpec, HandConvention, MotionPlan, MotionSpec, Step, Walk, WalkTarget, hand_poses,
};

/// One cycle's plan, with the hands' trajectories and the motion watch handed to the controller.
pub(crate) struct CyclePlan {
    /// The cycle's object motion.
    pub plan: MotionPlan,
    /// Fixed offsets of the hands from the calculator's hand poses at the part's start, for
    /// believing where the object is from the hands at its end ([`believed_after_cycle`]).
    /// With a goal they are the *measured* hands' offsets, so that the belief moves exactly as
    /// the measured hands did over the part. Without one they are the references' offsets,
    /// as before walking existed (standing, the plan's frame is the estimate's).
    ///
    /// Why measured: the references live in the frame of the feet the plan put down, the
    /// measured hands in the frame of the feet the base estimate anchored where they landed.
    /// After walking the two differ (see `stance_goal`), and a belief made of a measured pose
    /// and a reference's offset moved by that difference at every part, though the object
    /// stood still (measured on the cupboard: 7-20 mm per stance walk, adding up).
    pub corr: [Isometry3<f64>; 2],
    /// End time of the cycle's first step that moves the object or holds it (walk steps
    /// skipped), s: the motion that loads the object first.
    pub first_step_end_s: f64,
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

/// Which part of a cycle to plan. A `walk: {to: stance}` step runs as a part of its own, before
/// the rest of its cycle: the object rests on its base while the robot steps, so the hands hold
/// it softly at zero target force (`execute_strategy`), and the cycle's motion is then planned
/// from where the hands say the object rests after the walk, not from where it was before.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Part {
    /// The cycle's walk to the stance alone.
    StanceWalk,
    /// The cycle's other steps: the object's motion and any carried walk.
    Motion,
}

fn is_stance_walk(s: &Step) -> bool {
    matches!(s, Step::Walk(w) if !w.carries())
}

/// The steps of one part of a cycle of `motion` planned from `pose0`: walk targets resolved
/// against the goal, translations shortened under `until_goal`, and (the motion part) the last
/// turn corrected by `keep_heading`.
pub(crate) fn part_steps(
    motion: &MotionSpec,
    pose0: &Isometry3<f64>,
    walking: &CycleWalking,
    part: Part,
) -> Result<Vec<Step>, CycleRefused> {
    let mut steps = motion.steps.clone();
    resolve_goal(&mut steps, motion, pose0, walking.goal)?;
    steps.retain(|s| is_stance_walk(s) == (part == Part::StanceWalk));
    if part == Part::Motion && motion.keep_heading {
        // The heading lost since the strategy started, taken back by the cycle's last turn
        // about the vertical, at most half of it (its reach was planned for that turn).
        let lost = wrap_angle(pose0.rotation.euler_angles().2 - walking.heading0_rad);
        if let Some(Step::Rotate(r)) = steps
            .iter_mut()
            .rev()
            .find(|s| matches!(s, Step::Rotate(r) if r.axis == AxisSpec::Vertical))
        {
            let cap = 0.5 * r.angle_rad.abs();
            r.angle_rad -= lost.clamp(-cap, cap);
        }
    }
    Ok(steps)
}

/// Whether the next cycle of `motion` starts with a walk to its stance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum StanceWalkDue {
    /// No walk: the strategy has none, no goal is set (without a goal walks are left out), or
    /// the feet already stand at the stance relative to the object's believed pose.
    No,
    /// The stance is within the walk's `skip_within_m` and `skip_within_rad`: the cycle starts
    /// from where the feet stand, and walks only if it is out of the arms' reach from there.
    Skippable,
    /// The walk has footsteps to take.
    Yes,
}

/// Whether the next cycle of `motion` starts with a walk to the stance ([`StanceWalkDue`]).
pub(crate) fn stance_walk_due(
    m: &MissionContext,
    motion: &MotionSpec,
    walking: &CycleWalking,
) -> Result<StanceWalkDue, CycleRefused> {
    let walk = motion.steps.iter().find_map(|s| match s {
        Step::Walk(w) if !w.carries() => Some(*w),
        _ => None,
    });
    let Some(walk) = walk.filter(|_| walking.goal.is_some()) else {
        return Ok(StanceWalkDue::No);
    };
    let c = &m.controller;
    let feet = c
        .stance()
        .ok_or("the controller has not started".to_string())?;
    let goal = stance_goal(m, m.object.pose(), walking, 0.0)?;
    let steps = plan_footsteps(
        &feet,
        goal.translation.x,
        goal.translation.y,
        yaw_of(&goal),
        &c.config().gait,
    )
    .map_err(|e| CycleRefused::from(format!("walk: {e}")))?;
    if steps.is_empty() {
        return Ok(StanceWalkDue::No);
    }
    let from = middle_frame(&feet);
    let off = goal.translation.vector - from.translation.vector;
    let turn = wrap_angle(yaw_of(&goal) - yaw_of(&from));
    let within = off.xy().norm() <= walk.skip_within_m && turn.abs() <= walk.skip_within_rad;
    Ok(if within {
        StanceWalkDue::Skippable
    } else {
        StanceWalkDue::Yes
    })
}

/// Where the feet's middle frame must stand, in the frame the footsteps are planned in, to be
/// at the strategy's starting stance relative to the object at `object` (believed from the
/// hands, so in the frame of the base estimate).
///
/// The footstep planner starts from the feet the plan put down ([`Controller::stance`]); the
/// object is seen through the measured hands, whose frame puts the feet where they really
/// landed ([`Controller::estimated_feet`]). The two differ by every step's landing error,
/// which adds up over walks (measured on the cupboard: 52 mm and 0.05 rad after ten stance
/// walks), so the goal is mapped from the estimate's frame into the plan's by the transform
/// between the two middle frames; without it each walk ended that much short of the stance
/// and the eleventh cycle was out of the arms' reach.
///
/// `lead_m` moves the stance that far towards the object along its heading ([`Walk::lead_m`]).
///
/// [`Controller::stance`]: crate::control::controller::Controller::stance
/// [`Controller::estimated_feet`]: crate::control::controller::Controller::estimated_feet
fn stance_goal(
    m: &MissionContext,
    object: &Isometry3<f64>,
    walking: &CycleWalking,
    lead_m: f64,
) -> Result<Isometry3<f64>, CycleRefused> {
    let c = &m.controller;
    let planned = c
        .stance()
        .ok_or("the controller has not started".to_string())?;
    let estimated = c.estimated_feet().unwrap_or(planned);
    let plan_from_estimate = middle_frame(&planned) * middle_frame(&estimated).inverse();
    let flat = Isometry3::from_parts(
        nalgebra::Translation3::from(object.translation.vector),
        crate::strategy::trajectory::heading_rotation(object),
    );
    let lead = nalgebra::Translation3::new(lead_m, 0.0, 0.0);
    Ok(plan_from_estimate * flat * lead * walking.stance_in_object)
}

/// Plans one part of a cycle of `motion` from the object's believed pose, starting at `t0`, and
/// hands it to the controller: the hands' sampled trajectories, the motion-error watch and any
/// walk. `first`: the hands' impedance was restarted (from a zero offset) for this part.
#[allow(clippy::too_many_arguments)]
pub(crate) fn begin_cycle(
    m: &mut MissionContext,
    motion: &MotionSpec,
    pair: &GraspPair,
    conv: &HandConvention,
    t0: f64,
    first: bool,
    walking: &CycleWalking,
    part: Part,
) -> Result<CyclePlan, CycleRefused> {
    let pose0 = *m.object.pose();
    let mut steps = part_steps(motion, &pose0, walking, part)?;
    if part == Part::StanceWalk {
        // Standing still while the target force ramps to zero (`cycle_hold`): eq. (28) moves
        // the CoM back over the feet before the first step, not during it.
        let c = m.controller.config();
        let wait = c.force_ramp_lead_s + crate::leaves::cycle_hold::STANCE_WALK_FORCE_RAMP_S;
        let duration_s = crate::strategy::primitive::Seconds::try_from(wait)?;
        steps.insert(
            0,
            Step::Hold(crate::strategy::primitive::Hold { duration_s }),
        );
    }
    let mut one = MotionSpec {
        cycles: 1,
        steps,
        ..motion.clone()
    };
    let mut plan = MotionPlan::new(&one, &m.object, &pose0, t0)
        .map_err(|e| CycleRefused::from(e.to_string()))?;
    // A walk step lasts as long as its footsteps take (its duration_s is the most it may):
    // planned on the first plan (the poses around the walk do not depend on its length), then
    // the cycle is planned again with that length.
    let mut footsteps = Vec::new();
    if let Some((start, end, w)) = walk_window(t0, &one.steps) {
        footsteps = walk_footsteps(m, &plan, start, end, &w, walking)?;
        let gait = m.controller.config().gait;
        let n = footsteps.len();
        let needs = if n == 0 {
            0.0
        } else {
            n as f64 * gait.step_s() + gait.start_shift_s + gait.end_shift_s + gait.settle_s
                - gait.double_support_s
        };
        if needs > end - start + 1e-9 {
            return Err(format!(
                "walk: {n} footsteps need {needs:.2} s, more than the step's duration_s {:.2} s",
                end - start
            )
            .into());
        }
        for s in one.steps.iter_mut() {
            if let Step::Walk(w) = s {
                // At least one control period, so that the step stays a step of the plan.
                w.duration_s = crate::strategy::primitive::Seconds::try_from(needs.max(0.01))
                    .map_err(CycleRefused::from)?;
            }
        }
        plan = MotionPlan::new(&one, &m.object, &pose0, t0)
            .map_err(|e| CycleRefused::from(e.to_string()))?;
    }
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
    let held_corr: [Isometry3<f64>; 2] = match walking.goal {
        Some(_) => std::array::from_fn(|i| nominal0[i].inverse() * c.state().hand_pose[i]),
        None => corr,
    };
    let times = sample_times(t0, &one.steps, 1);
    let walk = walk_window(t0, &one.steps);
    // A carried walk's displacement is the controller's to apply (it moves the hands'
    // references with the body): the samples from its end on are sent without it.
    let carried_by = match walk {
        Some((start, end, w)) if w.carries() => {
            plan.sample(end).pose * plan.sample(start).pose.inverse()
        }
        _ => Isometry3::identity(),
    };
    let mut hands: [Vec<(f64, Isometry3<f64>)>; 2] = [Vec::new(), Vec::new()];
    let mut displacement = Vec::with_capacity(times.len());
    for &t in &times {
        let pose = match walk {
            Some((_, end, w)) if w.carries() && t >= end - 1e-9 => {
                carried_by.inverse() * plan.sample(t).pose
            }
            _ => plan.sample(t).pose,
        };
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
    if let Some((start, _, w)) = walk
        && !footsteps.is_empty()
    {
        m.controller
            .walk_at(start, footsteps, w.carries())
            .map_err(|e| CycleRefused::from(format!("walk: {e}")))?;
    }
    let mut t = t0;
    let mut first_step_end_s = t0;
    for st in &one.steps {
        t += st.duration_s();
        if !matches!(st, Step::Walk(_)) {
            first_step_end_s = t;
            break;
        }
    }
    Ok(CyclePlan {
        plan,
        corr: held_corr,
        first_step_end_s,
    })
}

/// What a cycle needs from the strategy run beyond its motion: the starting heading, the goal
/// and the starting stance.
#[derive(Clone, Copy, Debug)]
pub(crate) struct CycleWalking {
    /// The mission's goal for the object's frame origin, world, m (only x and y count).
    pub goal: Option<Vector3<f64>>,
    /// The feet's middle frame in the object's frame when the strategy started (`to: stance`).
    pub stance_in_object: Isometry3<f64>,
    /// The object's heading when the strategy started, rad (`keep_heading`).
    pub heading0_rad: f64,
}

/// The cycle's walk step, if any: its start and end times and the step.
fn walk_window(t0: f64, steps: &[Step]) -> Option<(f64, f64, Walk)> {
    let mut t = t0;
    for s in steps {
        let d = s.duration_s();
        if let Step::Walk(w) = s {
            return Some((t, t + d, *w));
        }
        t += d;
    }
    None
}

/// With a goal: `walk: {to: goal}` becomes the displacement (heading frame) that brings the
/// object's origin to it, and, under `until_goal`, translations are shortened so that the cycle
/// does not carry the object past it (along the heading's x, the direction every catalog
/// strategy moves in).
fn resolve_goal(
    steps: &mut Vec<Step>,
    motion: &MotionSpec,
    pose0: &Isometry3<f64>,
    goal: Option<Vector3<f64>>,
) -> Result<(), CycleRefused> {
    // Without a goal the strategy works at arm's reach: its walk steps are left out.
    if goal.is_none() {
        steps.retain(|s| !matches!(s, Step::Walk(_)));
    }
    let heading = crate::strategy::trajectory::heading_rotation(pose0);
    let to_goal = goal.map(|g| {
        let mut d = g - pose0.translation.vector;
        d.z = 0.0;
        heading.inverse() * d
    });
    // The heading-frame translation of the steps before each one, for a walk to the goal.
    let mut before = Vector3::zeros();
    for s in steps.iter_mut() {
        match s {
            Step::Translate(t) if t.frame == crate::strategy::TranslateFrame::Heading => {
                before += Vector3::new(t.by_m[0].get(), t.by_m[1].get(), 0.0);
            }
            Step::Walk(w) if w.to == Some(WalkTarget::Goal) => {
                if let Some(d) = to_goal {
                    let rest = d - before;
                    w.by_m = [rest.x, rest.y];
                }
            }
            _ => {}
        }
    }
    if let (Some(_), Some(d)) = (motion.until_goal, to_goal) {
        let forward: f64 = steps
            .iter()
            .map(|s| match s {
                Step::Translate(t) if t.frame == crate::strategy::TranslateFrame::Heading => {
                    t.by_m[0].get()
                }
                _ => 0.0,
            })
            .sum();
        if forward > 1e-9 && d.x < forward {
            let k = (d.x / forward).max(0.0);
            for s in steps.iter_mut() {
                if let Step::Translate(t) = s
                    && t.frame == crate::strategy::TranslateFrame::Heading
                {
                    for v in &mut t.by_m {
                        *v =
                            crate::strategy::primitive::Finite::try_from(v.get() * k).unwrap_or(*v);
                    }
                }
            }
        }
    }
    Ok(())
}

/// The footsteps of a cycle's walk from `start` to `end` of `plan`: carried, the feet's middle
/// frame moves as the object does over the step; to the stance, it goes where the strategy's
/// starting stance is relative to the object then.
fn walk_footsteps(
    m: &MissionContext,
    plan: &MotionPlan,
    start: f64,
    end: f64,
    w: &Walk,
    walking: &CycleWalking,
) -> Result<Vec<crate::control::gait::Footstep>, CycleRefused> {
    let c = &m.controller;
    let feet = c
        .stance()
        .ok_or("the controller has not started".to_string())?;
    let mid = middle_frame(&feet);
    let goal = if w.carries() {
        let moved = plan.sample(end).pose * plan.sample(start).pose.inverse();
        moved * mid
    } else {
        stance_goal(m, &plan.sample(start).pose, walking, w.lead_m)?
    };
    let gait = c.config().gait;
    plan_footsteps(
        &feet,
        goal.translation.x,
        goal.translation.y,
        yaw_of(&goal),
        &gait,
    )
    .map_err(|e| CycleRefused::from(format!("walk: {e}")))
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

/// The object's pose after a motion error, from the held hands, as it will stand once released
/// (`start_z_m`: the height of its frame standing on the floor).
pub(crate) fn believed_after_error(
    m: &MissionContext,
    corr: &[Isometry3<f64>; 2],
    pair: &GraspPair,
    conv: &HandConvention,
    start_z_m: f64,
) -> Isometry3<f64> {
    // Believe the object is where the hands hold it (impedance on, they moved with
    // it; eq. 16): each hand's measured pose, less its fixed offset from the
    // calculator's, gives the object's orientation (the grasp holds the palm to the
    // face) and, with the grasp points, its position. It is then released and falls
    // back onto its base about the bottom edge it leans on, which stays put: keep that
    // edge and the heading, drop the tilt. A re-grasp reaches for the points there.
    let measured = m.controller.state().hand_pose;
    let points = [pair.left, pair.right];
    let nominal: [Isometry3<f64>; 2] = std::array::from_fn(|i| measured[i] * corr[i].inverse());
    let rots: [nalgebra::UnitQuaternion<f64>; 2] =
        std::array::from_fn(|i| nominal[i].rotation * conv.hand_in_contact[i].inverse());
    let rot = rots[0].slerp(&rots[1], 0.5);
    let held = 0.5
        * (0..2)
            .map(|i| nominal[i].translation.vector - rot * Vector3::from(points[i]))
            .sum::<Vector3<f64>>();
    let tilted = Isometry3::from_parts(nalgebra::Translation3::from(held), rot);
    let (_, pitch, yaw) = rot.euler_angles();
    let edge = if pitch >= 0.0 {
        m.object.front_bottom_edge()
    } else {
        m.object.back_bottom_edge()
    };
    let e_obj = nalgebra::center(&edge.start_m, &edge.end_m);
    let e_world = tilted * e_obj;
    let flat = nalgebra::UnitQuaternion::from_euler_angles(0.0, 0.0, yaw);
    let mut t = e_world.coords - flat * e_obj.coords;
    t.z = start_z_m;
    Isometry3::from_parts(nalgebra::Translation3::from(t), flat)
}

/// The operational direction `r` of eq. (29) for a strategy whose first part is `plan` from
/// `pose0`: against the hands' motion (`mean_hands`: their midpoint at an object pose) over
/// the strategy's first step that moves the object (ending at `first_end_s`), the motion that
/// loads the object first (raise: the weight; translate: friction; rotate about an edge: the
/// tipping moment, whose force at the hands is along their arc, forward and up); the force on
/// the robot (robot_io sign) opposes it. A first step that does not move the hands falls back
/// on the net motion, then on up.
pub(crate) fn operational_direction(
    plan: &MotionPlan,
    pose0: &Isometry3<f64>,
    first_end_s: f64,
    mean_hands: &dyn Fn(&Isometry3<f64>) -> Vector3<f64>,
) -> Vector3<f64> {
    let first = mean_hands(&plan.sample(first_end_s).pose) - mean_hands(pose0);
    let net = mean_hands(&plan.end_pose()) - mean_hands(pose0);
    if first.norm() > 1e-3 {
        -first.normalize()
    } else if net.norm() > 1e-3 {
        -net.normalize()
    } else {
        Vector3::z()
    }
}
