//! [`MissionContext`]: the user context `C` of every mission tree (issue 4).
//!
//! It owns the [`Controller`], the robot's kinematic [`ObjectModel`] (shape and grasp
//! candidates only; no mass, centre of mass or friction), the [`StrategySet`], the thresholds
//! derived from the robot model (eq. (25) hand force limit, eq. (20) tilt/slide thresholds) and
//! the [`MissionRecord`] of SPO signals and verdicts.
//!
//! The runner owns the clock: between two tree ticks it calls [`MissionContext::control_period`]
//! once per control period (sensor frame in, joint command out, then the robot steps). Leaves
//! only send requests to the controller and read [`Controller::state`]; none touches the robot.

use nalgebra::{Isometry3, Vector3};

use crate::control::controller::{ControlError, Controller};
use crate::control::impedance::{AxisImpedance, ImpedanceParams};
use crate::control::tilt_slide_threshold::{TiltSlideParams, TiltSlideThresholds};
use crate::leaves::force_mean::HandForceMean;
use crate::leaves::geometry::reaching_convention;
use crate::leaves::record::MissionRecord;
use crate::object_model::ObjectModel;
use crate::robot_io::{JointCommand, SensorFrame, Side};
use crate::spo::{LeavingFloorConfig, TiltSlideConfig};
use crate::strategy::{HandConvention, StrategySet};

/// Settings of a mission that come from the robot or the operator, never from the object.
#[derive(Clone, Debug)]
pub struct MissionConfig {
    /// Cap on the eq. (25) hand force limit for lifting, N per hand (the paper's 20 N,
    /// Sec. III-C).
    pub force_cap_n: f64,
    /// Cap on the eq. (25) hand force limit for the tilt/slide push, N per hand (operator
    /// setting; default 30 N: at a 1.1 m grasp, eq. (28) then shifts the CoM back by
    /// 2 × 30 × 1.1 / (m g) ≈ 0.11 m for HRP-2's 58 kg, the most the soles allow).
    pub push_cap_n: f64,
    /// Constants and form of eq. (20) (corrected form by default).
    pub tilt_slide_params: TiltSlideParams,
    /// Rate thresholds and window of the tilt/slide detector.
    pub tilt_slide: TiltSlideConfig,
    /// Window and ratios of the leaving-floor detector.
    pub leaving_floor: LeavingFloorConfig,
    /// Hand orientation in each grasp point's contact frame (geometric calculator).
    pub hand_convention: HandConvention,
    /// Eq. (27) gains while the leaving-floor probe pulls up (see [`probe_impedance`]).
    pub lift_probe_impedance: ImpedanceParams,
    /// Eq. (27) gains while the tilt/slide probe pushes (see [`probe_impedance`]).
    pub push_probe_impedance: ImpedanceParams,
    /// Rotational stiffness of the robot's grip, N·m/rad per hand, for strategies that ask for
    /// grip compensation (`hands: {grip_compensation: true}`); a property of the hand, not of
    /// the object (haul-sim models HRP-2's grip at 500 N·m/rad).
    pub grip_rot_stiffness_nm_rad: f64,
    /// Translational stiffness of the robot's grip, N/m per hand: how far a hand moves against
    /// the object it holds per newton (haul-sim models HRP-2's grip at 2e4 N/m). The
    /// leaving-floor probe takes this stretch out of the hands' rise.
    pub grip_lin_stiffness_n_m: f64,
}

/// The leaving-floor probe's impedance: translation as [`probe_impedance`] with D = 400 N·s/m
/// (so the hands follow the object up), rotation **stiff** (M, D, K = 5, 200, 2000; ζ = 1).
///
/// Why stiff: the hands pull up at a grasp pair `x_g` behind the near face, rarely above the
/// centre of mass `x_c` (depth d). Free to rotate, the pair lifts one side first: with the CoM
/// ahead (x_c > x_g) the object tips about its far bottom edge once
/// `2 f (d − x_g) ≥ m g (d − x_c)`, i.e. at `f = m g (d − x_c) / (2 (d − x_g)) < m g / 2` per
/// hand, and the reaction saturates at that tipping force, not at the weight (eq. (21) is then
/// not what the probe tests: issue 12, a 4.7 kg box read "lifted" at 15.1 N per hand). Held
/// stiffly, each hand adds a restoring moment `K_r θ` (K_r the series stiffness of this
/// impedance and the grip), so the object turns only by
/// `θ = (2 f (d − x_g) − m g (d − x_c)) / (2 K_r)` and the floor keeps the rest of the
/// weight: the reaction follows the command until `2 f = m g`, where the floor lets go
/// (eq. (21)). Sideways (CoM `e` off the mid-plane) the same holds for roll. The grip
/// (500 N·m/rad in haul-sim, a property of HRP-2's hand) in series with 2000 gives
/// K_r = 400 N·m/rad: a 4 kg object with its CoM 0.4 m ahead of the grasp leaves the floor
/// tilted 0.02 rad, and the tilt before that is the probe's tip observation.
///
/// Translational damping 400, not 800: held stiffly, an object the pull starts to tip turns
/// only as the hands' torque grows, so the hands must rise `(d − x_g)² / K_r` per newton
/// (0.6-0.8 mm/N), and at 6 N/s that rise costs `D v` of the pull: 3.6 N at D = 800, which
/// held the 0.91 f_z,th cardboard box's reaction under its weight until the command reached
/// f_z,th (measured: "still" with 17.2 N per hand). With the rotation held, the ringing that
/// had asked for 800 (below) is gone; at 400 the lifts near f_z,th are decided 0.16-0.19 s
/// after the floor lets go (`tests/suite/probe_statics_sim.rs`).
pub fn lift_probe_impedance() -> ImpedanceParams {
    let mut p = probe_impedance(400.0);
    let r = AxisImpedance {
        mass: 5.0,
        damping: 200.0,
        stiffness: 2000.0,
    };
    p.axes[3] = r;
    p.axes[4] = r;
    p.axes[5] = r;
    p
}

