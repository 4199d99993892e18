//! Errors of the robot model: a bad URDF, an unknown name, a vector of the wrong length.

use std::fmt;

/// Everything that can go wrong when building or evaluating the robot model. Every variant says
/// what and where; nothing in [`crate::model`] panics on bad input.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// The URDF could not be read or parsed.
    Parse {
        /// The file (or `"<string>"`) that was being read.
        source: String,
        /// What the parser said.
        message: String,
    },
    /// The URDF is readable but does not describe a kinematic tree this model supports.
    InvalidUrdf {
        /// The file (or `"<string>"`) that was being read.
        source: String,
        /// What is wrong, naming the offending link or joint.
        message: String,
    },
    /// No link or joint-free frame with this name exists.
    UnknownFrame {
        /// The name looked up.
        name: String,
    },
    /// No non-fixed joint with this name exists.
    UnknownJoint {
        /// The name looked up.
        name: String,
    },
    /// An input vector or matrix has the wrong size.
    WrongLength {
        /// Which argument.
        what: &'static str,
        /// The size the model needs.
        expected: usize,
        /// The size that was passed.
        got: usize,
    },
    /// An input contains NaN or an infinity.
    NonFinite {
        /// Which argument.
        what: &'static str,
    },
    /// A gravity-torque request is statically indeterminate at this joint: supports lie on both
    /// sides of it, so its load depends on how the contact forces split.
    IndeterminateSupport {
        /// The joint between supports.
        joint: String,
    },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parse { source, message } => {
                write!(f, "cannot parse URDF {source}: {message}")
            }
            ModelError::InvalidUrdf { source, message } => {
                write!(f, "unsupported URDF {source}: {message}")
            }
            ModelError::UnknownFrame { name } => write!(f, "no link or frame named `{name}`"),
            ModelError::UnknownJoint { name } => write!(f, "no non-fixed joint named `{name}`"),
            ModelError::WrongLength {
                what,
                expected,
                got,
            } => write!(f, "{what} has length {got}, the model needs {expected}"),
            ModelError::NonFinite { what } => write!(f, "{what} contains NaN or infinity"),
            ModelError::IndeterminateSupport { joint } => write!(
                f,
                "gravity torque of joint `{joint}` is indeterminate: supports on both sides"
            ),
        }
    }
}

impl std::error::Error for ModelError {}
