//! The Object Leaving Floor Detection (Sec. III-C 3, Fig. 10), probe name `leaving_floor`.
//!
//! The leaf raises the commanded upward hand force quasi-statically and feeds, each tick, per
//! hand `[left, right]`: the commanded upward force the hand applies to the object, and the
//! measured reaction, both as positive magnitudes in N (the reaction is −f_z of the wrist
//! reading in the world frame, since readings are the force of the object on the hand, see
//! [`crate::robot_io`]).
//!
//! While the object stands on the floor the reaction follows the command; once the hands carry
//! its whole weight it leaves the floor and the reaction stops rising ("saturation", eq. 21 and
//! ref. [12]). The test runs on the sums over both hands (a centre of mass off the middle
//! shares the weight unevenly, but both readings stop rising together):
//!
//! 1. least-squares slopes over a window of `window_s` of the commanded and measured sums;
//! 2. *armed* once the measured slope has been at least `tracking_ratio` of the commanded one
//!    (the hands are in contact and the reaction follows; reported, no longer a condition:
//!    the corner rise of 3. rejects the start-up lag it was for);
//! 3. *lifted* when the command rises at `min_command_rate_n_s` or more, and the measured
//!    slope falls below `saturation_ratio` of the commanded one, *and* the object's lowest
//!    bottom corner has risen `lift_rise_m`, at each of the last `rise_confirm_samples`
//!    samples (the floor let go: an object that tips under the pull also stops the reaction
//!    for a while, see [`crate::spo::floor_clearance`]); the saturation force is the measured
//!    force per hand at that sample;
//! 4. when a hand's command reaches f_z,th (eq. 25 capped, 20 N in the paper; input): *lifted*
//!    if the lowest corner has risen `lift_rise_m` over the last `rise_confirm_samples`
//!    samples with the reaction `min_gap_n` below the command, else *still*.
//!
//! # Latency
//! After saturation the measured sum is flat; a fraction u of the window after the kink makes
//! the slope ratio `1 − 3u² + 2u³` (see [`crate::spo::slope_window`]), below 0.3 once u > 0.637:
//! 0.637 × 0.15 s = 0.096 s, plus one 10 ms tick, without noise. With noise the ratio
//! fluctuates, but a window lying wholly after the kink holds only noise: as long as the noise
//! slope stays below `saturation_ratio` × the commanded rate, the verdict comes at most one
//! window plus one tick after saturation, 0.16 s, inside issue 4's 0.2 s. The corner rise
//! needs 0.141 s to reach `lift_rise_m` after the floor let go and two ticks more to be
//! confirmed, 0.161 s; where that comes after the force test it sets the latency.
//!
//! # Why this is not written as a key-motion pattern
//! The generic matcher compares an *object motion* with ṽ (Table II: ż > ε). This probe
//! measures no object motion, only forces; saturation is a test on force slopes. So the
//! detector is its own state machine, configured by [`LeavingFloorConfig`]; it takes from YAML
//! only which strategy (and verdict label) the probe proves, `lift` / `lifted`.
//!
//! # Noise
//! With N samples over W the slope noise is σ √(12/N)/W: for W = 0.15 s, N = 15, a per-hand
//! force noise of 0.05 N gives 0.42 N/s on the sum, a tenth of a 2 N/s-per-hand ramp, far from
//! the 0.7 → 0.3 drop the test needs.

use super::error::{SpoError, check_sample};
use super::slope_window::SlopeWindow;
use crate::strategy::StrategySet;

/// Probe name in strategy YAML.
pub const PROBE: &str = "leaving_floor";

