//! The control loop: every service, every control period, from one [`crate::robot_io::SensorFrame`] to one
//! [`crate::robot_io::JointCommand`] (issue 3, service 9; paper Fig. 13).
//!
//! One period, in order:
//! 1. base pose from the IMU and the encoders, feet assumed flat where they stand
//!    ([`BaseEstimator`]); measured hand poses, hand wrenches (world frame, at the grasp frames)
//!    (the wrist sensors' offsets removed, [`WristTare`]) and the measured ZMP;
//! 2. the target-force estimator, eq. (29), where it is running;
//! 3. each hand's reference `ξ_ref(t)` and, where impedance is on, eq. (27) on the force error;
//! 4. ZMP modification, eq. (28): the ZMP reference for preview control that keeps the full ZMP
//!    at the support centre under the target hand wrenches;
//! 5. preview control of the CoM (cart-table model) on that reference;
//! 6. one whole-body IK step: hands, feet fixed, CoM, and (softly, where the hands allow) the
//!    chest upright and the waist upright and facing the feet; its joint angles are the
//!    command.
//!
//! Leaves talk to it only through requests ([`Controller::move_hand`],
//! [`Controller::set_target_force`], ...) and read [`ControllerState`]. Nothing here knows an
//! object's mass, centre of mass or friction.

use std::sync::Arc;

use nalgebra::{Isometry3, Vector2, Vector3};

use crate::control::force_estimator::{ForceEstimator, ForceEstimatorParams};
use crate::control::gait::{
    FeetOnEstimate, GaitParams, Stabilizer, StabilizerParams, WalkPlan, ZmpFeedback,
    ZmpFeedbackParams,
};
use crate::control::impedance::{HandImpedance, ImpedanceParams};
use crate::control::motion_error::{MotionErrorDetector, MotionErrorParams, MotionEvent};
use crate::control::pose_reference::PoseReference;
use crate::control::preview_control::{PreviewController, PreviewParams};
use crate::control::whole_body_ik::{IkConfig, WholeBodyIk};
use crate::control::wrist_tare::WristTare;
use crate::control::zmp_modification::ZmpModifier;
use crate::model::{BaseEstimator, FrameId, RobotModel};
use crate::robot_io::{ForceSensor, GRASP_FRAMES, GripRequest, Side, Wrench};

pub use error::ControlError;
use force_ramp::ForceRamp;
pub use force_ramp::RampProfile;

/// IK step used to decide whether a requested pose is reachable, s.
const REACH_CHECK_DT_S: f64 = 0.02;

/// Time constant of the torque low-pass of the grip compensation, s: 50 control periods, well
/// above the grip's rotational ringing (a few ms) and well below a strategy step (0.5-4 s).
pub const GRIP_COMPENSATION_TAU_S: f64 = 0.05;

/// Largest grip-compensation turn, rad (a 20 kg cupboard tipped on its edge deflects two
/// 500 N·m/rad grips by 0.033 rad; three times that).
pub const GRIP_COMPENSATION_MAX_RAD: f64 = 0.1;
/// IK iterations of that decision.
const REACH_CHECK_ITERATIONS: usize = 1000;

/// Hand residual, m and rad, at which a goal the IK stalls short of still counts as reached.
/// Near the edge of the arms' workspace the damped solver can stall a millimetre or two short
/// of its 1 mm convergence tolerance with no joint at a limit (measured: 1.3 mm, 2 mrad at the
/// PC case's first pivot step, refused). A hand 3 mm off its goal is within a third of the
/// gripper's 1 cm capture and below the servos' own 5 mm tracking error (see `reach`), so such a
/// goal is executable; the online IK keeps tracking it from there.
const REACH_CHECK_TOLERANCE: (f64, f64) = (0.003, 0.02);

