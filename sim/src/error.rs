//! The one error type of the crate: every failure says what went wrong and where.

use std::fmt;
use std::path::PathBuf;

/// Everything that can go wrong while building or driving a simulated world.
#[derive(Debug, Clone, PartialEq)]
pub enum SimError {
    /// The robot description could not be read or parsed.
    Urdf {
        /// File that failed.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// The robot description parsed but cannot be simulated (missing link, unsupported joint...).
    Model {
        /// What is wrong, naming the link or joint.
        message: String,
    },
    /// An object file could not be read, parsed or validated.
    ObjectFile {
        /// File that failed.
        path: PathBuf,
        /// 1-based line of the problem, when known.
        line: Option<usize>,
        /// 1-based column of the problem, when known.
        column: Option<usize>,
        /// What went wrong.
        message: String,
    },
    /// Several errors at once (an object file's value errors), one per line.
    Several(Vec<SimError>),
    /// No object of that name in the catalog directory.
    UnknownObject {
        /// Requested catalog name.
        name: String,
        /// Directory searched.
        dir: PathBuf,
    },
    /// A configuration value is out of range.
    Config {
        /// Which setting and why.
        message: String,
    },
    /// A per-step input (targets, disturbance) is malformed.
    Input {
        /// Which input and why.
        message: String,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::Urdf { path, message } => {
                write!(f, "robot description {}: {message}", path.display())
            }
            SimError::Model { message } => write!(f, "robot model: {message}"),
            SimError::ObjectFile {
                path,
                line,
                column,
                message,
            } => match (line, column) {
                (Some(l), Some(c)) => write!(f, "{}:{l}:{c}: {message}", path.display()),
                (Some(l), None) => write!(f, "{}:{l}: {message}", path.display()),
                _ => write!(f, "{}: {message}", path.display()),
            },
            SimError::Several(errors) => {
                for (i, e) in errors.iter().enumerate() {
                    if i > 0 {
                        writeln!(f)?;
                    }
                    write!(f, "{e}")?;
                }
                Ok(())
            }
            SimError::UnknownObject { name, dir } => {
                write!(f, "no object named '{name}' in {}", dir.display())
            }
            SimError::Config { message } => write!(f, "sim configuration: {message}"),
            SimError::Input { message } => write!(f, "sim input: {message}"),
        }
    }
}

impl std::error::Error for SimError {}