/// Tunable parts of the detector (defaults documented per field).
#[derive(Clone, Copy, Debug, PartialEq, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LeavingFloorConfig {
    /// Slope window, s (default 0.15; bounds the latency, see the module doc).
    pub window_s: f64,
    /// Measured/commanded slope ratio below which the reaction is saturated (default 0.3).
    pub saturation_ratio: f64,
    /// Ratio the reaction must reach first to arm the test (default 0.7).
    pub tracking_ratio: f64,
    /// Minimum rate of the commanded sum for the ratio to be meaningful, N/s (default 0.5).
    pub min_command_rate_n_s: f64,
    /// Mean command per hand below which the test neither arms nor saturates, N (default 0.5).
    /// At the foot of the ramp the command rises at a small fraction of its final rate, and
    /// the hands' settling after the grasp moves the reading by tenths of a newton: measured,
    /// that fired "lifted" on the 18 kg tool cart 0.08 N into the ramp when the force test
    /// decided alone (the gate was 2.0 N then). The corner-rise condition now rejects that
    /// (the cart stays on the floor), and 2.0 N held back the verdict on a 1 kg box that the
    /// grasp itself had half lifted by 0.25 s (issue 12); 0.5 N keeps the slope ratio's
    /// denominator well away from zero.
    pub min_force_n: f64,
    /// Gap between the commanded and the measured sums the saturation test also needs, N
    /// (default 1.5). The wrist z-force dips by up to 0.6 N per hand for about 0.05 s now and
    /// then while the reaction follows the command (measured on the speaker cabinet and the
    /// cupboard), enough to drop one window's slope ratio; tracking lags the command by up to
    /// 0.5 N on the sum. After a real saturation the sums part at the ramp rate (12 N/s at the
    /// leaf's default 6 N/s per hand), so 1.5 N is reached 0.125 s after it, about when the
    /// slope test fires (0.096 s + the confirmation).
    pub min_gap_n: f64,
    /// Consecutive samples that must pass the saturation test, (default 3: 20 ms of the 10 ms
    /// tree tick after the first). A dip of the reading lasts about 50 ms and is followed by a
    /// catch-up whose slope ratio is above 1, so a dip rarely passes three samples in a row
    /// together with the gap test, while a real saturation passes every sample from then on.
    pub confirm_samples: u32,
    /// Rise of the object's lowest bottom corner, m, that must come with the saturation
    /// (default 1.5e-4; see [`crate::spo::floor_clearance`]). A reaction that stops rising while
    /// the object turns about a bottom edge (tipping under the pull) is not a lift: the force
    /// follows again once the hands have moved. After a real lift the hands rise at
    /// `gap / D`, the gap growing at the ramp rate: 6 N/s per hand against the probe's
    /// D = 400 N·s/m give `0.0075 t²` m, 0.15 mm after 0.141 s, and the rise goes on growing.
    /// On the floor the estimate is not zero. Without sensor noise it stays within ±0.03 mm
    /// (grip stretch and turn, measured on a 10.6 kg box and on four boxes the pull tips 2-10
    /// mrad). With HRP-2-class noise (`--noise`) it carries, besides each sample's scatter (see
    /// `rise_confirm_samples`), a part that drifts up as the pull tips the object: measured on
    /// 32 boxes too heavy to lift (the 28 nearest the lift boundary and four the old 0.1 mm read
    /// `lifted`), the estimate held over three samples reached 0.085 mm. 0.15 mm is 1.8 times
    /// that, and four per-sample scatters above it. The drift does not grow with the object's
    /// turn (0.085 mm at 1.3 mrad, 0.067 mm at 7.4 mrad), so neither does the threshold.
    pub lift_rise_m: f64,
    /// Consecutive samples at which the lowest corner's rise must be `lift_rise_m` or more
    /// (default 3: as `confirm_samples` for the force, 20 ms of the 10 ms tick after the first).
    /// The estimate of each sample carries the wrist sensors' noise: the grip's turn comes from
    /// one torque reading per hand, which with `--noise` scatters by about 4e-5 rad from sample
    /// to sample, and through the far corner's lever the rise by σ = 0.9-1.9e-5 m (measured,
    /// sample-to-sample differences over √2, on five boxes). On top of the drift of
    /// `lift_rise_m` (0.06-0.08 mm), one sample past the old 0.1 mm was a 1-3 σ event among the
    /// hundreds of the ramp and the hold at f_z,th: it read `lifted` for four boxes too heavy to
    /// lift in the 500-box noisy sweep. Three in a row is about the cube of that chance. A
    /// lifted object's rise grows by 2e-5 m per tick already as it crosses 0.15 mm, and faster
    /// after, so the confirmation costs about its two ticks (measured on 53 lifts of the sweeps,
    /// with the new `lift_rise_m`: 0 to 50 ms later than before).
    pub rise_confirm_samples: u32,
    /// Time the command is held at f_z,th before the verdict is `still`, s (default
    /// `HOLD_AT_CAP_S`).
    pub hold_at_cap_s: f64,
}

/// Default of [`LeavingFloorConfig::hold_at_cap_s`], s. The probe's ramp runs at a constant
/// rate to f_z,th and stops there. An object the pull tips follows the command only as the hands
/// rise, with a time constant `D L² / K_r` (D the pull's damping, L the grasp's distance from the
/// edge it turns about, K_r the hands' and grip's rotational stiffness in series): 0.34 s for a
/// 0.58 m lever, so 0.5 s lets it close three quarters of its lag; a lift in that time (its weight
/// share just under f_z,th) is then seen by the corner rise.
pub const HOLD_AT_CAP_S: f64 = 0.5;