/// Settings of the whole loop. `Default` gives hrpsys-base-like values at a 1 ms period.
#[derive(Clone, Debug)]
pub struct ControllerConfig {
    /// Control period, s.
    pub dt_s: f64,
    /// Hand impedance, eq. (27) (its `dt_s` is overwritten with the loop's).
    pub impedance: ImpedanceParams,
    /// Target-force estimator, eq. (29).
    pub estimator: ForceEstimatorParams,
    /// Preview control (its `dt_s` is overwritten with the loop's).
    pub preview: PreviewParams,
    /// Whether eq. (28) shifts the CoM under hand forces. Off only to show why it matters.
    pub zmp_modification: bool,
    /// Whole-body IK frames and settings.
    pub ik: IkConfig,
    /// Motion-error and hand-separation thresholds.
    pub motion_error: MotionErrorParams,
    /// Horizontal offset of the ZMP reference from the midpoint of the soles, m.
    pub zmp_offset_m: Vector2<f64>,
    /// How long after a [`Controller::set_target_force`] request its ramp starts, s
    /// (`0 <= lead <= preview.window_s`). Preview control must see a planned force, and so the
    /// CoM shift of eq. (28), before it begins. Its preview gains decay fast: with the default
    /// Q, R and `z_c`, 97.2% of their summed magnitude over the 1.6 s window lies in the first
    /// 1.0 s (88% in the first 0.6 s; computed from the DARE solution). A 1.0 s lead therefore
    /// loses almost nothing against waiting the whole window, and saves 0.6 s on every force
    /// change (a pivot mission makes about seven).
    pub force_ramp_lead_s: f64,
    /// Timing, shape and stride limits of the gait (issue 13).
    pub gait: GaitParams,
    /// The foot damping stabilizer, active while walking.
    pub stabilizer: StabilizerParams,
    /// ZMP feedback on the CoM command (the CoM–ZMP regulator), active while walking.
    pub zmp_feedback: ZmpFeedbackParams,
    /// The IK's feet where the base estimate puts them, not where the walk plan put them
    /// (`gait::feet_on_estimate`): a supporting foot's target is its anchor, whose yaw follows
    /// the IMU and the encoders, and each swing lands on the plan's footstep from where the
    /// foot really lifted off. Off by default; a strategy's `feet:` sets it while it runs
    /// (lift and push on, pivot off: README, Walking, "The feet on the estimate").
    pub feet_on_estimate: bool,
}

impl Default for ControllerConfig {
    fn default() -> Self {
        ControllerConfig {
            dt_s: 0.001,
            impedance: ImpedanceParams::default(),
            estimator: ForceEstimatorParams::default(),
            preview: PreviewParams::default(),
            zmp_modification: true,
            ik: IkConfig::hrp2(),
            motion_error: MotionErrorParams::default(),
            zmp_offset_m: Vector2::zeros(),
            force_ramp_lead_s: 1.0,
            gait: GaitParams::default(),
            stabilizer: StabilizerParams::default(),
            zmp_feedback: ZmpFeedbackParams::default(),
            feet_on_estimate: false,
        }
    }
}

/// What the leaves can read after each period. Vectors are in the world frame; wrenches follow
/// [`crate::robot_io`]'s sign (the object's wrench on the hand), torques about the grasp frame.
#[derive(Clone, Debug, Default)]
pub struct ControllerState {
    /// Sim time of the last update, s.
    pub time_s: f64,
    /// Estimated base (waist) pose.
    pub base: Isometry3<f64>,
    /// Measured grasp-frame poses, `[left, right]`.
    pub hand_pose: [Isometry3<f64>; 2],
    /// Commanded grasp-frame poses after impedance, `[left, right]`.
    pub hand_command: [Isometry3<f64>; 2],
    /// Measured hand wrenches, `[left, right]`.
    pub hand_wrench: [Wrench; 2],
    /// Target hand wrenches `f_trg`, `[left, right]`.
    pub target_wrench: [Wrench; 2],
    /// Measured ZMP from the sole sensors, m (`None` when the feet carry no load).
    pub zmp_m: Option<Vector2<f64>>,
    /// The ZMP reference (support centre), m.
    pub zmp_ref_m: Vector2<f64>,
    /// The CoM target from preview control, m.
    pub com_target_m: Vector2<f64>,
    /// Estimated CoM (model, measured configuration), m.
    pub com_m: Vector3<f64>,
    /// Gripper holding flags, `[left, right]`.
    pub holding: [bool; 2],
    /// Largest hand error of the last IK step, (m, rad).
    pub ik_hand_error: (f64, f64),
    /// Motion and separation events since the start, in order.
    pub events: Vec<MotionEvent>,
    /// Sole-frame targets of the feet given to the IK (after the stabilizer), `[left, right]`.
    pub feet_target: [Isometry3<f64>; 2],
    /// Which feet support the robot (plan and sole load), `[left, right]`.
    pub support: [bool; 2],
    /// Footsteps landed since the start.
    pub steps: usize,
    /// Whether a walk is under way.
    pub walking: bool,
}

/// Everything that exists once the first frame has been read.
struct Running {
    /// Also holds the kinematics of the measured configuration relative to the base: world
    /// frames are the estimate composed with them (one forward kinematics per period).
    base_estimator: BaseEstimator,
    /// Joint angles of the last sensor frame, rad (for the eq. (25) limit, computed on demand).
    q_rad: Vec<f64>,
    ik: WholeBodyIk,
    preview: PreviewController,
    feet: [Isometry3<f64>; 2],
    zmp_ref_m: Vector2<f64>,
}

