//! The Object Tilt / Slide Detection (Sec. III-B 3, Fig. 11) as an instance of the generic
//! key-motion matcher, probe name `tilt_slide`.
//!
//! The leaf pushes forward quasi-statically with impedance on and feeds, each tick, the hands'
//! x position x_h (m) and pitch θ_h (rad; positive when the object tips forward, the sign of
//! β, eq. 16: ẋ_h ≈ ẋ, θ̇_h ≈ β̇). The detector observes only x and β of the object motion:
//!
//! * displacement since the first sample, `(Δx_h, -, -, -, Δθ_h, -)`, compared by the strategies'
//!   `displacement` patterns with `$x_h_th` and `$theta_h_th` (the paper's procedure, thresholds
//!   of eq. 20 computed from the robot model by `control::tilt_slide_threshold`, passed in);
//! * rates, the least-squares slopes over a window of `window_s`, `(ẋ_h, -, -, -, θ̇_h, -)`,
//!   compared by the `rate` patterns of Table I with `$xdot_th` and `$betadot_th`.
//!
//! The verdict is the first strategy, in priority order, matched by either (eq. 9); its label
//! (`slide`, `tilt`) comes from the YAML. [`TiltSlideDetector::end_of_probe`] gives `still`.
//!
//! # Rate thresholds: the slide is tested at floor level
//! A tilting object moves the hands by ẋ_h = h θ̇_h (eq. 18 differentiated, h the grasp
//! height above the floor), so a slide test `ẋ_h > ẋ_th` with `|θ̇_h| < β̇_th` would call a
//! tilting object "slide" whenever h β̇ > ẋ_th while β̇ < β̇_th. Two ways out, both given to the
//! YAML as parameters:
//! * at the grasp, `ẋ_th = h β̇_th + ẋ_mrg` (`$xdot_th`, as eq. (20) does for displacements)
//!   puts the slide threshold above the tilt line by a margin: a pure tilt satisfies
//!   `ẋ_h > ẋ_th` only if θ̇_h > β̇_th + ẋ_mrg/h, which the slide pattern excludes;
//! * at floor level (`at: floor`, `strategy::key_motion`), `ẋ_h − h θ̇_h > ẋ_mrg`
//!   (`$xdot_mrg`): the tilt's own part is taken away rather than allowed for, so a pure tilt
//!   never crosses it, and a slide with θ̇_h ≈ 0 is seen once it moves at ẋ_mrg instead of
//!   h β̇_th + ẋ_mrg (0.003 against 0.0125 m/s at a 0.95 m grasp). `push.yaml` tests this way:
//!   in the 500-box sweep of issue 12 the slide verdict came 0.20-0.23 s after the slide began
//!   for ten heavy or castered boxes, which accelerate at 0.03-0.05 m/s² and reach h β̇_th
//!   only 0.15-0.2 s after they move.
//!
//! # Latency
//! With the post-onset rate above its threshold, the slope test fires at most one window after
//! the onset (see [`crate::spo::slope_window`]), plus one sample period: 0.1 s + 0.01 s with the
//! defaults and the 10 ms tree tick, inside issue 4's 0.2 s.
//!
//! # Two windows: slow onsets
//! That bound needs the rate to *reach* its threshold. Two kinds of onset do so late (issue 12's
//! sweeps, seeds 1 and 2):
//! * a heavy slide on casters accelerates at 0.03-0.05 m/s², so the floor-level rate reaches
//!   ẋ_mrg = 3 mm/s 0.2-0.25 s after the object moves;
//! * an object whose tipping force is within 1-2 % under the push cap tips with a moment
//!   excess of that 1-2 %: θ̇_h stayed at 0.005-0.006 rad/s for 0.4 s and reached
//!   β̇_th = 0.01 rad/s 0.3-0.5 s after the tilt began.
//!
//! A longer window sees a smaller rate above the same noise: the slope's standard deviation is
//! σ √(12 Δt / W) / W, so it falls as W^{-3/2}, and the same 5 σ budget allows a threshold
//! (0.1 / 0.2)^{3/2} = 0.35 times as large over 0.2 s. So the strategies list a second rate
//! pattern, the same motion over `$long_window_s` with `$betadot_th_long` and `$xdot_mrg_long`
//! (`trees/strategies/push.yaml`, `pivot.yaml`); the short one still answers a fast onset first
//! (at most 0.1 s), the long one a slow onset at most 0.2 s after it reaches the long
//! threshold. Only one window (0.2 s for both, the old thresholds halved for the slide) made
//! the catalog's tilts 40-90 ms later and the cupboard fall in the reach-limit pivot test.
//!
//! # Noise
//! The LS slope over N samples spanning W has standard deviation σ √(12/N) / W; with W = 0.1 s
//! and N = 10 that is 11 σ, so β̇_th = 0.01 rad/s stays 5 σ above noise for σ_θ ≤ 0.2 mrad.
//! The floor-level slide test (`at: floor`) compares ẋ_h − h θ̇_h with ẋ_mrg = 0.003 m/s, so it
//! needs √(σ_x² + h² σ_θ²) ≤ 5.5e-5 (m) for 5 σ: σ_θ ≤ 4.6e-5 rad at a 1.2 m grasp. The sim's
//! HRP-2-class noise (`--noise`) gives σ_x ≈ 1e-5 m and σ_θ ≈ 4e-5 rad (θ_h includes the grip's
//! turn from one wrist torque reading per hand). The rates are used only once the window is
//! full (11 samples): over its first half the slope's noise is 2.5 times larger. With the
//! grasp-level test (`$xdot_th`) the budget is the 0.2 mrad above.