impl Default for LeavingFloorConfig {
    fn default() -> Self {
        LeavingFloorConfig {
            window_s: 0.15,
            saturation_ratio: 0.3,
            tracking_ratio: 0.7,
            min_command_rate_n_s: 0.5,
            min_force_n: 0.5,
            min_gap_n: 1.5,
            confirm_samples: 3,
            lift_rise_m: 1.5e-4,
            rise_confirm_samples: 3,
            hold_at_cap_s: HOLD_AT_CAP_S,
        }
    }
}

/// What the probe concluded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LeavingFloorOutcome {
    /// The reaction saturated: the object leaves the floor.
    Lifted,
    /// The command reached f_z,th without saturation.
    Still,
}

/// The verdict and the forces at that moment.
#[derive(Clone, Debug, PartialEq)]
pub struct LeavingFloorVerdict {
    /// Outcome.
    pub outcome: LeavingFloorOutcome,
    /// Label: the YAML verdict of the lift strategy (`lifted`) or `still`.
    pub verdict: String,
    /// The strategy proved (`lift`), or `None` for still.
    pub strategy: Option<String>,
    /// Sim time of the verdict, s.
    pub time_s: f64,
    /// Measured force per hand at the verdict, N (the saturation force when lifted).
    pub measured_n: [f64; 2],
    /// Commanded force per hand at the verdict, N.
    pub command_n: [f64; 2],
    /// Rise of the object's lowest bottom corner at the verdict, m (as fed to `update`).
    pub lowest_rise_m: f64,
}

/// The leaving-floor state machine.
#[derive(Clone, Debug)]
pub struct LeavingFloorDetector {
    config: LeavingFloorConfig,
    f_z_th_n: f64,
    lift_strategy: String,
    lift_verdict: String,
    cmd: SlopeWindow,
    meas: SlopeWindow,
    armed: bool,
    /// Consecutive samples that passed the saturation test.
    saturated_samples: u32,
    /// Consecutive samples whose lowest-corner rise reached `lift_rise_m`.
    risen_samples: u32,
    /// When the command first reached f_z,th, s.
    at_cap_since_s: Option<f64>,
    last_t_s: Option<f64>,
    verdict: Option<LeavingFloorVerdict>,
}

impl LeavingFloorDetector {
    /// Builds the detector. `f_z_th_n` is the per-hand force limit (eq. 25 capped). The strategy
    /// proved and its label come from the highest-priority strategy of `set` naming this probe.
    pub fn new(
        set: &StrategySet,
        config: LeavingFloorConfig,
        f_z_th_n: f64,
    ) -> Result<LeavingFloorDetector, SpoError> {
        let c = config;
        let ok = c.window_s.is_finite()
            && c.window_s > 0.0
            && c.min_command_rate_n_s.is_finite()
            && c.min_command_rate_n_s > 0.0
            && c.min_force_n.is_finite()
            && c.min_force_n >= 0.0
            && c.min_gap_n.is_finite()
            && c.min_gap_n >= 0.0
            && c.lift_rise_m.is_finite()
            && c.lift_rise_m >= 0.0
            && c.hold_at_cap_s.is_finite()
            && c.hold_at_cap_s >= 0.0
            && c.saturation_ratio > 0.0
            && c.saturation_ratio < c.tracking_ratio
            && c.tracking_ratio <= 1.0;
        if !ok {
            return Err(SpoError::new(
                PROBE,
                format!("config {c:?}: need window, rate > 0 and 0 < saturation < tracking <= 1"),
            ));
        }
        if !(f_z_th_n.is_finite() && f_z_th_n > 0.0) {
            return Err(SpoError::new(
                PROBE,
                format!("f_z_th {f_z_th_n} N must be positive"),
            ));
        }
        let s = set
            .for_probe(PROBE)
            .next()
            .ok_or_else(|| SpoError::new(PROBE, "no strategy names this probe"))?;
        let verdict = s
            .key_motion
            .as_ref()
            .map(|k| k.verdict.clone())
            .unwrap_or_default();
        Ok(LeavingFloorDetector {
            config,
            f_z_th_n,
            lift_strategy: s.name.clone(),
            lift_verdict: verdict,
            cmd: SlopeWindow::new(c.window_s),
            meas: SlopeWindow::new(c.window_s),
            armed: false,
            saturated_samples: 0,
            risen_samples: 0,
            at_cap_since_s: None,
            last_t_s: None,
            verdict: None,
        })
    }

