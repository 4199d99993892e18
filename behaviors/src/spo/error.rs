//! Errors of the SPO detectors: bad configuration or bad input samples, saying what and where.

use std::fmt;

/// An SPO error: which detector, and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct SpoError {
    /// The detector, e.g. `tilt_slide`.
    pub detector: &'static str,
    /// What is wrong.
    pub message: String,
}

impl SpoError {
    /// A new error.
    pub fn new(detector: &'static str, message: impl Into<String>) -> SpoError {
        SpoError {
            detector,
            message: message.into(),
        }
    }
}

impl fmt::Display for SpoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} SPO: {}", self.detector, self.message)
    }
}

impl std::error::Error for SpoError {}

/// Checks that sample times increase strictly and values are finite.
pub(crate) fn check_sample(
    detector: &'static str,
    last_t_s: Option<f64>,
    t_s: f64,
    values: &[(&str, f64)],
) -> Result<(), SpoError> {
    if !t_s.is_finite() {
        return Err(SpoError::new(
            detector,
            format!("sample time {t_s} is not finite"),
        ));
    }
    if let Some(last) = last_t_s
        && t_s <= last
    {
        return Err(SpoError::new(
            detector,
            format!("sample time {t_s} s does not follow the previous one, {last} s"),
        ));
    }
    for (name, v) in values {
        if !v.is_finite() {
            return Err(SpoError::new(
                detector,
                format!("{name} = {v} at t = {t_s} s is not finite"),
            ));
        }
    }
    Ok(())
}
