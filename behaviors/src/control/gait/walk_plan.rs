//! The walking pattern: a footstep sequence laid out over sim time as a ZMP reference, swing
//! feet and support phases (Kajita et al., ICRA 2003, the paper's ref. \[15\]).
//!
//! The plan is a chain of segments:
//! 1. a weight shift (double support) from the present ZMP reference to the first stance foot;
//! 2. per footstep, a swing (single support: the ZMP reference stays on the stance foot while
//!    the swing foot travels), then a shift onto the next stance foot (double support);
//! 3. after the last footstep, a shift to the middle of both soles, and a hold so that the CoM
//!    settles.
//!
//! Shifts move the ZMP reference along a minimum-jerk profile, so that its velocity is zero at
//! both ends (the preview controller then asks for no jerk burst at the phase changes). The
//! swing foot moves horizontally and turns along a minimum-jerk profile and rises by
//! `h · 64 s³ (1 − s)³` (peak `h` at mid-swing, velocity and acceleration zero at lift-off and
//! landing), so it lands flat with zero velocity where the footstep says. The ZMP point of a
//! foot is [`GaitParams::zmp_in_sole_m`] in its sole frame.

use nalgebra::{Isometry3, Point3, Vector2};

use crate::control::gait::footstep::{Footstep, GaitParams};
use crate::control::gait::footstep_planner::middle_frame;
use crate::control::pose_reference::{interpolate, min_jerk};
use crate::robot_io::Side;

/// Which feet carry the robot at an instant of the plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SupportPhase {
    /// Both feet on the floor.
    Double,
    /// One foot on the floor, the other swinging.
    Single {
        /// The supporting foot.
        stance: Side,
    },
}

impl SupportPhase {
    /// Whether each foot (`[left, right]`) supports the robot.
    pub fn supporting(self) -> [bool; 2] {
        match self {
            SupportPhase::Double => [true, true],
            SupportPhase::Single { stance } => {
                let mut s = [false, false];
                s[stance.index()] = true;
                s
            }
        }
    }
}

#[derive(Clone, Copy, Debug)]
enum Kind {
    /// Double support, the ZMP reference moving from `from` to `to`.
    Shift {
        from: Vector2<f64>,
        to: Vector2<f64>,
    },
    /// Single support on the other foot while footstep `step` swings.
    Swing { step: usize },
    /// Double support, the reference held.
    Hold { at: Vector2<f64> },
}

#[derive(Clone, Copy, Debug)]
struct Segment {
    start_s: f64,
    duration_s: f64,
    kind: Kind,
    /// Both feet at the segment's start.
    feet: [Isometry3<f64>; 2],
}

/// A footstep sequence over time. A pure function of sim time, like
/// [`crate::control::pose_reference::PoseReference`].
#[derive(Clone, Debug)]
pub struct WalkPlan {
    params: GaitParams,
    steps: Vec<Footstep>,
    segments: Vec<Segment>,
    start_zmp_m: Vector2<f64>,
    end_s: f64,
}

/// A foot's single-support ZMP point, world, m.
pub fn foot_zmp_point(foot: &Isometry3<f64>, side: Side, params: &GaitParams) -> Vector2<f64> {
    let off = params.zmp_in_sole_m;
    let y = match side {
        Side::Left => off.y,
        Side::Right => -off.y,
    };
    let p = foot.transform_point(&Point3::new(off.x, y, 0.0));
    Vector2::new(p.x, p.y)
}

/// Progress in [0, 1] from `t_a` to `t_b` at `t`: constant velocity with half-cosine blends of
/// `blend_s` at both ends (capped at half the span). The velocity `(1 − cos(π u / B)) / 2 · v`
/// integrates to `(u − B sin(π u / B) / π) / 2 · v` over a blend, so the whole span covers
/// `(T − B) v`, and `v = 1 / (T − B)`.
pub fn ramp_progress(t: f64, t_a: f64, t_b: f64, blend_s: f64) -> f64 {
    let span = t_b - t_a;
    if span <= 0.0 {
        return if t >= t_b { 1.0 } else { 0.0 };
    }
    let b = blend_s.clamp(1e-9, 0.5 * span);
    let v = 1.0 / (span - b);
    let blend =
        |u: f64| 0.5 * (u - b * (std::f64::consts::PI * u / b).sin() / std::f64::consts::PI);
    let u = (t - t_a).clamp(0.0, span);
    let area = if u <= b {
        blend(u)
    } else if u <= span - b {
        0.5 * b + (u - b)
    } else {
        0.5 * b + (span - 2.0 * b) + (0.5 * b - blend(span - u))
    };
    (area * v).clamp(0.0, 1.0)
}