/// The control loop. Build it once from the robot model, then call [`Controller::update`] every
/// period with the latest sensor frame.
pub struct Controller {
    config: ControllerConfig,
    model: Arc<RobotModel>,
    zmp: ZmpModifier,
    frames: Frames,
    running: Option<Running>,
    hands: [PoseReference; 2],
    impedance: [Option<HandImpedance>; 2],
    /// Grip compliance compensation per hand: the grip's rotational stiffness, N·m/rad, and the
    /// low-passed torque the object exerts on the hand, world, N·m (see
    /// [`Controller::set_grip_compensation`]).
    grip_compensation: [Option<(f64, Vector3<f64>)>; 2],
    estimator: [Option<(ForceEstimator, Vector3<f64>)>; 2],
    detector: Option<(MotionErrorDetector, PoseReference)>,
    grip: [GripRequest; 2],
    force_ramp: [Option<ForceRamp>; 2],
    state: ControllerState,
    zmp_window: Vec<Vector2<f64>>,
    /// The walk under way, if any.
    walk: Option<WalkPlan>,
    /// While a walk carries the hands: the feet's middle frame at its start (hand references
    /// move with the middle frame, see `walking.rs`).
    carry_from: Option<Isometry3<f64>>,
    stabilizer: Stabilizer,
    zmp_feedback: ZmpFeedback,
    /// The IK's feet on the base estimate (`gait::feet_on_estimate`).
    feet_on_estimate: FeetOnEstimate,
    /// The wrist sensors' offset calibration, over the run's first 0.2 s.
    wrist_tare: WristTare,
    /// Footsteps of the walks already over.
    steps_before_walk: usize,
    /// What carried walks have moved the hands' references by so far, world.
    carried: Isometry3<f64>,
}

/// Frame ids resolved once.
struct Frames {
    grasp: [FrameId; 2],
    wrist_ft: [FrameId; 2],
    sole_ft: [FrameId; 2],
}

impl Controller {
    /// A controller for `model` with `config`.
    pub fn new(model: Arc<RobotModel>, mut config: ControllerConfig) -> Result<Self, ControlError> {
        if !(config.dt_s > 0.0 && config.dt_s <= 0.01) {
            return Err(ControlError::BadConfig(format!(
                "control period {} s: expected 0 < dt <= 0.01",
                config.dt_s
            )));
        }
        config.impedance.dt_s = config.dt_s;
        config.preview.dt_s = config.dt_s;
        if !(config.force_ramp_lead_s >= 0.0 && config.force_ramp_lead_s <= config.preview.window_s)
        {
            return Err(ControlError::BadConfig(format!(
                "force_ramp_lead_s {} s: expected 0 <= lead <= the preview window ({} s)",
                config.force_ramp_lead_s, config.preview.window_s
            )));
        }
        let id = |name: &str| model.frame_id(name).map_err(ControlError::Model);
        let frames = Frames {
            grasp: [id(GRASP_FRAMES[0])?, id(GRASP_FRAMES[1])?],
            wrist_ft: [
                id(ForceSensor::Wrist(Side::Left).frame())?,
                id(ForceSensor::Wrist(Side::Right).frame())?,
            ],
            sole_ft: [
                id(ForceSensor::Ankle(Side::Left).frame())?,
                id(ForceSensor::Ankle(Side::Right).frame())?,
            ],
        };
        config.gait.validate().map_err(ControlError::BadConfig)?;
        let stabilizer = Stabilizer::new(config.stabilizer);
        let zmp_feedback = ZmpFeedback::new(config.zmp_feedback);
        let feet_on_estimate = FeetOnEstimate::new(config.feet_on_estimate);
        let zmp = ZmpModifier::new(model.total_mass_kg())
            .map_err(|e| ControlError::BadConfig(format!("{e}")))?;
        Ok(Controller {
            config,
            zmp,
            frames,
            running: None,
            hands: [PoseReference::Free, PoseReference::Free],
            impedance: [None, None],
            grip_compensation: [None, None],
            estimator: [None, None],
            detector: None,
            grip: [GripRequest::Keep; 2],
            force_ramp: [None, None],
            state: ControllerState::default(),
            zmp_window: Vec::new(),
            walk: None,
            carry_from: None,
            stabilizer,
            zmp_feedback,
            feet_on_estimate,
            wrist_tare: WristTare::new(),
            steps_before_walk: 0,
            carried: Isometry3::identity(),
            model,
        })
    }

