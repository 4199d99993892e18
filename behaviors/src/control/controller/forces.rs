//! Hand force requests of [`Controller`]: the target wrench `f_trg` and its planned ramp, and
//! the eq. (25) force limit at the measured configuration.

use nalgebra::{DMatrix, DVector, Vector3};

use super::{ControlError, Controller, ForceRamp, RampProfile};
use crate::control::force_limit::hand_force_limit;
use crate::model::{KinematicState, gravity_torques};
use crate::robot_io::{Side, Wrench};

impl Controller {
    /// Sets a hand's target wrench `f_trg` (world frame; the object's wrench on the hand),
    /// reached along a minimum-jerk ramp over `ramp_s` seconds (0: at once) that starts
    /// [`ControllerConfig::force_ramp_lead_s`] (1.0 s by default) after the request. A target
    /// equal to the one held (within 1e-9 N, N·m) is set at once: there is nothing to ramp.
    ///
    /// Eq. (28) moves the CoM target with `f_trg`, and the cart-table ZMP answers a CoM
    /// acceleration `a` by moving `z_c a / g` the other way. The ramp is planned, so preview
    /// control is given its future (see `update`), and the minimum-jerk profile bounds the CoM
    /// acceleration at `5.77 D / T^2` for a CoM shift `D`: 0.17 m/s^2 (a 1.4 cm ZMP excursion)
    /// for the 0.116 m of a 60 N push at 1.1 m over 2 s. A 1 s linear ramp of the same push,
    /// measured, drove the ZMP to the heel for 0.1 s.
    pub fn set_target_force(
        &mut self,
        side: Side,
        target: Wrench,
        ramp_s: f64,
    ) -> Result<(), ControlError> {
        self.set_target_force_along(side, target, ramp_s, RampProfile::MinJerk)
    }

    /// As [`Controller::set_target_force`], along `profile` ([`RampProfile::Linear`]: at a
    /// constant rate, for the probes' quasi-static ramps of a few N/s, where eq. (28)'s CoM
    /// shift is a piecewise-linear ZMP reference that preview control tracks as it tracks a
    /// walking pattern's).
    pub fn set_target_force_along(
        &mut self,
        side: Side,
        target: Wrench,
        ramp_s: f64,
        profile: RampProfile,
    ) -> Result<(), ControlError> {
        if !target
            .force
            .iter()
            .chain(target.torque.iter())
            .all(|v| v.is_finite())
        {
            return Err(ControlError::BadRequest(
                "target force is not finite".into(),
            ));
        }
        if !(ramp_s >= 0.0 && ramp_s.is_finite()) {
            return Err(ControlError::BadRequest(format!("force ramp {ramp_s} s")));
        }
        let i = side.index();
        let magnitude_n = target.force.norm();
        if magnitude_n > 0.0 {
            let limit_n = self.hand_force_limit_n(side, &target.force)?;
            if magnitude_n > limit_n {
                return Err(ControlError::OverForceLimit {
                    side,
                    requested_n: magnitude_n,
                    limit_n,
                });
            }
        }
        // A ramp to the target already held is no ramp: it would only wait out the lead and the
        // ramp for nothing (a `release` after a probe's unload waited 2 s so).
        let current = self.state.target_wrench[i];
        let unchanged = (current.force - target.force).norm() < 1e-9
            && (current.torque - target.torque).norm() < 1e-9;
        if ramp_s == 0.0 || unchanged {
            self.state.target_wrench[i] = target;
            self.force_ramp[i] = None;
            if let Some((est, _)) = &mut self.estimator[i] {
                est.set_target_n(target.force)
                    .map_err(|e| ControlError::BadRequest(format!("{e}")))?;
            }
        } else {
            // The ramp starts a lead from now, so that preview control sees the plan before it
            // begins (a plan that appears already under way asks the cart-table for a CoM
            // acceleration burst: measured, 4 m/s^2 and the ZMP on the heel).
            self.force_ramp[i] = Some(ForceRamp {
                from: self.state.target_wrench[i],
                to: target,
                start_s: self.state.time_s + self.config.force_ramp_lead_s,
                duration_s: ramp_s,
                profile,
            });
        }
        Ok(())
    }

    /// Eqs. (23)-(25): the largest force, N, the object may exert on hand `side` along
    /// `direction` (world, any length) before an arm joint reaches its URDF torque limit, at the
    /// last measured configuration, with the waist held (gravity torques `τ₀` of the arm at
    /// zero hand force).
    pub fn hand_force_limit_n(
        &self,
        side: Side,
        direction: &Vector3<f64>,
    ) -> Result<f64, ControlError> {
        let Some(run) = &self.running else {
            return Err(ControlError::NotStarted);
        };
        let norm = direction.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(ControlError::BadRequest(format!(
                "force direction {direction:?} is not a non-zero vector"
            )));
        }
        let model = &self.model;
        // Requests are rare: a world-frame state is built here rather than every period.
        let mut state = KinematicState::new(model.clone());
        state
            .update(&self.state.base, &run.q_rad)
            .map_err(ControlError::Model)?;
        let state = &state;
        let tau0 = gravity_torques(state, &[model.root()]).map_err(ControlError::Model)?;
        let jac = state
            .frame_jacobian(self.frames.grasp[side.index()])
            .map_err(ControlError::Model)?;
        // Force rows, joint columns (the waist held): joints off the arm's chain have zero
        // columns and set no bound.
        let dof = model.dof();
        let j = DMatrix::from_fn(3, dof, |r, c| jac[(r, 6 + c)]);
        let tau_max = DVector::from_iterator(dof, model.joints().iter().map(|jt| jt.effort));
        let r = DVector::from_column_slice((direction / norm).as_slice());
        hand_force_limit(&j, &tau0, &tau_max, &r)
            .map(|l| l.max_force_n)
            .map_err(|e| ControlError::Service(format!("eq. (25) force limit: {e}")))
    }

    /// Whether a hand's target force has reached the value last set.
    pub fn force_settled(&self, side: Side) -> bool {
        self.force_ramp[side.index()].is_none()
    }
}
