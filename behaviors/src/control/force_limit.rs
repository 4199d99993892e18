//! Hand force limit from the joint torque limits, eqs. (23)-(25).
//!
//! # Derivation, in this project's signs
//! Statics of an arm with joint torques `τ` (what the motors produce), gravity torque `g(q)`
//! and a wrench `F` that the object exerts on the hand ([`crate::robot_io`] sign):
//! `τ = g(q) − Jᵀ F`. The paper's `τ₀` is the torque at `F = 0`, i.e. `τ₀ = g(q)` (computed from
//! the URDF; no object parameter). With `F = s r`, `‖r‖ = 1`, `s ≥ 0` (eq. 24) and
//! `a = Jᵀ r`, each joint must satisfy `−τ_max,i ≤ τ₀,i − s a_i ≤ τ_max,i`:
//!
//! * `a_i > 0`: the torque falls towards `−τ_max,i`, so `s ≤ (τ_max + τ₀)_i / a_i`;
//! * `a_i < 0`: the torque rises towards `+τ_max,i`, so `s ≤ (τ_max − τ₀)_i / (−a_i)`;
//! * `a_i ≈ 0` (`|a_i| ≤ 1e-12 m`, rounding level for Jacobian entries of order 1 m): the
//!   force does not load the joint, which sets no bound.
//!
//! # The printed equations
//! Eq. (23), `(Jᵀf − τ₀)_i ≤ τ_max,i`, is the first case above written with `f = F` (the force on
//! the hand) and the torque's negative: `−τ_i = (Jᵀ F − τ₀)_i ≤ τ_max,i` is the lower torque
//! limit. Setting `f = s r` gives `s (Jᵀr)_i ≤ (τ_max + τ₀)_i`, and dividing by `(Jᵀr)_i > 0`
//! gives eq. (25): the printed `+ τ₀` of (25) **agrees** with (23). (The same algebra holds if
//! `f` is read as the force on the object and `τ₀` as the torque gravity exerts, the negative of
//! ours; the two readings flip both signs together.) What (25) leaves out is the joints with
//! `(Jᵀr)_i < 0`, where the division flips the inequality: for them (23) gives no bound at all,
//! but the other torque limit `+τ_max` does (second case). [`hand_force_limit`] applies both and
//! [`printed_eq25_bound`] evaluates (25) literally, for comparison.
//!
//! The functions are generic in the Jacobian's shape: `J` is `m × n` (3 for a force, 6 for a
//! wrench `(F, τ)`), `r` has `m` entries.

use std::fmt;

use nalgebra::{DMatrix, DVector};

/// Below this `|(Jᵀr)_i|` (m, or dimensionless for rotational rows) a joint is not loaded.
pub const UNLOADED_JOINT_EPS: f64 = 1e-12;

/// The largest admissible force magnitude along `r` and the joint that sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceLimit {
    /// Largest `s`, N (or N·m along rotational components); `f64::INFINITY` if no joint is loaded.
    pub max_force_n: f64,
    /// Index (in the columns of `J`) of the limiting joint, if any.
    pub limiting_joint: Option<usize>,
}

/// Why the limit could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum ForceLimitError {
    /// `r`, `tau0` or `tau_max` does not match the Jacobian's shape.
    DimensionMismatch {
        /// Which input.
        what: &'static str,
        /// Its length.
        len: usize,
        /// The length the Jacobian implies.
        expected: usize,
    },
    /// `‖r‖` differs from 1 by more than 1e-9 (eq. 24 asks for a unit vector).
    NotUnitDirection {
        /// `‖r‖`.
        norm: f64,
    },
    /// A torque limit is negative, or an input is not finite.
    BadValue {
        /// Which input.
        what: &'static str,
        /// Index of the offending entry.
        index: usize,
    },
    /// The arm already exceeds a torque limit with no hand force: `|τ₀,i| > τ_max,i`.
    LimitExceededAtRest {
        /// Joint index.
        joint: usize,
        /// `τ₀,i`, N·m.
        tau0_nm: f64,
        /// `τ_max,i`, N·m.
        tau_max_nm: f64,
    },
}

impl fmt::Display for ForceLimitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ForceLimitError::DimensionMismatch {
                what,
                len,
                expected,
            } => write!(
                f,
                "force limit: {what} has {len} entries, the Jacobian needs {expected}"
            ),
            ForceLimitError::NotUnitDirection { norm } => {
                write!(
                    f,
                    "force limit: direction r has norm {norm}, eq. (24) needs 1"
                )
            }
            ForceLimitError::BadValue { what, index } => {
                write!(f, "force limit: {what}[{index}] is negative or not finite")
            }
            ForceLimitError::LimitExceededAtRest {
                joint,
                tau0_nm,
                tau_max_nm,
            } => write!(
                f,
                "force limit: joint {joint} needs {tau0_nm} N*m with no hand force, above its \
                 limit {tau_max_nm} N*m"
            ),
        }
    }
}