fn other(s: Side) -> Side {
    match s {
        Side::Left => Side::Right,
        Side::Right => Side::Left,
    }
}

impl WalkPlan {
    /// A plan that starts at `start_s` with the feet at `feet` (`[left, right]`, world sole
    /// frames) and the ZMP reference at `start_zmp_m`; `end_offset_m` is added to the midpoint
    /// of the final soles for the final reference (the standing offset of the controller).
    pub fn new(
        start_s: f64,
        feet: [Isometry3<f64>; 2],
        start_zmp_m: Vector2<f64>,
        end_offset_m: Vector2<f64>,
        steps: Vec<Footstep>,
        params: GaitParams,
    ) -> Result<WalkPlan, String> {
        params.validate()?;
        if !start_s.is_finite() {
            return Err(format!("walk start time {start_s} is not finite"));
        }
        let mut segments = Vec::with_capacity(2 * steps.len() + 3);
        let mut t = start_s;
        let mut now = feet;
        let push = |segments: &mut Vec<Segment>, t: &mut f64, d: f64, kind, feet| {
            segments.push(Segment {
                start_s: *t,
                duration_s: d,
                kind,
                feet,
            });
            *t += d;
        };
        let mut zmp = start_zmp_m;
        for (k, step) in steps.iter().enumerate() {
            let stance = other(step.side);
            let target = foot_zmp_point(&now[stance.index()], stance, &params);
            let d = if k == 0 {
                params.start_shift_s
            } else {
                params.double_support_s
            };
            push(
                &mut segments,
                &mut t,
                d,
                Kind::Shift {
                    from: zmp,
                    to: target,
                },
                now,
            );
            zmp = target;
            push(
                &mut segments,
                &mut t,
                params.single_support_s,
                Kind::Swing { step: k },
                now,
            );
            now[step.side.index()] = step.pose;
        }
        let mid = (now[0].translation.vector + now[1].translation.vector) * 0.5;
        let end_zmp = Vector2::new(mid.x, mid.y) + end_offset_m;
        if !steps.is_empty() {
            push(
                &mut segments,
                &mut t,
                params.end_shift_s,
                Kind::Shift {
                    from: zmp,
                    to: end_zmp,
                },
                now,
            );
        }
        push(
            &mut segments,
            &mut t,
            params.settle_s,
            Kind::Hold { at: end_zmp },
            now,
        );
        Ok(WalkPlan {
            params,
            steps,
            segments,
            start_zmp_m,
            end_s: t,
        })
    }

    /// The footsteps, in order.
    pub fn footsteps(&self) -> &[Footstep] {
        &self.steps
    }

    /// The gait's settings.
    pub fn params(&self) -> &GaitParams {
        &self.params
    }

    /// Sim time at which the plan starts, s.
    pub fn start_s(&self) -> f64 {
        self.segments.first().map_or(self.end_s, |s| s.start_s)
    }

    /// Sim time at which the plan (its final hold included) is over, s.
    pub fn end_s(&self) -> f64 {
        self.end_s
    }

    /// Both feet when the plan is over, `[left, right]`.
    pub fn final_feet(&self) -> [Isometry3<f64>; 2] {
        self.segments
            .last()
            .map_or([Isometry3::identity(); 2], |s| s.feet)
    }

    fn segment_at(&self, time_s: f64) -> Option<(&Segment, f64)> {
        let i = self.segments.partition_point(|s| s.start_s <= time_s);
        let seg = self.segments.get(i.checked_sub(1)?)?;
        Some((
            seg,
            ((time_s - seg.start_s) / seg.duration_s).clamp(0.0, 1.0),
        ))
    }

    /// The ZMP reference at `time_s`, world, m (the start reference before the plan, the final
    /// one after it).
    pub fn zmp_m(&self, time_s: f64) -> Vector2<f64> {
        match self.segment_at(time_s) {
            None => self.start_zmp_m,
            Some((seg, s)) => self.segment_zmp(seg, s),
        }
    }

