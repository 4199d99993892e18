//! The mission's goal for `execute_strategy` (issue 13): the `goal` port's text, and where a
//! strategy that walks to its stance stands.

use nalgebra::{Isometry3, Vector3};

use crate::leaves::strategy_cycle::CycleWalking;

/// A goal port's value: `""` (no goal) or `"X,Y"` (world, m; `;` separates too, as in
/// BehaviorTree.CPP's vector strings).
pub fn parse_goal(text: &str) -> Result<Option<Vector3<f64>>, String> {
    let t = text.trim();
    if t.is_empty() {
        return Ok(None);
    }
    let parts: Vec<&str> = t.split([',', ';']).map(str::trim).collect();
    let nums: Vec<f64> = parts.iter().filter_map(|p| p.parse::<f64>().ok()).collect();
    if parts.len() != 2 || nums.len() != 2 || !nums.iter().all(|v| v.is_finite()) {
        return Err(format!(
            "goal `{text}`: expected \"X,Y\", two finite numbers in metres"
        ));
    }
    Ok(Some(Vector3::new(nums[0], nums[1], 0.0)))
}

/// The stance a walk to the stance goes to: the one the strategy started from, moved towards the
/// object by the farthest the hands reach forward in the first cycle (along the object's
/// heading, from where they start). The hands then reach, at a cycle's farthest, where they
/// were when the strategy was proved, rather than that much beyond it. Measured on the PC
/// case (grasped 0.68 m up, its tip swings the hands 0.68 m x 0.03 rad = 20 mm forward):
/// walking back to the probing stance itself, a cycle after the 15th was refused as out of
/// reach by 1.2 mm over the IK's 3 mm tolerance, the stance walks' lateral errors (under the
/// footstep planner's 1 cm) eating the little margin there was.
pub(crate) fn closer_stance(
    plan: &crate::strategy::MotionPlan,
    pose0: &Isometry3<f64>,
    mean_hands: &dyn Fn(&Isometry3<f64>) -> Vector3<f64>,
    walking: &CycleWalking,
) -> Isometry3<f64> {
    let heading = crate::strategy::trajectory::heading_rotation(pose0);
    let start = mean_hands(pose0);
    let (t0, t1) = (plan.start_time_s(), plan.end_time_s());
    let n = ((t1 - t0) / 0.01).ceil().max(1.0) as usize;
    let reach = (0..=n)
        .map(|k| {
            let t = t0 + (t1 - t0) * k as f64 / n as f64;
            (heading.inverse() * (mean_hands(&plan.sample(t).pose) - start)).x
        })
        .fold(0.0_f64, f64::max);
    nalgebra::Translation3::new(reach, 0.0, 0.0) * walking.stance_in_object
}

/// With a goal and `until_goal` (its tolerance, m): the object's horizontal distance from the
/// goal at `pose`, m, and whether that is within the tolerance.
pub(crate) fn goal_left(
    until_goal: Option<f64>,
    goal: Option<Vector3<f64>>,
    pose: &Isometry3<f64>,
) -> Option<(f64, bool)> {
    match (until_goal, goal) {
        (Some(tol), Some(g)) => {
            let d = (g - pose.translation.vector).xy().norm();
            Some((d, d <= tol))
        }
        _ => None,
    }
}

/// Whether an object within the `until_goal` tolerance, `d` m from the goal after a cycle that
/// began `d_before` m from it, has arrived: the cycles go on while one more is expected to end
/// nearer the goal, that is while the distance left is more than half of what the last cycle
/// covered. A pivot cycle moves the object 0.02-0.03 m, so stopping at the first cycle within
/// 0.08 m left the object up to 0.08 m short (measured 0.071 m on the cupboard); a cycle that
/// did not bring it nearer (past the goal, or stalled) ends it.
pub(crate) fn arrived(d_before: Option<f64>, d: f64) -> bool {
    let advance = d_before.map_or(0.0, |d0| d0 - d);
    advance <= 0.0 || d <= 0.5 * advance
}
