//! Errors of strategy files, located as `file:line:column` when the YAML parser knows where.

use std::fmt;

/// An error in a strategy file or in using a strategy.
#[derive(Clone, Debug, PartialEq)]
pub struct StrategyError {
    /// Where: a file path, or a description of the source (e.g. the strategy name).
    pub origin: String,
    /// 1-based line and column in the YAML source, when known.
    pub line_column: Option<(usize, usize)>,
    /// What is wrong.
    pub message: String,
}

impl StrategyError {
    /// An error without a location inside the source.
    pub fn new(origin: impl Into<String>, message: impl Into<String>) -> StrategyError {
        StrategyError {
            origin: origin.into(),
            line_column: None,
            message: message.into(),
        }
    }

    /// Wraps a serde_yaml error, keeping its line and column.
    pub fn from_yaml(origin: &str, e: &serde_yaml::Error) -> StrategyError {
        StrategyError {
            origin: origin.to_string(),
            line_column: e.location().map(|l| (l.line(), l.column())),
            message: e.to_string(),
        }
    }
}

impl fmt::Display for StrategyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line_column {
            Some((l, c)) => write!(f, "{}:{}:{}: {}", self.origin, l, c, self.message),
            None => write!(f, "{}: {}", self.origin, self.message),
        }
    }
}

impl std::error::Error for StrategyError {}
