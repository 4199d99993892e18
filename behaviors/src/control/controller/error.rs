//! Why the controller refused a request or could not run a period.

use std::fmt;

use crate::model::ModelError;
use crate::robot_io::Side;

/// A request the robot cannot satisfy, or a period that could not run. Never silent clipping.
#[derive(Clone, Debug, PartialEq)]
pub enum ControlError {
    /// A setting is out of range.
    BadConfig(String),
    /// A request is malformed (not finite, times not increasing, ...).
    BadRequest(String),
    /// A request came before the first sensor frame.
    NotStarted,
    /// The whole-body IK cannot reach a requested hand pose.
    OutOfReach {
        /// Which hand.
        side: Side,
        /// The IK's residuals.
        detail: String,
    },
    /// A requested hand force exceeds the eq. (25) limit.
    OverForceLimit {
        /// Which hand.
        side: Side,
        /// Requested magnitude, N.
        requested_n: f64,
        /// Limit along that direction, N.
        limit_n: f64,
    },
    /// The robot model rejected an input (bad sensor frame length, unknown frame...).
    Model(ModelError),
    /// A service failed during a period.
    Service(String),
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ControlError::BadConfig(s) => write!(f, "bad controller setting: {s}"),
            ControlError::BadRequest(s) => write!(f, "bad request: {s}"),
            ControlError::NotStarted => write!(f, "the controller has not read a sensor frame yet"),
            ControlError::OutOfReach { side, detail } => {
                write!(
                    f,
                    "the {} hand cannot reach the requested pose ({detail})",
                    side.name()
                )
            }
            ControlError::OverForceLimit {
                side,
                requested_n,
                limit_n,
            } => write!(
                f,
                "the {} hand cannot exert {requested_n:.1} N: its limit along that direction is {limit_n:.1} N (eq. (25))",
                side.name()
            ),
            ControlError::Model(e) => write!(f, "robot model: {e}"),
            ControlError::Service(s) => write!(f, "controller service: {s}"),
        }
    }
}

impl std::error::Error for ControlError {}