/// The tilt/slide probe's impedance: as [`probe_impedance`] with D = 40 N·s/m and a
/// translational mass of 4 kg (was 10 kg and D = 60, issue 12).
///
/// Once an object slides, its excess of push over friction `e` drives the hands and the object
/// together: `(m + 2 M) ẍ + 2 D ẋ = e`. With M = 10 the velocity lagged the quasi-static `e / 2D`
/// by `(m + 20) / 120` s, 0.2-0.3 s for the light objects that slide on casters, and those slides
/// were called 0.22-0.40 s after their onset (a 500-box sweep: 30 of 457 verdicts late). M = 4
/// and D = 40 shorten that lag to `(m + 8) / 80` s and halve the excess the slide-rate threshold
/// needs. Measured on three such boxes and the catalog's slides: 0.10-0.19 s after the onset (M = 2
/// did as well, 0.10-0.18 s, but then the cupboard's pivot, which starts from where this probe
/// leaves the object, lost its left hand in cycle 5; at M = 4 all four pivots pass: the pivots'
/// sensitivity to their start is a known gap, README). Against the grasp (k_g = 2e4 N/m,
/// c_g = 300 N·s/m) ζ = (D + c_g) / (2 √(k_g M)) = 340 / 566 = 0.60 (was 0.40).
pub fn push_probe_impedance() -> ImpedanceParams {
    let mut p = probe_impedance(40.0);
    for a in &mut p.axes[..3] {
        a.mass = 4.0;
    }
    p
}

/// The probes' hand impedance: compliant, so that the hands follow the object (eq. 16), with
/// translational damping `damping_n_s_m` (rotation: M, D, K = 5, 50, 5).
///
/// With the controller's default stiffness (K = 400 N/m, 200 N·m/rad) a hand pushing with a
/// force error e settles e / K ahead of its reference: a sliding object is followed only as
/// fast as the push ramps (measured: the drawer crept at 8 mm/s, below the slide-rate
/// threshold), and a tipping object is held back by the rotational stiffness. During a probe
/// the stiffness is nearly zero, so a hand moves at e / D; the small K that remains pulls a
/// hand back to its reference over D / K ≥ 10 s, so that sensor bias cannot walk it away.
/// - Tilt/slide push ([`push_probe_impedance`], D = 40 N·s/m and M = 4 kg now): D = 200 made
///   the verdicts come 0.23-0.33 s after the slide onset, over issue 4's 0.2 s; at D = 100
///   slides on casters, μ 0.03-0.04, still came 0.21-0.28 s after it (issue 12); at 60 with
///   M = 10, 0.17-0.21 s on the test objects, but 0.2-0.4 s on light boxes of the sweep.
/// - Leaving-floor pull, with free rotation (before issue 12; now [`lift_probe_impedance`]):
///   D = 800 N·s/m. The test is on force slopes, and with D = 200 the wrist
///   z-force rang by ±0.6 N (measured on the speaker cabinet), which made the 0.15 s slope ratio
///   drop below 0.3 at 2.5 N into the ramp ("lifted" on a 14 kg object); at 800 it is smooth
///   to ±0.1 N.
/// - Rotation: ζ = (D + c_g) / (2 √(k_g M)) = 50 / (2 √(500 · 5)) = 0.5.
pub fn probe_impedance(damping_n_s_m: f64) -> ImpedanceParams {
    let t = AxisImpedance {
        mass: 10.0,
        damping: damping_n_s_m,
        stiffness: 20.0,
    };
    let r = AxisImpedance {
        mass: 5.0,
        damping: 50.0,
        stiffness: 5.0,
    };
    ImpedanceParams {
        axes: [t, t, t, r, r, r],
        dt_s: 0.001,
    }
}