use super::error::{SpoError, check_sample};
use super::key_motion_matcher::KeyMotionMatcher;
use super::rate_bank::RateBank;
use crate::strategy::{GRASP_HEIGHT_PARAM, Params, StrategySet};

/// Probe name in strategy YAML.
pub const PROBE: &str = "tilt_slide";

/// Tunable parts of the detector (defaults documented per field).
#[derive(Clone, Copy, Debug, PartialEq, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TiltSlideConfig {
    /// Slope window, s (default 0.1: one window bounds the latency, 10 samples at a 10 ms tick).
    pub window_s: f64,
    /// Tilt rate threshold β̇_th, rad/s (default 0.01: 5 σ above 0.2 mrad of θ_h noise, see the
    /// module doc; at 0.02 the quasi-statically tipping objects of the catalog took 0.23-0.42 s
    /// from the 2 mrad onset to reach it, over issue 4's 0.2 s; at 0.01, 0.09-0.10 s, measured).
    pub betadot_th_rad_s: f64,
    /// Margin ẋ_mrg of the slide rate threshold above the tilt line, m/s (default 0.003; with
    /// β̇_th = 0.01 the slide threshold is 0.0095 m/s at a 0.65 m grasp).
    pub xdot_mrg_m_s: f64,
    /// The long rate window, s, for slow onsets (default 0.2; bound as `$long_window_s`, module
    /// doc "Two windows").
    pub long_window_s: f64,
    /// β̇_th over the long window, rad/s (default 0.004: the 5 σ budget of `betadot_th_rad_s`
    /// at 0.2 mrad of θ_h noise, 0.01 × (0.1 / 0.2)^{3/2} = 0.0035, rounded up).
    pub betadot_th_long_rad_s: f64,
    /// ẋ_mrg over the long window, m/s (default 0.0015: the noise law gives 0.003 × 0.354 =
    /// 0.0011; 0.0015 keeps 8 σ of the sim's HRP-2-class noise, module doc "Noise").
    pub xdot_mrg_long_m_s: f64,
}

impl Default for TiltSlideConfig {
    fn default() -> Self {
        TiltSlideConfig {
            window_s: 0.1,
            betadot_th_rad_s: 0.01,
            xdot_mrg_m_s: 0.003,
            long_window_s: 0.2,
            betadot_th_long_rad_s: 0.004,
            xdot_mrg_long_m_s: 0.0015,
        }
    }
}

impl TiltSlideConfig {
    /// Whether every field is positive and finite.
    pub fn is_valid(&self) -> bool {
        [
            self.window_s,
            self.betadot_th_rad_s,
            self.xdot_mrg_m_s,
            self.long_window_s,
            self.betadot_th_long_rad_s,
            self.xdot_mrg_long_m_s,
        ]
        .iter()
        .all(|v| v.is_finite() && *v > 0.0)
    }

    /// The rate thresholds `(β̇_th rad/s, ẋ_mrg m/s)` that go with a rate window of
    /// `window_s`: the long ones for [`TiltSlideConfig::long_window_s`], else the probe's.
    pub fn rate_thresholds(&self, window_s: f64) -> (f64, f64) {
        if window_s == self.long_window_s {
            (self.betadot_th_long_rad_s, self.xdot_mrg_long_m_s)
        } else {
            (self.betadot_th_rad_s, self.xdot_mrg_m_s)
        }
    }
}