    /// Feeds one sample; returns the verdict once there is one (then it never changes).
    /// `lowest_rise_m` is the rise of the object's lowest bottom corner since the probe start,
    /// m, as the hands see it ([`crate::spo::FloorClearance`]).
    pub fn update(
        &mut self,
        t_s: f64,
        command_n: [f64; 2],
        measured_n: [f64; 2],
        lowest_rise_m: f64,
    ) -> Result<Option<&LeavingFloorVerdict>, SpoError> {
        if self.verdict.is_some() {
            return Ok(self.verdict.as_ref());
        }
        check_sample(
            PROBE,
            self.last_t_s,
            t_s,
            &[
                ("left command", command_n[0]),
                ("right command", command_n[1]),
                ("left measured", measured_n[0]),
                ("right measured", measured_n[1]),
                ("lowest rise", lowest_rise_m),
            ],
        )?;
        self.last_t_s = Some(t_s);
        if lowest_rise_m >= self.config.lift_rise_m {
            self.risen_samples += 1;
        } else {
            self.risen_samples = 0;
        }
        let risen = self.risen_samples >= self.config.rise_confirm_samples.max(1);
        self.cmd.push(t_s, command_n[0] + command_n[1]);
        self.meas.push(t_s, measured_n[0] + measured_n[1]);
        if let (Some(bc), Some(bm)) = (self.cmd.slope(), self.meas.slope())
            && bc >= self.config.min_command_rate_n_s
            && 0.5 * (command_n[0] + command_n[1]) >= self.config.min_force_n
        {
            let ratio = bm / bc;
            let gap_n = (command_n[0] + command_n[1]) - (measured_n[0] + measured_n[1]);
            if ratio >= self.config.tracking_ratio {
                self.armed = true;
            }
            // Not gated on `armed` any more: the start-up lag it rejected never comes with a
            // rise of the lowest corner, and an object the grasp had already lifted (a 1 kg
            // box on casters, its weight in the tare) never makes the reaction follow.
            if ratio < self.config.saturation_ratio && gap_n >= self.config.min_gap_n {
                self.saturated_samples += 1;
            } else {
                self.saturated_samples = 0;
            }
            // The force says saturated; the floor let go only if the lowest corner rose too.
            if self.saturated_samples >= self.config.confirm_samples.max(1) && risen {
                self.verdict = Some(LeavingFloorVerdict {
                    outcome: LeavingFloorOutcome::Lifted,
                    verdict: self.lift_verdict.clone(),
                    strategy: Some(self.lift_strategy.clone()),
                    time_s: t_s,
                    measured_n,
                    command_n,
                    lowest_rise_m,
                });
                return Ok(self.verdict.as_ref());
            }
        }
        if command_n.iter().any(|f| *f >= self.f_z_th_n) {
            // At f_z,th the ramp stops and the slope test means nothing; the floor has let go
            // if the lowest corner rose and the reaction stays below the command (a lift at the
            // very end of the ramp: measured, a 3.7 kg box, 18.1 of 20 N per hand, 0.2 mm).
            // The command is held `hold_at_cap_s` for the reaction to catch up first: an object
            // the pull had tipped follows the command only as fast as the hands rise.
            let since = *self.at_cap_since_s.get_or_insert(t_s);
            let gap_n = (command_n[0] + command_n[1]) - (measured_n[0] + measured_n[1]);
            let lifted = risen && gap_n >= self.config.min_gap_n;
            let (outcome, verdict, strategy) = if lifted {
                (
                    LeavingFloorOutcome::Lifted,
                    self.lift_verdict.clone(),
                    Some(self.lift_strategy.clone()),
                )
            } else if t_s - since >= self.config.hold_at_cap_s - 1e-9 {
                (LeavingFloorOutcome::Still, "still".into(), None)
            } else {
                return Ok(None);
            };
            self.verdict = Some(LeavingFloorVerdict {
                outcome,
                verdict,
                strategy,
                time_s: t_s,
                measured_n,
                command_n,
                lowest_rise_m,
            });
        }
        Ok(self.verdict.as_ref())
    }

    /// Whether the reaction has been seen following the command.
    pub fn armed(&self) -> bool {
        self.armed
    }

    /// The verdict, if any.
    pub fn verdict(&self) -> Option<&LeavingFloorVerdict> {
        self.verdict.as_ref()
    }

    /// The per-hand force limit f_z,th, N.
    pub fn f_z_th_n(&self) -> f64 {
        self.f_z_th_n
    }
}