impl Default for MissionConfig {
    fn default() -> Self {
        MissionConfig {
            force_cap_n: 20.0,
            push_cap_n: 30.0,
            tilt_slide_params: TiltSlideParams::default(),
            tilt_slide: TiltSlideConfig::default(),
            leaving_floor: LeavingFloorConfig::default(),
            // 0.4 rad inward, level: reach measured in `reaching_convention`'s doc.
            hand_convention: reaching_convention(0.4, 0.0),
            lift_probe_impedance: lift_probe_impedance(),
            push_probe_impedance: push_probe_impedance(),
            grip_rot_stiffness_nm_rad: 500.0,
            grip_lin_stiffness_n_m: 2.0e4,
        }
    }
}

/// The context every robot leaf works in. See the module doc.
pub struct MissionContext {
    /// The control loop (requests and state).
    pub controller: Controller,
    /// What the robot knows of the object: shape and grasp candidates, at its believed pose.
    pub object: ObjectModel,
    /// The strategies, in priority order.
    pub strategies: StrategySet,
    /// Robot-derived settings.
    pub config: MissionConfig,
    /// SPO signals, verdicts and notes, for plots, latency and the run summary.
    pub record: MissionRecord,
    /// The hands' measured forces over the last tick (see [`HandForceMean`]).
    pub hand_force_mean: HandForceMean,
}

/// Why a robot-derived threshold could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub struct ThresholdError(pub String);

impl std::fmt::Display for ThresholdError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ThresholdError {}

impl MissionContext {
    /// The grip's rotational deflection, rad, about the world's x, y, z (roll, pitch, yaw for
    /// small angles): the mean of both hands' measured torques about their grasp points over
    /// [`MissionConfig::grip_rot_stiffness_nm_rad`]. A held object turns this much further than
    /// the hands do (issue 12: the probes add it to the hands' own turn).
    pub fn grip_turn_rad(&self) -> Vector3<f64> {
        let w = &self.controller.state().hand_wrench;
        0.5 * (w[0].torque + w[1].torque) / self.config.grip_rot_stiffness_nm_rad
    }

    /// A context for one mission. Fails if the force cap is not positive and finite.
    pub fn new(
        controller: Controller,
        object: ObjectModel,
        strategies: StrategySet,
        config: MissionConfig,
    ) -> Result<MissionContext, ThresholdError> {
        for (what, v) in [
            ("force_cap_n", config.force_cap_n),
            ("push_cap_n", config.push_cap_n),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ThresholdError(format!(
                    "{what} {v} N must be positive and finite"
                )));
            }
        }
        Ok(MissionContext {
            controller,
            object,
            strategies,
            config,
            record: MissionRecord::default(),
            hand_force_mean: HandForceMean::default(),
        })
    }

    /// One control period: runs the controller on `frame`, records the SPO signals, and
    /// returns the command for the robot. The runner calls it between ticks.
    pub fn control_period(&mut self, frame: &SensorFrame) -> Result<JointCommand, ControlError> {
        let cmd = self.controller.update(frame)?;
        let w = &self.controller.state().hand_wrench;
        self.hand_force_mean.push([w[0].force, w[1].force]);
        let grip_pitch_rad = self.grip_turn_rad().y;
        self.record.sample(
            self.controller.state(),
            &self.config.hand_convention,
            grip_pitch_rad,
        );
        Ok(cmd)
    }

    /// The eq. (25) limit on the force the object may exert on hand `side` along the unit
    /// world direction `dir`, at the last measured configuration, capped by
    /// [`MissionConfig::force_cap_n`], N. Gravity torques hold the arm with the waist fixed.
    pub fn hand_force_limit_n(&self, side: Side, dir: Vector3<f64>) -> Result<f64, ThresholdError> {
        Ok(self
            .raw_force_limit_n(side, dir)?
            .min(self.config.force_cap_n))
    }

    /// As [`MissionContext::hand_force_limit_n`], capped by [`MissionConfig::push_cap_n`].
    pub fn push_force_limit_n(&self, side: Side, dir: Vector3<f64>) -> Result<f64, ThresholdError> {
        Ok(self
            .raw_force_limit_n(side, dir)?
            .min(self.config.push_cap_n))
    }

    /// The uncapped eq. (25) limit, N: the controller's, at the last measured configuration.
    fn raw_force_limit_n(&self, side: Side, dir: Vector3<f64>) -> Result<f64, ThresholdError> {
        self.controller
            .hand_force_limit_n(side, &dir)
            .map_err(|e| ThresholdError(format!("eq. (25) force limit, {} hand: {e}", side.name())))
    }

    /// Eq. (20) thresholds for a grasp `grasp_height_m` above the floor.
    pub fn tilt_slide_thresholds(
        &self,
        grasp_height_m: f64,
    ) -> Result<TiltSlideThresholds, ThresholdError> {
        TiltSlideThresholds::new(&self.config.tilt_slide_params, grasp_height_m)
            .map_err(|e| ThresholdError(format!("eq. (20) thresholds: {e}")))
    }

    /// Moves the believed object pose (after an executed motion the robot assumes the object
    /// followed its plan, which the motion-error detector checked).
    pub fn set_object_pose(&mut self, pose: Isometry3<f64>) {
        self.object = self.object.with_pose(pose);
    }
}
