//! Footsteps from where the feet stand to a goal pose of the feet's middle frame.
//!
//! The *middle frame* of a stance is the point halfway between the two sole frames, facing
//! their mean yaw. The planner moves it from the present stance to the goal in `n` equal
//! increments of (forward, sideways, turn) in the moving frame, `n` the fewest that keep each
//! increment within [`GaitParams`]'s stride, side and turn limits; step `k` puts the swing foot
//! at its place in the `k`-th middle frame (half the stance width to its side), feet
//! alternating, and one last step brings the trailing foot beside the leading one. A step
//! places a foot one increment ahead of the other foot, so the limits are those of one stride.
//! The first foot to swing is the one on the side the robot moves or turns to (left for a
//! left turn or step, right otherwise), so that the feet open rather than cross.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::control::gait::footstep::{Footstep, GaitParams};
use crate::robot_io::Side;

/// Why no footsteps could be planned.
#[derive(Clone, Debug, PartialEq)]
pub enum PlanError {
    /// The goal is not finite.
    BadGoal(String),
    /// The gait's settings are out of range.
    BadParams(String),
    /// The walk would need more steps than the planner allows (a goal far away).
    TooFar {
        /// Steps it would need.
        steps: usize,
        /// The planner's cap.
        max: usize,
    },
}

impl std::fmt::Display for PlanError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlanError::BadGoal(s) | PlanError::BadParams(s) => f.write_str(s),
            PlanError::TooFar { steps, max } => write!(
                f,
                "the goal is {steps} steps away, more than the {max} one walk may plan"
            ),
        }
    }
}

/// A foot within this of its place at the goal, m and rad, needs no step: a centimetre is a
/// third of the gripper's capture, which `reach` corrects, and half a step would be noise.
pub const ARRIVED_M: f64 = 0.01;
/// See [`ARRIVED_M`].
pub const ARRIVED_RAD: f64 = 0.02;

/// Most steps one plan may hold (about 40 m at 0.2 m per step).
pub const MAX_STEPS: usize = 200;

/// Yaw of a pose about world z, rad.
pub fn yaw_of(pose: &Isometry3<f64>) -> f64 {
    let r = pose.rotation.to_rotation_matrix();
    r[(1, 0)].atan2(r[(0, 0)])
}

/// Wraps an angle into (-π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let w = (a + std::f64::consts::PI).rem_euclid(t) - std::f64::consts::PI;
    if w <= -std::f64::consts::PI { w + t } else { w }
}

/// The middle frame of two sole poses: midpoint, mean yaw, flat.
pub fn middle_frame(feet: &[Isometry3<f64>; 2]) -> Isometry3<f64> {
    let p = (feet[0].translation.vector + feet[1].translation.vector) * 0.5;
    let (yl, yr) = (yaw_of(&feet[0]), yaw_of(&feet[1]));
    let yaw = yr + wrap_angle(yl - yr) * 0.5;
    Isometry3::from_parts(
        Translation3::from(p),
        UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
    )
}

/// Where `side`'s sole stands in a middle frame `mid` with stance width `width_m`.
pub fn foot_in(mid: &Isometry3<f64>, side: Side, width_m: f64) -> Isometry3<f64> {
    let half = match side {
        Side::Left => 0.5 * width_m,
        Side::Right => -0.5 * width_m,
    };
    mid * Isometry3::translation(0.0, half, 0.0)
}

