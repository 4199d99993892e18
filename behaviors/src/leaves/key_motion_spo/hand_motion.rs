//! The object motion a key-motion probe measures: the hands' mean grasp pose relative to its
//! pose at the probe start, as a 6-vector of displacements and least-squares rates (eq. 16;
//! observability in the parent module's doc).

use haul_engine::Value;
use nalgebra::Vector3;

use crate::leaves::geometry::HandPair;
use crate::spo::error::check_sample;
use crate::spo::{RateBank, SpoError};
use crate::strategy::Measured;
use crate::strategy::key_motion::COMPONENT_NAMES;

use super::DETECTOR;

/// Which of the six components `(x, y, z, α, β, γ)` a probe compares.
pub type Observed = [bool; 6];

/// Parses an `observe` list of component names (`x y z alpha beta gamma`, eq. 3 order names).
/// Errors name the bad entry; an empty list observes nothing and is refused.
pub fn parse_observed(names: &[Value]) -> Result<Observed, String> {
    let mut obs = [false; 6];
    for (i, v) in names.iter().enumerate() {
        let Value::Str(s) = v else {
            return Err(format!("observe[{i}] = {v} is not a component name"));
        };
        let Some(k) = COMPONENT_NAMES.iter().position(|c| *c == &**s) else {
            return Err(format!(
                "observe[{i}] = `{s}` is not one of {}",
                COMPONENT_NAMES.join(", ")
            ));
        };
        obs[k] = true;
    }
    if !obs.contains(&true) {
        return Err("observe lists no component: the probe could never match".into());
    }
    Ok(obs)
}

/// The displacement of the hands' mean grasp pose from `start` to `now`: `(x, y, z)` of the
/// mean translation, m, and `(α, β, γ)`, rad, the mean of the two hands' rotation increments
/// `R(t) R(0)⁻¹` as fixed-axis roll, pitch, yaw (module doc). Averaging Euler triples is the
/// mean rotation to second order in the angles, ample for probe-sized motions (< 0.3 rad).
pub fn hands_displacement(start: &HandPair, now: &HandPair) -> [f64; 6] {
    let mut d = [0.0; 6];
    for k in 0..2 {
        let t = now[k].translation.vector - start[k].translation.vector;
        let (r, p, y) = (now[k].rotation * start[k].rotation.inverse()).euler_angles();
        for (di, v) in d.iter_mut().zip([t.x, t.y, t.z, r, p, y]) {
            *di += 0.5 * v;
        }
    }
    d
}

/// The measured object motion at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectMotion {
    /// Displacement since the probe start, `(x, y, z)` m and `(α, β, γ)` rad.
    pub displacement: [f64; 6],
    /// Least-squares rates over the probe's window, m/s and rad/s; `None` until the window is
    /// ready.
    pub rate: [Option<f64>; 6],
}

impl ObjectMotion {
    /// Rates `rate` (of any window) masked to the observed components, for eq. (9).
    pub fn observed_rate(rate: &[Option<f64>; 6], observed: &Observed) -> Measured {
        std::array::from_fn(|k| if observed[k] { rate[k] } else { None })
    }

    /// The motion masked to the observed components, `(rate, displacement)` for eq. (9).
    pub fn measured(&self, observed: &Observed) -> (Measured, Measured) {
        let mut rate = [None; 6];
        let mut disp = [None; 6];
        for k in 0..6 {
            if observed[k] {
                rate[k] = self.rate[k];
                disp[k] = Some(self.displacement[k]);
            }
        }
        (rate, disp)
    }

    /// Norm of the translation part of the displacement, m (the hands' travel).
    pub fn travel_m(&self) -> f64 {
        Vector3::new(
            self.displacement[0],
            self.displacement[1],
            self.displacement[2],
        )
        .norm()
    }
}

/// The object motion estimated from the hands' poses (eq. 16; module doc), plus the grip's
/// rotational deflection: the object turns as the hands do plus the grip's turn under their
/// torque (issue 12: the hands' rotational damping held a tipping object's hands back, and
/// their pitch alone lagged the object's enough for a tilt to read as a slide).
#[derive(Clone, Debug)]
pub struct HandMotionEstimate {
    start: Option<HandPair>,
    /// The grip's turn at the first sample, rad (world roll, pitch, yaw).
    grip0_rad: Option<Vector3<f64>>,
    last_t_s: Option<f64>,
    /// Slopes of the six components over the probe's window and each window a pattern names.
    rates: RateBank<6>,
}

impl HandMotionEstimate {
    /// An estimate with rate windows of `window_s` seconds, and of each of `extra_windows_s`
    /// (the lengths the probe's patterns name; all positive and finite).
    pub fn new(window_s: f64, extra_windows_s: &[f64]) -> Result<HandMotionEstimate, SpoError> {
        for w in std::iter::once(&window_s).chain(extra_windows_s) {
            if !(w.is_finite() && *w > 0.0) {
                return Err(SpoError::new(
                    DETECTOR,
                    format!("window_s {w} must be positive"),
                ));
            }
        }
        Ok(HandMotionEstimate {
            start: None,
            grip0_rad: None,
            last_t_s: None,
            rates: RateBank::new(window_s, extra_windows_s),
        })
    }

    /// The rates over the window of `window_s` (`None`: the probe's own) at the last sample,
    /// m/s and rad/s; each `None` until that window is ready, all `None` for a length the
    /// estimate was not built with.
    pub fn rates(&self, window_s: Option<f64>) -> [Option<f64>; 6] {
        match self.rates.windows(window_s) {
            Some(ws) => std::array::from_fn(|k| ws[k].slope()),
            None => [None; 6],
        }
    }

    /// The probe's own window, s.
    pub fn window_s(&self) -> f64 {
        self.rates.default_s()
    }

    /// Feeds the hands' poses at `t_s` and the grip's turn `grip_rad` then (the mean hand
    /// torque about the grasp point over the grip's rotational stiffness, world axes, rad; zero
    /// for a rigid grip); the first sample is the probe's start. Errors on a time that does not
    /// increase or a non-finite pose.
    pub fn update(
        &mut self,
        t_s: f64,
        hands: &HandPair,
        grip_rad: &Vector3<f64>,
    ) -> Result<ObjectMotion, SpoError> {
        let start = *self.start.get_or_insert(*hands);
        let grip0 = *self.grip0_rad.get_or_insert(*grip_rad);
        let mut d = hands_displacement(&start, hands);
        // Small angles: the fixed-axis increments add the grip's turn component by component.
        for k in 0..3 {
            d[3 + k] += grip_rad[k] - grip0[k];
        }
        let named: Vec<(&str, f64)> = COMPONENT_NAMES.iter().copied().zip(d).collect();
        check_sample(DETECTOR, self.last_t_s, t_s, &named)?;
        self.last_t_s = Some(t_s);
        self.rates.push(t_s, &d);
        Ok(ObjectMotion {
            displacement: d,
            rate: self.rates(None),
        })
    }
}
