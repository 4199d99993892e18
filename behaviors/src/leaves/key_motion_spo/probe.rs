//! The pure key-motion probe: the hand motion estimate bound to the [`KeyMotionMatcher`] of one
//! probe (eq. 9 on every sample), and the `$parameters` it binds.

use crate::control::tilt_slide_threshold::TiltSlideThresholds as Eq20Thresholds;
use crate::leaves::geometry::HandPair;
use crate::spo::{KeyMotionMatcher, SpoError, TiltSlideConfig};
use crate::strategy::{Params, StrategySet};

use super::DETECTOR;
use super::hand_motion::{HandMotionEstimate, ObjectMotion, Observed};

/// A probe's verdict and the motion at that moment.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyMotionVerdict {
    /// Label from the YAML (e.g. `tilt`), or `still`.
    pub verdict: String,
    /// The strategy matched; `None` for `still`.
    pub strategy: Option<String>,
    /// Sim time of the verdict, s.
    pub time_s: f64,
    /// The measured motion at the verdict (every component, observed or not); its rates are
    /// over [`KeyMotionVerdict::rate_window_s`].
    pub motion: ObjectMotion,
    /// The window of the rates in `motion`, s: the deciding pattern's own when it matched by
    /// rate, else the probe's.
    pub rate_window_s: f64,
    /// Whether the rate pattern (eqs. 6-9) matched.
    pub by_rate: bool,
    /// Whether the displacement pattern (Sec. III-B 3) matched.
    pub by_displacement: bool,
}

/// The pure probe: the motion estimate bound to the matcher of one probe (eq. 9 each sample).
#[derive(Clone, Debug)]
pub struct KeyMotionProbe {
    matcher: KeyMotionMatcher,
    estimate: HandMotionEstimate,
    observed: Observed,
    last: Option<(f64, ObjectMotion)>,
    verdict: Option<KeyMotionVerdict>,
}

impl KeyMotionProbe {
    /// The probe `probe` over the strategies of `set` naming it, `$parameters` bound from
    /// `params`. Errors when no strategy names the probe or a parameter is unbound.
    pub fn new(
        set: &StrategySet,
        probe: &str,
        params: &Params,
        observed: Observed,
        window_s: f64,
    ) -> Result<KeyMotionProbe, SpoError> {
        let matcher = KeyMotionMatcher::new(set, probe, params)
            .map_err(|e| SpoError::new(DETECTOR, format!("probe `{probe}`: {e}")))?;
        let estimate = HandMotionEstimate::new(window_s, &matcher.rate_windows_s())?;
        Ok(KeyMotionProbe {
            matcher,
            estimate,
            observed,
            last: None,
            verdict: None,
        })
    }

    /// Feeds the hands' poses and the grip's turn (see [`HandMotionEstimate::update`]) at
    /// `t_s`; returns the verdict once there is one (it then never changes).
    pub fn update(
        &mut self,
        t_s: f64,
        hands: &HandPair,
        grip_rad: &nalgebra::Vector3<f64>,
    ) -> Result<Option<&KeyMotionVerdict>, SpoError> {
        if self.verdict.is_some() {
            return Ok(self.verdict.as_ref());
        }
        let motion = self.estimate.update(t_s, hands, grip_rad)?;
        self.last = Some((t_s, motion));
        let (_, disp) = motion.measured(&self.observed);
        let (estimate, observed) = (&self.estimate, &self.observed);
        let rate_at = |w| ObjectMotion::observed_rate(&estimate.rates(w), observed);
        if let Some(m) = self.matcher.verdict_windowed(rate_at, &disp) {
            // The rates kept are those the deciding pattern compared (its own window when it
            // matched by rate), else the probe's own.
            let window = m.rate_window_s;
            let mut motion = motion;
            if window.is_some() {
                motion.rate = self.estimate.rates(window);
            }
            self.verdict = Some(KeyMotionVerdict {
                verdict: m.candidate.verdict.clone(),
                strategy: Some(m.candidate.strategy.clone()),
                time_s: t_s,
                motion,
                rate_window_s: window.unwrap_or(self.estimate.window_s()),
                by_rate: m.by_rate,
                by_displacement: m.by_displacement,
            });
        }
        Ok(self.verdict.as_ref())
    }

    /// The probe ran out of force or travel: `still`, unless a verdict was already given.
    pub fn end_of_probe(&mut self, t_s: f64) -> &KeyMotionVerdict {
        let motion = self.last.map_or(
            ObjectMotion {
                displacement: [0.0; 6],
                rate: [None; 6],
            },
            |l| l.1,
        );
        let rate_window_s = self.estimate.window_s();
        self.verdict.get_or_insert_with(|| KeyMotionVerdict {
            verdict: "still".into(),
            strategy: None,
            time_s: t_s,
            motion,
            rate_window_s,
            by_rate: false,
            by_displacement: false,
        })
    }

    /// The last motion fed, if any.
    pub fn last_motion(&self) -> Option<&ObjectMotion> {
        self.last.as_ref().map(|l| &l.1)
    }

    /// The matcher (candidates in priority order, for traces).
    pub fn matcher(&self) -> &KeyMotionMatcher {
        &self.matcher
    }
}

/// The `$parameters` a key-motion probe binds (module doc): eq. (20) thresholds `th` at grasp
/// height `grasp_height_m`, the rate thresholds of `config`, and the force `f_push_n` per hand.
pub fn probe_params(
    th: &Eq20Thresholds,
    config: &TiltSlideConfig,
    grasp_height_m: f64,
    f_push_n: f64,
) -> Params {
    let mut p = crate::spo::tilt_slide::rate_params(
        th.x_threshold_m,
        th.theta_threshold_rad,
        config,
        grasp_height_m,
    );
    p.insert("f_push_n".into(), f_push_n);
    p
}