/// Footsteps that take the feet from `feet` (`[left, right]` sole poses, world) to a stance
/// whose middle frame is at `(x, y)` m facing `yaw_rad` (world), on the floor the feet stand
/// on. An empty plan when both feet already stand there (within [`ARRIVED_M`] and
/// [`ARRIVED_RAD`]).
pub fn plan_footsteps(
    feet: &[Isometry3<f64>; 2],
    goal_x_m: f64,
    goal_y_m: f64,
    goal_yaw_rad: f64,
    params: &GaitParams,
) -> Result<Vec<Footstep>, PlanError> {
    params.validate().map_err(PlanError::BadParams)?;
    if !(goal_x_m.is_finite() && goal_y_m.is_finite() && goal_yaw_rad.is_finite()) {
        return Err(PlanError::BadGoal(format!(
            "walk goal ({goal_x_m}, {goal_y_m}, {goal_yaw_rad} rad) is not finite"
        )));
    }
    let start = middle_frame(feet);
    let floor_z = start.translation.z;
    let yaw0 = yaw_of(&start);
    let d_yaw = wrap_angle(goal_yaw_rad - yaw0);
    let d_world = Vector3::new(
        goal_x_m - start.translation.x,
        goal_y_m - start.translation.y,
        0.0,
    );
    // The translation expressed in the frame halfway through the turn (the frame it is walked
    // in, on average), so that a walk that turns as it goes takes as many steps as it needs.
    let mid_rot = UnitQuaternion::from_euler_angles(0.0, 0.0, yaw0 + 0.5 * d_yaw);
    let d_local = mid_rot.inverse() * d_world;
    let w = params.stance_width_m;
    let feet_at_goal = [Side::Left, Side::Right].map(|s| {
        let g = Isometry3::from_parts(
            Translation3::new(goal_x_m, goal_y_m, floor_z),
            UnitQuaternion::from_euler_angles(0.0, 0.0, goal_yaw_rad),
        );
        foot_in(&g, s, w)
    });
    let already = (0..2).all(|i| {
        let d = feet_at_goal[i].translation.vector - feet[i].translation.vector;
        d.xy().norm() < ARRIVED_M
            && wrap_angle(yaw_of(&feet_at_goal[i]) - yaw_of(&feet[i])).abs() < ARRIVED_RAD
    });
    if already {
        return Ok(Vec::new());
    }
    let back_m = 0.6 * params.max_stride_m;
    let fwd_limit = if d_local.x >= 0.0 {
        params.max_stride_m
    } else {
        back_m
    };
    let n_f = (d_local.x.abs() / fwd_limit)
        .max(d_local.y.abs() / params.max_side_m)
        .max(d_yaw.abs() / params.max_turn_rad)
        .ceil();
    let n = (n_f as usize).max(1);
    if n + 1 > MAX_STEPS {
        return Err(PlanError::TooFar {
            steps: n + 1,
            max: MAX_STEPS,
        });
    }
    let first = if d_local.y > 1e-9 || (d_local.y.abs() <= 1e-9 && d_yaw > 1e-9) {
        Side::Left
    } else {
        Side::Right
    };
    let other = |s: Side| {
        if s == Side::Left {
            Side::Right
        } else {
            Side::Left
        }
    };
    let mut steps = Vec::with_capacity(n + 1);
    let mut side = first;
    for k in 1..=n {
        let a = k as f64 / n as f64;
        let yaw = yaw0 + d_yaw * a;
        let p = start.translation.vector + d_world * a;
        let mid = Isometry3::from_parts(
            Translation3::new(p.x, p.y, floor_z),
            UnitQuaternion::from_euler_angles(0.0, 0.0, yaw),
        );
        steps.push(Footstep {
            side,
            pose: foot_in(&mid, side, w),
        });
        side = other(side);
    }
    // The trailing foot joins the leading one at the goal.
    steps.push(Footstep {
        side,
        pose: feet_at_goal[side.index()],
    });
    Ok(steps)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn standing() -> [Isometry3<f64>; 2] {
        [
            Isometry3::translation(0.0, 0.095, 0.0),
            Isometry3::translation(0.0, -0.095, 0.0),
        ]
    }

    #[test]
    fn two_metres_forward_takes_strides_within_the_limit() {
        let p = GaitParams::default();
        let steps = plan_footsteps(&standing(), 2.0, 0.0, 0.0, &p).unwrap();
        // 10 increments of 0.2 m, and the closing step.
        assert_eq!(steps.len(), 11);
        assert_eq!(steps[0].side, Side::Right);
        let mut feet = standing();
        for s in &steps {
            let stance = feet[1 - s.side.index()];
            let ahead = s.pose.translation.x - stance.translation.x;
            assert!(ahead <= p.max_stride_m + 1e-12, "stride {ahead}");
            feet[s.side.index()] = s.pose;
        }
        for (i, f) in feet.iter().enumerate() {
            assert!((f.translation.x - 2.0).abs() < 1e-12);
            assert!((f.translation.y - [0.095, -0.095][i]).abs() < 1e-12);
        }
        // Alternating feet.
        assert!(steps.windows(2).all(|w| w[0].side != w[1].side));
    }

    #[test]
    fn a_left_turn_in_place_starts_with_the_left_foot_and_ends_facing_the_goal() {
        let p = GaitParams::default();
        let half_pi = std::f64::consts::FRAC_PI_2;
        let steps = plan_footsteps(&standing(), 0.0, 0.0, half_pi, &p).unwrap();
        assert_eq!(steps[0].side, Side::Left);
        // ceil(1.571 / 0.3) = 6 increments and the closing step.
        assert_eq!(steps.len(), 7);
        let last = steps.last().unwrap();
        assert!((yaw_of(&last.pose) - half_pi).abs() < 1e-9);
        let mut feet = standing();
        for s in &steps {
            let before = yaw_of(&feet[s.side.index()]);
            let turn = wrap_angle(yaw_of(&s.pose) - yaw_of(&feet[1 - s.side.index()]));
            assert!(
                turn.abs() <= p.max_turn_rad + 1e-9,
                "turn {turn} (from {before})"
            );
            feet[s.side.index()] = s.pose;
        }
        let mid = middle_frame(&feet);
        assert!(mid.translation.vector.xy().norm() < 1e-9);
    }

    #[test]
    fn standing_at_the_goal_needs_no_step() {
        let steps = plan_footsteps(&standing(), 0.0, 0.0, 0.0, &GaitParams::default()).unwrap();
        assert!(steps.is_empty());
    }

    #[test]
    fn a_goal_that_is_not_finite_is_refused() {
        let e = plan_footsteps(&standing(), f64::NAN, 0.0, 0.0, &GaitParams::default());
        assert!(matches!(e, Err(PlanError::BadGoal(_))));
    }
}