/// The `$parameters` of a tilt/slide key motion (module doc), from the robot model and the
/// operator settings only: `x_h_th` (m) and `theta_h_th` (rad) of eq. (20), `betadot_th`
/// (rad/s), `xdot_mrg` (m/s), `xdot_th = h β̇_th + ẋ_mrg` (m/s, the slide line at the grasp),
/// `grasp_height` (h, m, for `at: floor` patterns), and for the long window `long_window_s`
/// (s), `betadot_th_long` (rad/s) and `xdot_mrg_long` (m/s).
pub fn rate_params(
    x_h_th_m: f64,
    theta_h_th_rad: f64,
    config: &TiltSlideConfig,
    grasp_height_m: f64,
) -> Params {
    let mut p = Params::new();
    p.insert("x_h_th".into(), x_h_th_m);
    p.insert("theta_h_th".into(), theta_h_th_rad);
    p.insert("betadot_th".into(), config.betadot_th_rad_s);
    p.insert("xdot_mrg".into(), config.xdot_mrg_m_s);
    p.insert("long_window_s".into(), config.long_window_s);
    p.insert("betadot_th_long".into(), config.betadot_th_long_rad_s);
    p.insert("xdot_mrg_long".into(), config.xdot_mrg_long_m_s);
    // The slide rate threshold at the grasp sits above the tilt line ẋ_h = h θ̇_h (module doc).
    p.insert(
        "xdot_th".into(),
        grasp_height_m * config.betadot_th_rad_s + config.xdot_mrg_m_s,
    );
    p.insert(GRASP_HEIGHT_PARAM.into(), grasp_height_m);
    p
}

/// The thresholds from the robot model and the grasp, for one probe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TiltSlideThresholds {
    /// x_h,th of eq. (20), m.
    pub x_h_th_m: f64,
    /// θ_h,th, rad.
    pub theta_h_th_rad: f64,
    /// Height of the grasp point above the floor, m (kinematic; sets ẋ_th).
    pub grasp_height_m: f64,
}

/// A tilt/slide verdict and the signals at that moment.
#[derive(Clone, Debug, PartialEq)]
pub struct TiltSlideVerdict {
    /// Label from the YAML (`slide`, `tilt`), or `still`.
    pub verdict: String,
    /// The strategy matched, or `None` for `still`.
    pub strategy: Option<String>,
    /// Sim time of the verdict, s.
    pub time_s: f64,
    /// Δx_h since the probe started, m.
    pub x_h_m: f64,
    /// Δθ_h since the probe started, rad.
    pub theta_h_rad: f64,
    /// ẋ_h estimate, m/s, when the window was ready.
    pub xdot_m_s: Option<f64>,
    /// θ̇_h estimate, rad/s, when the window was ready.
    pub thetadot_rad_s: Option<f64>,
    /// The window of the rates above, s: the deciding pattern's own when it matched by rate,
    /// else the probe's.
    pub rate_window_s: f64,
    /// Whether the rate pattern matched (onset detection).
    pub by_rate: bool,
    /// Whether the displacement pattern matched (paper's thresholds).
    pub by_displacement: bool,
}

/// The tilt/slide state machine. Feed samples with [`TiltSlideDetector::update`].
#[derive(Clone, Debug)]
pub struct TiltSlideDetector {
    matcher: KeyMotionMatcher,
    /// Slopes of (Δx_h, Δθ_h) over the probe's window and each window a pattern names.
    rates: RateBank<2>,
    start: Option<(f64, f64)>,
    last: Option<(f64, f64, f64)>,
    verdict: Option<TiltSlideVerdict>,
}

