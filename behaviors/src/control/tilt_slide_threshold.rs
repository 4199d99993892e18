//! Tilt / slide detection thresholds, eqs. (17)-(20), in the printed and a corrected form.
//!
//! While the robot pushes, `x_h` is the hands' forward displacement (m) and `θ_h` their pitch
//! (rad, positive nose-down about +y, i.e. the object tilting away) since the push began. The
//! procedure of Sec. III-B: push while `x_h < x_th` and `θ_h < θ_th`; then `θ_h ≥ θ_th` means
//! "tilt", `x_h ≥ x_th` means "slide".
//!
//! # Geometry, eqs. (17)-(18)
//! An object tilting about its front bottom edge, grasped at height `h` and horizontal distance
//! `l` behind that edge (`d = √(l² + h²)`, `α = atan(h/l)`, eq. 17), moves the grasp point by
//! `x_h = d cos α − d cos(α + θ_h) = l (1 − cos θ_h) + h sin θ_h ≈ θ_h h` (eq. 18).
//! [`tilting_hand_displacement_m`] gives the exact value.
//!
//! # The printed threshold and why it misclassifies
//! Eq. (20) as printed: `x_th = (θ_th + θ_mrg) h − x_mrg`. A tilting object reaches
//! `θ_h = θ_th` at `x_h ≈ θ_th h`; the printed `x_th` is below that whenever
//! `θ_mrg h < x_mrg`, i.e. `h < x_mrg/θ_mrg` = 1 m with the paper's margins. Below 1 m a
//! tilting object therefore crosses `x_th` first and is called "slide". With the paper's
//! numbers at `h = 0.4 m`: `x_th = 0.2 · 0.4 − 0.025 = 0.055 m`, reached at
//! `θ_h ≈ 0.1375 rad < θ_th = 0.175 rad`. That contradicts Fig. 11, where the PC case (grasped
//! well below 1 m) is detected as tilting, so the printed sign of `x_mrg` cannot be the one used.
//!
//! # The corrected threshold
//! For a tilting object to be called "tilt", `x_h` must still be below `x_th` when `θ_h`
//! reaches `θ_th`, with room for the two errors the margins of eq. (19) stand for: the
//! measured pitch may lag the true one by up to `θ_mrg` (so the true angle, and with it
//! `x_h = θ h`, may be up to `(θ_th + θ_mrg) h`), and the hand position may stray off the ideal
//! tilt line by up to `x_mrg` (impedance compliance, hand slip, `l (1 − cos θ)`). Both margins
//! must widen the tilt region, so
//!
//! `x_th = (θ_th + θ_mrg) h + x_mrg`,
//!
//! which sits above the tilt line `θ_th h` by `θ_mrg h + x_mrg ≥ x_mrg` at every height. It is
//! the printed eq. (20) with the sign of `x_mrg` flipped. A sliding object keeps `θ_h ≈ 0`,
//! never reaches `θ_th`, and is called "slide" with either form; the correction only costs push
//! distance (0.105 m instead of 0.055 m at `h = 0.4 m`).

use std::fmt;

/// Which eq. (20) to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ThresholdForm {
    /// `x_th = (θ_th + θ_mrg) h − x_mrg`, as printed (misclassifies tilting objects below
    /// `h = x_mrg/θ_mrg`).
    Printed,
    /// `x_th = (θ_th + θ_mrg) h + x_mrg` (module doc). The default.
    #[default]
    Corrected,
}

/// The constants of eqs. (19)-(20). Defaults are the paper's (Sec. III-D).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TiltSlideParams {
    /// `x_h,mrg`, m. Default 0.025.
    pub x_margin_m: f64,
    /// `θ_h,mrg`, rad. Default 0.025.
    pub theta_margin_rad: f64,
    /// `θ_h,th`, rad. Default 0.175.
    pub theta_threshold_rad: f64,
    /// Which form of eq. (20). Default [`ThresholdForm::Corrected`].
    pub form: ThresholdForm,
}

impl Default for TiltSlideParams {
    fn default() -> Self {
        TiltSlideParams {
            x_margin_m: 0.025,
            theta_margin_rad: 0.025,
            theta_threshold_rad: 0.175,
            form: ThresholdForm::Corrected,
        }
    }
}