impl std::error::Error for ForceLimitError {}

fn check_inputs(
    jacobian: &DMatrix<f64>,
    tau0_nm: &DVector<f64>,
    tau_max_nm: &DVector<f64>,
    r: &DVector<f64>,
) -> Result<(), ForceLimitError> {
    let (m, n) = jacobian.shape();
    if r.len() != m {
        return Err(ForceLimitError::DimensionMismatch {
            what: "r",
            len: r.len(),
            expected: m,
        });
    }
    for (what, v) in [("tau0", tau0_nm), ("tau_max", tau_max_nm)] {
        if v.len() != n {
            return Err(ForceLimitError::DimensionMismatch {
                what,
                len: v.len(),
                expected: n,
            });
        }
    }
    if let Some(index) = jacobian.iter().position(|v| !v.is_finite()) {
        return Err(ForceLimitError::BadValue {
            what: "J (column-major)",
            index,
        });
    }
    if let Some(index) = r.iter().position(|v| !v.is_finite()) {
        return Err(ForceLimitError::BadValue { what: "r", index });
    }
    if let Some(index) = tau0_nm.iter().position(|v| !v.is_finite()) {
        return Err(ForceLimitError::BadValue {
            what: "tau0",
            index,
        });
    }
    if let Some(index) = tau_max_nm
        .iter()
        .position(|v| !(v.is_finite() && *v >= 0.0))
    {
        return Err(ForceLimitError::BadValue {
            what: "tau_max",
            index,
        });
    }
    let norm = r.norm();
    if (norm - 1.0).abs() > 1e-9 {
        return Err(ForceLimitError::NotUnitDirection { norm });
    }
    Ok(())
}

/// `(Jᵀ r)_i` without allocating.
fn loading(jacobian: &DMatrix<f64>, r: &DVector<f64>, joint: usize) -> f64 {
    jacobian.column(joint).dot(r)
}

/// Eqs. (23)-(25), both torque limits: the largest `s ≥ 0` such that every joint torque
/// `τ₀ − s Jᵀ r` stays within `±τ_max` (module doc). `r` is the unit direction of the wrench the
/// object exerts on the hand; `tau0_nm` the gravity torque at zero hand force.
pub fn hand_force_limit(
    jacobian: &DMatrix<f64>,
    tau0_nm: &DVector<f64>,
    tau_max_nm: &DVector<f64>,
    r: &DVector<f64>,
) -> Result<ForceLimit, ForceLimitError> {
    check_inputs(jacobian, tau0_nm, tau_max_nm, r)?;
    let mut best = ForceLimit {
        max_force_n: f64::INFINITY,
        limiting_joint: None,
    };
    for i in 0..jacobian.ncols() {
        let (t0, tmax) = (tau0_nm[i], tau_max_nm[i]);
        if t0.abs() > tmax {
            return Err(ForceLimitError::LimitExceededAtRest {
                joint: i,
                tau0_nm: t0,
                tau_max_nm: tmax,
            });
        }
        let a = loading(jacobian, r, i);
        let s = if a > UNLOADED_JOINT_EPS {
            (tmax + t0) / a // eq. (25) as printed
        } else if a < -UNLOADED_JOINT_EPS {
            (tmax - t0) / -a // the upper torque limit, absent from (25)
        } else {
            continue;
        };
        if s < best.max_force_n {
            best = ForceLimit {
                max_force_n: s,
                limiting_joint: Some(i),
            };
        }
    }
    Ok(best)
}

/// Eq. (25) evaluated literally, `min_i (τ_max + τ₀)_i / (Jᵀ r)_i` over every loaded joint,
/// whatever the sign of `(Jᵀr)_i`: negative when a joint with `(Jᵀr)_i < 0` is loaded. For
/// comparison with [`hand_force_limit`] only.
pub fn printed_eq25_bound(
    jacobian: &DMatrix<f64>,
    tau0_nm: &DVector<f64>,
    tau_max_nm: &DVector<f64>,
    r: &DVector<f64>,
) -> Result<f64, ForceLimitError> {
    check_inputs(jacobian, tau0_nm, tau_max_nm, r)?;
    let mut best = f64::INFINITY;
    for i in 0..jacobian.ncols() {
        let a = loading(jacobian, r, i);
        if a.abs() > UNLOADED_JOINT_EPS {
            best = best.min((tau_max_nm[i] + tau0_nm[i]) / a);
        }
    }
    Ok(best)
}