impl TiltSlideDetector {
    /// Builds the detector from the strategies of `set` whose probe is `tilt_slide`. Binds
    /// `$x_h_th`, `$theta_h_th`, `$xdot_th` (= h β̇_th + ẋ_mrg) and `$betadot_th`.
    pub fn new(
        set: &StrategySet,
        config: TiltSlideConfig,
        th: TiltSlideThresholds,
    ) -> Result<TiltSlideDetector, SpoError> {
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if !config.is_valid() {
            return Err(SpoError::new(
                PROBE,
                format!("config {config:?} must be positive"),
            ));
        }
        if !ok(th.x_h_th_m) || !ok(th.theta_h_th_rad) || !ok(th.grasp_height_m) {
            return Err(SpoError::new(
                PROBE,
                format!("thresholds {th:?} must be positive"),
            ));
        }
        let params = rate_params(th.x_h_th_m, th.theta_h_th_rad, &config, th.grasp_height_m);
        let matcher = KeyMotionMatcher::new(set, PROBE, &params)
            .map_err(|e| SpoError::new(PROBE, e.to_string()))?;
        let rates = RateBank::new(config.window_s, &matcher.rate_windows_s());
        Ok(TiltSlideDetector {
            matcher,
            rates,
            start: None,
            last: None,
            verdict: None,
        })
    }

    /// Feeds one sample; returns the verdict once there is one (then it never changes).
    pub fn update(
        &mut self,
        t_s: f64,
        x_h_m: f64,
        theta_h_rad: f64,
    ) -> Result<Option<&TiltSlideVerdict>, SpoError> {
        if self.verdict.is_some() {
            return Ok(self.verdict.as_ref());
        }
        check_sample(
            PROBE,
            self.last.map(|l| l.0),
            t_s,
            &[("x_h", x_h_m), ("theta_h", theta_h_rad)],
        )?;
        let (x0, th0) = *self.start.get_or_insert((x_h_m, theta_h_rad));
        let (dx, dth) = (x_h_m - x0, theta_h_rad - th0);
        self.last = Some((t_s, dx, dth));
        self.rates.push(t_s, &[dx, dth]);
        // The rates only over a whole window: over its first half (ready, 6 samples) the slope's
        // noise is 2.5 times that of a full one (σ √(12/N) / W), and with the sim's HRP-2-class
        // noise the floor-level rate ẋ_h − h θ̇_h crossed ẋ_mrg there on two tipping boxes of
        // the 500-box sweep, 0.05 s into the push. No motion the push causes starts that early.
        let rates = &self.rates;
        let slopes = |w: Option<f64>| -> (Option<f64>, Option<f64>) {
            match rates.windows(w) {
                Some([x, th]) if x.full() && th.full() => (x.slope(), th.slope()),
                _ => (None, None),
            }
        };
        let rate_at = |w: Option<f64>| {
            let (xd, thd) = slopes(w);
            [xd, None, None, None, thd, None]
        };
        let disp = [Some(dx), None, None, None, Some(dth), None];
        if let Some(m) = self.matcher.verdict_windowed(rate_at, &disp) {
            // The rates shown are those the deciding pattern compared (its own window when it
            // matched by rate), else the probe's own.
            let window = m.rate_window_s;
            let (xd, thd) = slopes(window);
            self.verdict = Some(TiltSlideVerdict {
                verdict: m.candidate.verdict.clone(),
                strategy: Some(m.candidate.strategy.clone()),
                time_s: t_s,
                x_h_m: dx,
                theta_h_rad: dth,
                xdot_m_s: xd,
                thetadot_rad_s: thd,
                rate_window_s: window.unwrap_or(self.rates.default_s()),
                by_rate: m.by_rate,
                by_displacement: m.by_displacement,
            });
        }
        Ok(self.verdict.as_ref())
    }

    /// The push reached the end of the probe distance: the verdict is `still` unless one was
    /// already given.
    pub fn end_of_probe(&mut self, t_s: f64) -> &TiltSlideVerdict {
        let (_, dx, dth) = self.last.unwrap_or((t_s, 0.0, 0.0));
        let (xd, thd) = match self.rates.windows(None) {
            Some([x, th]) => (x.slope(), th.slope()),
            None => (None, None),
        };
        let rate_window_s = self.rates.default_s();
        self.verdict.get_or_insert_with(|| TiltSlideVerdict {
            verdict: "still".into(),
            strategy: None,
            time_s: t_s,
            x_h_m: dx,
            theta_h_rad: dth,
            xdot_m_s: xd,
            thetadot_rad_s: thd,
            rate_window_s,
            by_rate: false,
            by_displacement: false,
        })
    }

    /// The verdict, if any.
    pub fn verdict(&self) -> Option<&TiltSlideVerdict> {
        self.verdict.as_ref()
    }

    /// The matcher (for traces: candidates and bound thresholds).
    pub fn matcher(&self) -> &KeyMotionMatcher {
        &self.matcher
    }
}
