//! One footstep, and the timing and limits of the gait.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector2};

use crate::robot_io::Side;

/// Where one foot lands: its sole frame in world, flat (roll and pitch zero).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Footstep {
    /// The foot that swings to this pose.
    pub side: Side,
    /// The sole frame's pose after landing, world.
    pub pose: Isometry3<f64>,
}

impl Footstep {
    /// A flat footstep at `(x, y)` m facing `yaw_rad` (about world z), the sole at `z_m`.
    pub fn flat(side: Side, x_m: f64, y_m: f64, z_m: f64, yaw_rad: f64) -> Self {
        Footstep {
            side,
            pose: Isometry3::from_parts(
                Translation3::new(x_m, y_m, z_m),
                UnitQuaternion::from_euler_angles(0.0, 0.0, yaw_rad),
            ),
        }
    }
}

/// Timing, shape and limits of the gait. `Default` gives HRP-2-class values (module doc of
/// each field says where from).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GaitParams {
    /// Single support per step, s. Default 0.6: issue 13 suggests 0.7-1.0 s for HRP-2-class
    /// robots (hrpsys-base's HRP-2 default step is 1.1 s with a 0.32 double-support ratio,
    /// FACTS.md), but 0.2 m strides then fall under the 0.2 m/s, and 0.7 and 0.8 s
    /// measured the same ZMP margin as 0.6 (README, Walking).
    pub single_support_s: f64,
    /// Double support between two steps, s. Default 0.15 (20 % of a 0.75 s step).
    pub double_support_s: f64,
    /// The first weight shift, from both feet onto the first stance foot, s. Default 0.6.
    pub start_shift_s: f64,
    /// The last weight shift back to the middle of both feet, s. Default 0.6.
    pub end_shift_s: f64,
    /// How long the plan holds the final reference after the last shift so that the CoM
    /// settles over it, s. Default 0.3 (about one LIPM time constant, `sqrt(z_c / g)` = 0.29 s).
    pub settle_s: f64,
    /// How far ahead of its first weight shift a walk is handed to preview control, s: the
    /// robot stands still meanwhile, and the walk's ZMP reference enters the preview window at
    /// its far end, where the preview gains are small. A walk started at once (0) reveals its
    /// whole first shift and step to the preview in one period: the planned CoM jumped to
    /// 0.2 m/s sideways within 50 ms, unloaded the foot it moved towards, and the robot rocked
    /// from one sole's outer edge to the other's for about a second (measured,
    /// `examples/walk`). 1.0 s (the preview gains beyond 1.0 s of the 1.6 s window carry 2.8 %
    /// of their weight, `behaviors/tests/suite/control_preview.rs`; the force ramps use the same
    /// lead) removes that: the walk's ZMP margin goes from −11.0 to −7.1 mm. Default 0.1 s,
    /// with the ZMP feedback on the CoM command ([`super::ZmpFeedbackParams`]): together they
    /// keep the ZMP +38.8 mm inside the conservative sole polygon (0.1-0.6 s all give +34 to
    /// +40 mm, README, Walking); the shorter lead costs each walk 0.1 s of standing.
    pub plan_ahead_s: f64,
    /// Swing-foot lift at mid-swing, m. Default 0.05.
    pub swing_height_m: f64,
    /// Largest forward (and 60 % of it backward) stride per step, m. Default 0.2.
    pub max_stride_m: f64,
    /// Largest sideways stride per step (beyond the stance width), m. Default 0.1.
    pub max_side_m: f64,
    /// Largest turn per step, rad. Default 0.3 (17°).
    pub max_turn_rad: f64,
    /// Lateral distance between the soles' frames when standing, m. Default 0.19 (HRP-2's
    /// ankles at y = ±0.095, FACTS.md).
    pub stance_width_m: f64,
    /// Where in each sole the single-support ZMP reference lies, in the sole frame, m; `y` is
    /// for the left foot, mirrored for the right. Default (0.015, 0.0): the middle of the
    /// sole's length (0.130 ahead of the ankle, 0.100 behind, FACTS.md) under the ankle.
    pub zmp_in_sole_m: Vector2<f64>,
}

impl Default for GaitParams {
    fn default() -> Self {
        GaitParams {
            single_support_s: 0.6,
            double_support_s: 0.15,
            start_shift_s: 0.6,
            end_shift_s: 0.6,
            settle_s: 0.3,
            plan_ahead_s: 0.1,
            swing_height_m: 0.05,
            max_stride_m: 0.2,
            max_side_m: 0.1,
            max_turn_rad: 0.3,
            stance_width_m: 0.19,
            zmp_in_sole_m: Vector2::new(0.015, 0.0),
        }
    }
}

impl GaitParams {
    /// Checks every field: durations and limits positive and finite, the swing height in
    /// (0, 0.3] m.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("single_support_s", self.single_support_s),
            ("double_support_s", self.double_support_s),
            ("start_shift_s", self.start_shift_s),
            ("end_shift_s", self.end_shift_s),
            ("max_stride_m", self.max_stride_m),
            ("max_side_m", self.max_side_m),
            ("max_turn_rad", self.max_turn_rad),
            ("stance_width_m", self.stance_width_m),
        ];
        for (what, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("gait: {what} = {v} must be positive and finite"));
            }
        }
        if !(self.settle_s.is_finite() && self.settle_s >= 0.0) {
            return Err(format!("gait: settle_s = {} must be >= 0", self.settle_s));
        }
        if !(self.plan_ahead_s.is_finite() && self.plan_ahead_s >= 0.0) {
            return Err(format!(
                "gait: plan_ahead_s = {} must be >= 0",
                self.plan_ahead_s
            ));
        }
        if !(self.swing_height_m > 0.0 && self.swing_height_m <= 0.3) {
            return Err(format!(
                "gait: swing_height_m = {} must be in (0, 0.3] m",
                self.swing_height_m
            ));
        }
        if !self.zmp_in_sole_m.iter().all(|v| v.is_finite()) {
            return Err("gait: zmp_in_sole_m is not finite".into());
        }
        Ok(())
    }

    /// One step's duration (single plus double support), s.
    pub fn step_s(&self) -> f64 {
        self.single_support_s + self.double_support_s
    }
}