/// The result of the detection so far.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TiltSlideVerdict {
    /// Neither threshold crossed: keep pushing.
    Undecided,
    /// `x_h ≥ x_th` (and `θ_h < θ_th`): the object slides.
    Slide,
    /// `θ_h ≥ θ_th`: the object tilts. Takes precedence if both are crossed in one sample,
    /// since a sliding object does not rotate the hands.
    Tilt,
}

/// Why thresholds could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum TiltSlideError {
    /// A margin or threshold is negative or not finite.
    BadParameter {
        /// Its name.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// The grasp height is not finite and positive.
    BadHeight {
        /// The rejected height, m.
        height_m: f64,
    },
    /// A measurement is not finite.
    NonFiniteMeasurement,
}

impl fmt::Display for TiltSlideError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TiltSlideError::BadParameter { what, value } => {
                write!(
                    f,
                    "tilt/slide threshold: {what} = {value} must be finite and >= 0"
                )
            }
            TiltSlideError::BadHeight { height_m } => write!(
                f,
                "tilt/slide threshold: grasp height {height_m} m must be finite and positive"
            ),
            TiltSlideError::NonFiniteMeasurement => {
                write!(f, "tilt/slide threshold: x_h or theta_h is not finite")
            }
        }
    }
}

impl std::error::Error for TiltSlideError {}

/// The two thresholds for one grasp height.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TiltSlideThresholds {
    /// `x_h,th`, m (eq. 20 in the chosen form; the printed form can be negative for low grasps).
    pub x_threshold_m: f64,
    /// `θ_h,th`, rad.
    pub theta_threshold_rad: f64,
}

impl TiltSlideThresholds {
    /// Eq. (20) for the grasp height `grasp_height_m` (m above the tilting edge, i.e. the floor).
    pub fn new(params: &TiltSlideParams, grasp_height_m: f64) -> Result<Self, TiltSlideError> {
        for (what, value) in [
            ("x_margin_m", params.x_margin_m),
            ("theta_margin_rad", params.theta_margin_rad),
            ("theta_threshold_rad", params.theta_threshold_rad),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(TiltSlideError::BadParameter { what, value });
            }
        }
        if !(grasp_height_m.is_finite() && grasp_height_m > 0.0) {
            return Err(TiltSlideError::BadHeight {
                height_m: grasp_height_m,
            });
        }
        let tilt_line = (params.theta_threshold_rad + params.theta_margin_rad) * grasp_height_m;
        let x_threshold_m = match params.form {
            ThresholdForm::Printed => tilt_line - params.x_margin_m, // eq. (20) as printed
            ThresholdForm::Corrected => tilt_line + params.x_margin_m,
        };
        Ok(TiltSlideThresholds {
            x_threshold_m,
            theta_threshold_rad: params.theta_threshold_rad,
        })
    }

    /// Classifies one sample of the hands' displacement `x_h_m` and pitch `theta_h_rad`.
    pub fn classify(
        &self,
        x_h_m: f64,
        theta_h_rad: f64,
    ) -> Result<TiltSlideVerdict, TiltSlideError> {
        if !(x_h_m.is_finite() && theta_h_rad.is_finite()) {
            return Err(TiltSlideError::NonFiniteMeasurement);
        }
        Ok(if theta_h_rad >= self.theta_threshold_rad {
            TiltSlideVerdict::Tilt
        } else if x_h_m >= self.x_threshold_m {
            TiltSlideVerdict::Slide
        } else {
            TiltSlideVerdict::Undecided
        })
    }
}

/// Eq. (18) before the small-angle step: the forward displacement, m, of a grasp point at
/// height `h_m` and horizontal distance `l_m` behind the tilting edge when the object has tilted
/// by `theta_rad`: `d cos α − d cos(α + θ) = l (1 − cos θ) + h sin θ`.
pub fn tilting_hand_displacement_m(l_m: f64, h_m: f64, theta_rad: f64) -> f64 {
    // eq. (17): d = sqrt(l^2 + h^2), alpha = atan(h / l)
    let d = l_m.hypot(h_m);
    let alpha = h_m.atan2(l_m);
    d * alpha.cos() - d * (alpha + theta_rad).cos()
}
