//! ZMP feedback on the CoM command: the CoM–ZMP regulator of Choi et al. (IEEE T-RO 23(6), 2007,
//! "Posture/walking control for humanoid robot based on kinematic resolution of CoM Jacobian
//! with embedded motion"), for a position-controlled robot whose CoM the whole-body IK places.
//!
//! Choi's control law commands the CoM velocity `ẋ = ẋ_d + k_p (p − p_d) − k_x (x − x_d)`, with
//! `p` the measured ZMP, `p_d` its reference and `x_d` the planned CoM. For the linear inverted
//! pendulum `ẍ = ω² (x − p)` it is stable for `k_x > ω` and `0 < k_p < ω` (ω = √(g / z_c)). A
//! ZMP ahead of its reference means the body is accelerating backwards faster than planned; the
//! law moves the CoM command forward, whose acceleration pulls the ZMP back.
//!
//! Here the IK holds the measured (kinematic) CoM on its target, so `x − x_d` is the offset this
//! service adds to the plan, `δ`: `δ̇ = k_p (p − p_d) − k_x δ`, a leaky integral of the ZMP
//! error with corner `k_x`. The command given to the IK is `x_d + δ`, `|δ|` capped per axis.
//! World frame, m; rates per s.

use nalgebra::Vector2;

/// Settings. `Default`: on, k_p = 1.0 /s, k_x = 4 /s, |δ| ≤ 0.02 m (measured on the 2 m walk
/// and 90° turn: k_p 0.5-1.3 /s hold the ZMP near the sole's middle, k_p ≥ 2 /s oscillates).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZmpFeedbackParams {
    /// Whether it acts (off: the CoM command is the plan's).
    pub on: bool,
    /// ZMP gain `k_p`, 1/s (Choi's stability needs `0 < k_p < ω`, ω ≈ 3.5 /s at z_c = 0.8 m).
    pub k_zmp_per_s: f64,
    /// CoM gain `k_x`, 1/s (`k_x > ω`): the rate at which the offset returns to the plan.
    pub k_com_per_s: f64,
    /// Largest offset per axis, m.
    pub max_offset_m: f64,
}

impl Default for ZmpFeedbackParams {
    fn default() -> Self {
        ZmpFeedbackParams {
            on: true,
            k_zmp_per_s: 1.0,
            k_com_per_s: 4.0,
            max_offset_m: 0.02,
        }
    }
}

/// The regulator's state: the CoM offset `δ`, world x and y, m.
#[derive(Clone, Debug, Default)]
pub struct ZmpFeedback {
    params: ZmpFeedbackParams,
    offset_m: Vector2<f64>,
}

impl ZmpFeedback {
    /// A regulator with `params`, no offset.
    pub fn new(params: ZmpFeedbackParams) -> Self {
        ZmpFeedback {
            params,
            offset_m: Vector2::zeros(),
        }
    }

    /// The settings in use.
    pub fn params(&self) -> &ZmpFeedbackParams {
        &self.params
    }

    /// The present CoM offset `δ`, m.
    pub fn offset_m(&self) -> Vector2<f64> {
        self.offset_m
    }

    /// One period of `dt_s`: integrates `δ` from the measured ZMP `zmp_m` (`None` when the feet
    /// carry no load: the offset then only decays) against `zmp_ref_m`, and returns it. Off, it
    /// returns zero.
    pub fn update(
        &mut self,
        dt_s: f64,
        zmp_m: Option<Vector2<f64>>,
        zmp_ref_m: &Vector2<f64>,
    ) -> Vector2<f64> {
        if !self.params.on {
            self.offset_m = Vector2::zeros();
            return self.offset_m;
        }
        let push = zmp_m.map_or(Vector2::zeros(), |p| {
            (p - zmp_ref_m) * self.params.k_zmp_per_s
        });
        let rate = push - self.offset_m * self.params.k_com_per_s;
        let m = self.params.max_offset_m;
        let d = self.offset_m + rate * dt_s;
        self.offset_m = Vector2::new(d.x.clamp(-m, m), d.y.clamp(-m, m));
        self.offset_m
    }
}