    /// Fills `out[j]` with the ZMP reference at `time_s + j dt_s` (the preview window), in
    /// one pass over the segments.
    pub fn fill_zmp(&self, time_s: f64, dt_s: f64, out: &mut [Vector2<f64>]) {
        let mut i = self.segments.partition_point(|s| s.start_s <= time_s);
        for (j, slot) in out.iter_mut().enumerate() {
            let t = time_s + j as f64 * dt_s;
            while i < self.segments.len() && self.segments[i].start_s <= t {
                i += 1;
            }
            *slot = match i.checked_sub(1).map(|k| &self.segments[k]) {
                None => self.start_zmp_m,
                Some(seg) => {
                    let s = ((t - seg.start_s) / seg.duration_s).clamp(0.0, 1.0);
                    self.segment_zmp(seg, s)
                }
            };
        }
    }

    fn segment_zmp(&self, seg: &Segment, s: f64) -> Vector2<f64> {
        match seg.kind {
            Kind::Shift { from, to } => from.lerp(&to, min_jerk(s)),
            Kind::Hold { at } => at,
            Kind::Swing { step } => {
                let stance = other(self.steps[step].side);
                foot_zmp_point(&seg.feet[stance.index()], stance, &self.params)
            }
        }
    }

    /// Both sole poses at `time_s`, `[left, right]`, world.
    pub fn feet(&self, time_s: f64) -> [Isometry3<f64>; 2] {
        let Some((seg, s)) = self.segment_at(time_s) else {
            return self
                .segments
                .first()
                .map_or([Isometry3::identity(); 2], |s| s.feet);
        };
        let mut feet = seg.feet;
        if let Kind::Swing { step } = seg.kind {
            let fs = &self.steps[step];
            let i = fs.side.index();
            let mut p = interpolate(&seg.feet[i], &fs.pose, min_jerk(s));
            let bump = 64.0 * (s * (1.0 - s)).powi(3);
            p.translation.vector.z += self.params.swing_height_m * bump;
            feet[i] = p;
        }
        feet
    }

    /// The swing under way at `time_s`: the swinging foot's side and the swing's progress in
    /// `[0, 1]`; `None` outside a swing.
    pub fn swing_at(&self, time_s: f64) -> Option<(Side, f64)> {
        match self.segment_at(time_s) {
            Some((seg, s)) => match seg.kind {
                Kind::Swing { step } => Some((self.steps[step].side, s)),
                _ => None,
            },
            None => None,
        }
    }

    /// Which feet support the robot at `time_s` (double support outside the plan).
    pub fn phase(&self, time_s: f64) -> SupportPhase {
        match self.segment_at(time_s) {
            Some((seg, s)) if s < 1.0 => match seg.kind {
                Kind::Swing { step } => SupportPhase::Single {
                    stance: other(self.steps[step].side),
                },
                _ => SupportPhase::Double,
            },
            _ => SupportPhase::Double,
        }
    }

    /// Footsteps landed by `time_s`.
    pub fn steps_done(&self, time_s: f64) -> usize {
        self.segments
            .iter()
            .filter(|s| matches!(s.kind, Kind::Swing { .. }) && s.start_s + s.duration_s <= time_s)
            .count()
    }

    /// The frame a carried load moves with at `time_s`: the feet's middle frame moving from
    /// where the walk starts to where it ends (translation interpolated, yaw slerped) along a
    /// progress that is linear in time from the end of the first weight shift to the last
    /// landing, with half-cosine velocity blends of one step's duration at both ends. It
    /// follows the CoM's steady progress (preview control moves the CoM at the stride's average
    /// speed), not the feet's stop-and-go middle, which jumps half a stride at each swing.
    pub fn carried_frame(&self, time_s: f64) -> Isometry3<f64> {
        let first = self
            .segments
            .first()
            .map_or([Isometry3::identity(); 2], |s| s.feet);
        let from = middle_frame(&first);
        let to = middle_frame(&self.final_feet());
        let swings: Vec<&Segment> = self
            .segments
            .iter()
            .filter(|s| matches!(s.kind, Kind::Swing { .. }))
            .collect();
        let (Some(a), Some(b)) = (swings.first(), swings.last()) else {
            return from;
        };
        let (t_a, t_b) = (a.start_s, b.start_s + b.duration_s);
        let p = ramp_progress(time_s, t_a, t_b, self.params.step_s());
        let mut m = interpolate(&from, &to, p);
        m.translation.vector.z = from.translation.z;
        m
    }