    /// The robot model in use.
    pub fn model(&self) -> &Arc<RobotModel> {
        &self.model
    }

    /// The settings in use.
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The state after the last period.
    pub fn state(&self) -> &ControllerState {
        &self.state
    }

    /// Turns eq. (28)'s ZMP modification on or off.
    pub fn set_zmp_modification(&mut self, on: bool) {
        self.config.zmp_modification = on;
    }

    /// Moves a hand's reference to `pose` (world) in `duration_s` with a minimum-jerk profile,
    /// starting from its current command. Refused if the IK cannot reach `pose` with the other
    /// hand where its own reference ends.
    pub fn move_hand(
        &mut self,
        side: Side,
        pose: Isometry3<f64>,
        duration_s: f64,
    ) -> Result<(), ControlError> {
        let mut goals = [None, None];
        goals[side.index()] = Some(pose);
        self.move_hands(goals, duration_s)
    }

    /// Moves both hands at once (`[left, right]`; `None` keeps that hand's reference). The goals
    /// are checked together, since one hand's reach can depend on where the torso goes for the
    /// other.
    pub fn move_hands(
        &mut self,
        goals: [Option<Isometry3<f64>>; 2],
        duration_s: f64,
    ) -> Result<(), ControlError> {
        if !(duration_s > 0.0 && duration_s.is_finite()) {
            return Err(ControlError::BadRequest(format!(
                "move duration {duration_s} s"
            )));
        }
        self.check_reach(goals)?;
        for (i, goal) in goals.into_iter().enumerate() {
            if let Some(to) = goal {
                self.hands[i] = PoseReference::Move {
                    from: self.uncarried(self.state.hand_command[i]),
                    to: self.uncarried(to),
                    start_s: self.state.time_s,
                    duration_s,
                };
            }
        }
        Ok(())
    }

    /// Makes a hand follow sampled poses `(sim time s, pose)`. Every sample must be reachable.
    pub fn follow_hand_trajectory(
        &mut self,
        side: Side,
        samples: Vec<(f64, Isometry3<f64>)>,
    ) -> Result<(), ControlError> {
        if samples
            .windows(2)
            .any(|w| w[1].0.partial_cmp(&w[0].0) != Some(std::cmp::Ordering::Greater))
        {
            return Err(ControlError::BadRequest(
                "trajectory times must increase".into(),
            ));
        }
        for (_, p) in &samples {
            let mut goals = [None, None];
            goals[side.index()] = Some(*p);
            self.check_reach(goals)?;
        }
        let uncarry = self.carry_transform(self.state.time_s).map(|c| c.inverse());
        let samples = match uncarry {
            Some(u) => PoseReference::Samples(samples).transformed(&u),
            None => PoseReference::Samples(samples),
        };
        self.hands[side.index()] = samples;
        Ok(())
    }

    /// Has both hands follow sampled trajectories that share their sample times (a grasped
    /// object moved by both hands). Each sample time is checked for reach with both hands at
    /// their samples together: a motion that moves the hands in opposite directions (pivoting
    /// about a corner) is reachable only as a whole, not one hand at a time against the other
    /// hand's present pose.
    pub fn follow_hand_trajectories(
        &mut self,
        samples: [Vec<(f64, Isometry3<f64>)>; 2],
    ) -> Result<(), ControlError> {
        let [left, right] = &samples;
        if left.len() != right.len() || left.iter().zip(right).any(|(l, r)| l.0 != r.0) {
            return Err(ControlError::BadRequest(
                "both hands' trajectories must share their sample times".into(),
            ));
        }
        if left
            .windows(2)
            .any(|w| w[1].0.partial_cmp(&w[0].0) != Some(std::cmp::Ordering::Greater))
        {
            return Err(ControlError::BadRequest(
                "trajectory times must increase".into(),
            ));
        }
        for (l, r) in left.iter().zip(right) {
            self.check_reach([Some(l.1), Some(r.1)])?;
        }
        let [left, right] = samples;
        let uncarry = self.carry_transform(self.state.time_s).map(|c| c.inverse());
        for (i, s) in [left, right].into_iter().enumerate() {
            self.hands[i] = match uncarry {
                Some(u) => PoseReference::Samples(s).transformed(&u),
                None => PoseReference::Samples(s),
            };
        }
        Ok(())
    }

    /// Lets a hand go free (no IK target; it rides along with the body).
    pub fn free_hand(&mut self, side: Side) {
        self.hands[side.index()] = PoseReference::Free;
    }

