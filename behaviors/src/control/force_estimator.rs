//! Target-force estimator, eq. (29): a periodic update of `f_trg` that removes, cycle by cycle,
//! a fraction `K_u` of the force error along the operational direction `r`:
//!
//! `f_trg(j+1) = f_trg(j) + K_u ((f_msr(j) − f_trg(j)) · r(j)) r(j)`.
//!
//! Against a constant measured force the error along `r` shrinks geometrically,
//! `e(j) = (1 − K_u)^j e(0)`, so its time constant is `τ = −T_u / ln(1 − K_u)`; hrpsys-base's
//! 0.02 at 50 Hz gives `τ = 0.990 s`. Components of `f_trg` across `r` are left untouched.
//!
//! Forces use the sign of [`crate::robot_io`] (what the object exerts on the hand). The update
//! clock is the simulation time passed in: updates happen at `t₀, t₀ + T_u, t₀ + 2T_u, …`
//! where `t₀` is the first call; a call that finds several periods elapsed updates once and
//! schedules the next update on the grid after it (no burst of catch-up updates).

use std::fmt;

use nalgebra::Vector3;

/// Parameters of the estimator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceEstimatorParams {
    /// Feedback gain `K_u`, in (0, 1]. Default 0.02 (hrpsys-base).
    pub gain: f64,
    /// Update period `T_u`, s. Default 0.02 (50 Hz).
    pub period_s: f64,
}

impl Default for ForceEstimatorParams {
    fn default() -> Self {
        ForceEstimatorParams {
            gain: 0.02,
            period_s: 0.02,
        }
    }
}

impl ForceEstimatorParams {
    /// Time constant of the error decay, s: `−T_u / ln(1 − K_u)` (zero for `K_u = 1`).
    pub fn time_constant_s(&self) -> f64 {
        if self.gain >= 1.0 {
            0.0
        } else {
            -self.period_s / (1.0 - self.gain).ln()
        }
    }
}

/// Why the estimator refused an input.
#[derive(Clone, Debug, PartialEq)]
pub enum ForceEstimatorError {
    /// `K_u` outside (0, 1] or `T_u` not finite and positive.
    BadParameter {
        /// Its name.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// An input vector or time is not finite.
    NonFiniteInput {
        /// Which input.
        what: &'static str,
    },
    /// The direction `r` has (almost) zero length.
    ZeroDirection,
    /// Time went backwards.
    TimeWentBackwards {
        /// Time of the previous call, s.
        previous_s: f64,
        /// Time of this call, s.
        now_s: f64,
    },
}

impl fmt::Display for ForceEstimatorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ForceEstimatorError::BadParameter { what, value } => write!(
                f,
                "force estimator: {what} = {value} is out of range (gain in (0, 1], period > 0)"
            ),
            ForceEstimatorError::NonFiniteInput { what } => {
                write!(f, "force estimator: input {what} is not finite")
            }
            ForceEstimatorError::ZeroDirection => {
                write!(
                    f,
                    "force estimator: operational direction r has zero length"
                )
            }
            ForceEstimatorError::TimeWentBackwards { previous_s, now_s } => write!(
                f,
                "force estimator: time went backwards from {previous_s} s to {now_s} s"
            ),
        }
    }
}

impl std::error::Error for ForceEstimatorError {}

/// Eq. (29) for one hand.
#[derive(Clone, Debug, PartialEq)]
pub struct ForceEstimator {
    params: ForceEstimatorParams,
    target_n: Vector3<f64>,
    /// First call's time and the index of the next due grid point.
    grid: Option<(f64, u64)>,
    last_time_s: Option<f64>,
    updates: u64,
}

impl ForceEstimator {
    /// An estimator starting from the target `initial_target_n`, N.
    pub fn new(
        params: ForceEstimatorParams,
        initial_target_n: Vector3<f64>,
    ) -> Result<Self, ForceEstimatorError> {
        if !(params.gain.is_finite() && params.gain > 0.0 && params.gain <= 1.0) {
            return Err(ForceEstimatorError::BadParameter {
                what: "gain",
                value: params.gain,
            });
        }
        if !(params.period_s.is_finite() && params.period_s > 0.0) {
            return Err(ForceEstimatorError::BadParameter {
                what: "period_s",
                value: params.period_s,
            });
        }
        if !initial_target_n.iter().all(|v| v.is_finite()) {
            return Err(ForceEstimatorError::NonFiniteInput {
                what: "initial target",
            });
        }
        Ok(ForceEstimator {
            params,
            target_n: initial_target_n,
            grid: None,
            last_time_s: None,
            updates: 0,
        })
    }

    /// The current target force `f_trg`, N.
    pub fn target_n(&self) -> Vector3<f64> {
        self.target_n
    }

    /// Replaces the target (a leaf's new request); the update schedule is kept.
    pub fn set_target_n(&mut self, target_n: Vector3<f64>) -> Result<(), ForceEstimatorError> {
        if !target_n.iter().all(|v| v.is_finite()) {
            return Err(ForceEstimatorError::NonFiniteInput { what: "target" });
        }
        self.target_n = target_n;
        Ok(())
    }

    /// Number of eq. (29) updates applied so far.
    pub fn updates(&self) -> u64 {
        self.updates
    }

    /// The parameters in use.
    pub fn params(&self) -> &ForceEstimatorParams {
        &self.params
    }

    /// Called every control period at sim time `time_s` with the measured force and the
    /// operational direction (normalised here). Applies eq. (29) when an update is due and
    /// returns whether it did.
    pub fn update(
        &mut self,
        time_s: f64,
        measured_n: &Vector3<f64>,
        direction: &Vector3<f64>,
    ) -> Result<bool, ForceEstimatorError> {
        if !time_s.is_finite() {
            return Err(ForceEstimatorError::NonFiniteInput { what: "time" });
        }
        if !measured_n.iter().all(|v| v.is_finite()) {
            return Err(ForceEstimatorError::NonFiniteInput {
                what: "measured force",
            });
        }
        if !direction.iter().all(|v| v.is_finite()) {
            return Err(ForceEstimatorError::NonFiniteInput { what: "direction" });
        }
        let norm = direction.norm();
        if norm < 1e-12 {
            return Err(ForceEstimatorError::ZeroDirection);
        }
        if let Some(previous_s) = self.last_time_s
            && time_s < previous_s
        {
            return Err(ForceEstimatorError::TimeWentBackwards {
                previous_s,
                now_s: time_s,
            });
        }
        self.last_time_s = Some(time_s);
        // Grid points t₀ + n T_u. A sample counts as on the grid within 1e-6 of a period, which
        // absorbs the rounding of sums like 0.001 * k and is far below any control period.
        const GRID_SLACK: f64 = 1e-6;
        let (origin, next) = self.grid.unwrap_or((time_s, 0));
        let periods = (time_s - origin) / self.params.period_s;
        if periods + GRID_SLACK < next as f64 {
            return Ok(false);
        }
        let r = direction / norm;
        // eq. (29)
        let e = (measured_n - self.target_n).dot(&r);
        self.target_n += self.params.gain * e * r;
        self.updates += 1;
        self.grid = Some((origin, (periods + GRID_SLACK).floor() as u64 + 1));
        Ok(true)
    }
}