    /// Whether the plan is over at `time_s`.
    pub fn done(&self, time_s: f64) -> bool {
        time_s >= self.end_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::gait::footstep_planner::plan_footsteps;

    fn plan() -> WalkPlan {
        let feet = [
            Isometry3::translation(0.0, 0.095, 0.0),
            Isometry3::translation(0.0, -0.095, 0.0),
        ];
        let p = GaitParams::default();
        let steps = plan_footsteps(&feet, 0.4, 0.0, 0.0, &p).unwrap();
        WalkPlan::new(1.0, feet, Vector2::zeros(), Vector2::zeros(), steps, p).unwrap()
    }

    #[test]
    fn the_zmp_reference_rests_on_the_stance_foot_in_single_support() {
        let plan = plan();
        let p = plan.params;
        // First swing: right foot, stance left, from 1.0 + start shift.
        let t = 1.0 + p.start_shift_s + 0.5 * p.single_support_s;
        assert_eq!(plan.phase(t), SupportPhase::Single { stance: Side::Left });
        let z = plan.zmp_m(t);
        assert!((z - Vector2::new(0.015, 0.095)).norm() < 1e-12, "{z}");
        // The swing foot is up by the swing height at mid-swing.
        let feet = plan.feet(t);
        assert!((feet[1].translation.z - p.swing_height_m).abs() < 1e-12);
        assert!(feet[0].translation.z.abs() < 1e-12);
    }

    #[test]
    fn the_plan_ends_standing_at_the_goal_with_every_step_counted() {
        let plan = plan();
        let end = plan.end_s();
        assert!(plan.done(end));
        assert_eq!(plan.steps_done(end), plan.footsteps().len());
        let feet = plan.feet(end + 1.0);
        assert!((feet[0].translation.x - 0.4).abs() < 1e-12);
        assert!((feet[1].translation.x - 0.4).abs() < 1e-12);
        assert!((plan.zmp_m(end) - Vector2::new(0.4, 0.0)).norm() < 1e-12);
        assert_eq!(plan.phase(end), SupportPhase::Double);
    }

    #[test]
    fn the_ramp_starts_and_ends_at_rest_and_is_symmetric() {
        let p = |t| ramp_progress(t, 1.0, 5.0, 1.0);
        assert_eq!(p(0.5), 0.0);
        assert_eq!(p(6.0), 1.0);
        assert!((p(3.0) - 0.5).abs() < 1e-12);
        assert!((p(1.0 + 1e-4) - 0.0).abs() < 1e-9);
        // Constant velocity 1 / (T - B) = 1/3 per second in the middle.
        assert!(((p(3.1) - p(2.9)) / 0.2 - 1.0 / 3.0).abs() < 1e-9);
        // Continuous at the blend ends.
        assert!((p(2.0 - 1e-9) - p(2.0 + 1e-9)).abs() < 1e-8);
    }

    #[test]
    fn the_carried_frame_goes_from_the_start_to_the_end_stance() {
        let plan = plan();
        assert!(plan.carried_frame(0.0).translation.vector.norm() < 1e-12);
        let end = plan.carried_frame(plan.end_s());
        assert!((end.translation.vector - nalgebra::Vector3::new(0.4, 0.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn the_window_fill_agrees_with_the_pointwise_reference() {
        let plan = plan();
        let mut out = vec![Vector2::zeros(); 1600];
        for t0 in [0.0, 1.3, 2.05, 4.0] {
            plan.fill_zmp(t0, 1e-3, &mut out);
            for (j, z) in out.iter().enumerate() {
                let t = t0 + j as f64 * 1e-3;
                assert!((z - plan.zmp_m(t)).norm() < 1e-12, "at {t}");
            }
        }
    }

    #[test]
    fn the_zmp_reference_is_continuous() {
        let plan = plan();
        // A minimum-jerk shift of distance D over T peaks at 1.875 D / T; every shift of this
        // plan is under 0.3 m (a 0.2 m stride across the 0.19 m stance), over at least the
        // double support: per millisecond at most this much.
        let p = plan.params;
        let bound = 1.875 * 0.3 / p.double_support_s.min(p.start_shift_s) * 1e-3;
        let mut prev = plan.zmp_m(0.0);
        let mut t = 0.0;
        while t < plan.end_s() + 0.1 {
            let z = plan.zmp_m(t);
            assert!((z - prev).norm() < bound, "jump at {t}: {prev} -> {z}");
            prev = z;
            t += 1e-3;
        }
    }
}