    /// Whether a hand's reference has reached its end (true for held or free hands).
    pub fn hand_settled(&self, side: Side) -> bool {
        self.hands[side.index()]
            .end_s()
            .is_none_or(|end| self.state.time_s >= end)
    }

    /// Starts or stops eq. (27) on a hand. Starting resets its offset to zero.
    pub fn set_impedance(&mut self, side: Side, on: bool) -> Result<(), ControlError> {
        self.impedance[side.index()] = if on {
            Some(
                HandImpedance::new(self.config.impedance)
                    .map_err(|e| ControlError::BadConfig(format!("{e}")))?,
            )
        } else {
            None
        };
        Ok(())
    }

    /// Compensates a hand's grip compliance: with `Some(k)` (the grip's rotational stiffness,
    /// N·m/rad, a property of the robot's hand), the hand's commanded orientation is turned by
    /// `−τ / k`, τ the torque the held object exerts on the hand (low-passed over
    /// [`GRIP_COMPENSATION_TAU_S`], the turn capped at [`GRIP_COMPENSATION_MAX_RAD`]). `None`
    /// stops it.
    ///
    /// Why: the two grasp points lie on one line, so a held object's moment about that line is
    /// carried by the grips' rotational compliance, and the object turns by τ / k relative to
    /// the hands. Turning the hands back by that much puts the object, not the hands, on the
    /// planned orientation (measured on Table III's 7° tilt of the cardboard box: 7.19° with
    /// it and stiff rotation, 8.73° without). It cannot help beyond the wrists' torque limits.
    pub fn set_grip_compensation(&mut self, side: Side, stiffness_nm_rad: Option<f64>) {
        self.grip_compensation[side.index()] = stiffness_nm_rad
            .filter(|k| k.is_finite() && *k > 0.0)
            .map(|k| (k, self.state.hand_wrench[side.index()].torque));
    }

    /// Starts eq. (27) on a hand with its own gains (e.g. a probe's compliant ones), from a
    /// zero offset; the period is the loop's. [`Controller::set_impedance`] restarts it with
    /// the configured gains.
    pub fn set_impedance_gains(
        &mut self,
        side: Side,
        mut params: ImpedanceParams,
    ) -> Result<(), ControlError> {
        params.dt_s = self.config.dt_s;
        self.impedance[side.index()] =
            Some(HandImpedance::new(params).map_err(|e| ControlError::BadConfig(format!("{e}")))?);
        Ok(())
    }

    /// Starts eq. (29) on a hand along the operational direction `direction` (world), from the
    /// hand's current target force; `None` stops it (the target stays where it got to).
    pub fn set_estimator(
        &mut self,
        side: Side,
        direction: Option<Vector3<f64>>,
    ) -> Result<(), ControlError> {
        let i = side.index();
        self.estimator[i] = match direction {
            None => None,
            Some(r) => {
                let est =
                    ForceEstimator::new(self.config.estimator, self.state.target_wrench[i].force)
                        .map_err(|e| ControlError::BadConfig(format!("{e}")))?;
                Some((est, r))
            }
        };
        Ok(())
    }

    /// Stands the IK's feet on the base estimate (`on`) or on the walk plan
    /// ([`ControllerConfig::feet_on_estimate`], `gait::feet_on_estimate`); switched off, the
    /// offsets fade back to the plan at the rate limits. A strategy's `feet:` sets it.
    pub fn set_feet_on_estimate(&mut self, on: bool) {
        self.feet_on_estimate.on = on;
        if let Some(run) = self.running.as_mut() {
            run.base_estimator.set_follow_yaw(on);
        }
    }

    /// Whether the IK's feet stand on the base estimate.
    pub fn feet_on_estimate(&self) -> bool {
        self.feet_on_estimate.on
    }

    /// Asks a gripper to close (grasp) or open (release) in the next command.
    pub fn grip(&mut self, side: Side, request: GripRequest) {
        self.grip[side.index()] = request;
    }

    /// Starts the motion-error detector: the object is expected to follow `target` (a reference
    /// whose poses are the object's displacement since now, applied to the hands' start poses).
    pub fn watch_motion(&mut self, target: PoseReference) -> Result<(), ControlError> {
        let det = MotionErrorDetector::new(
            self.config.motion_error,
            self.state.time_s,
            &self.state.hand_pose,
            self.state.holding,
        )
        .map_err(|e| ControlError::BadConfig(format!("{e}")))?;
        self.detector = Some((det, target));
        Ok(())
    }

    /// Stops the motion-error detector.
    pub fn stop_watching(&mut self) {
        self.detector = None;
    }
}

mod error;
mod force_ramp;
mod forces;
mod holds;
mod reach;
mod update;
mod walking;
