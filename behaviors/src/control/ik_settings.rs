//! Settings, residual report and errors of [`crate::control::whole_body_ik::WholeBodyIk`].

use std::fmt;

use crate::model::ModelError;

/// Frames, locked joints and numerical settings of the solver.
#[derive(Clone, Debug, PartialEq)]
pub struct IkConfig {
    /// Grasp frames, `[left, right]`.
    pub hand_frames: [String; 2],
    /// Sole frames, `[left, right]`.
    pub foot_frames: [String; 2],
    /// The frame kept upright (its z axis on world z).
    pub chest_frame: String,
    /// Weight of the chest-upright rows (per radian).
    pub chest_weight: f64,
    /// How far the chest may lean from upright for a target to count as reached, rad.
    pub max_chest_tilt_rad: f64,
    /// Weight of the posture rows, per radian: the waist and the chest face where the feet face,
    /// and the waist stays upright (0 leaves them to the null space).
    pub posture_weight: f64,
    /// Weight of the waist-upright rows while a walk holds the waist height
    /// ([`crate::control::whole_body_ik::WholeBodyIk::hold_waist_height`]), per radian;
    /// `None`: [`IkConfig::posture_weight`]. At the posture weight the waist pitches ±60 mrad
    /// every step of a walk (the CoM task takes the waist's pitch as its null space); at 1.0
    /// it stays within ±3 mrad and the walk's ZMP margin improves by 2.7 mm (with
    /// `GaitParams::plan_ahead_s` = 1.0, measured with `examples/walk --upright-waist 1`). An
    /// experiment, off by default with it.
    pub walking_waist_weight: Option<f64>,
    /// Joints whose lower position bound is raised while a walk holds the waist height
    /// ([`crate::control::whole_body_ik::WholeBodyIk::hold_waist_height`]): `(joint name,
    /// lower bound rad)`. The bound only stops a joint from moving further below it: one that
    /// is already below when the walk starts stays where it is rather than jumping back.
    pub walking_lower_bounds: Vec<(String, f64)>,
    /// Joints whose speed the IK keeps below the model's rated velocity: `(joint name, speed
    /// rad/s)`. A step that would move one faster is scaled down as a whole, as for the rated
    /// velocities, so the hands' and feet's motions keep their direction.
    pub speed_limits: Vec<(String, f64)>,
    /// Joints the IK never moves (grippers, head).
    pub locked_joints: Vec<String>,
    /// Damping of level 1, in the units of its rows (m, rad).
    pub damping_level1: f64,
    /// Damping of level 2.
    pub damping_level2: f64,
    /// Largest position error one step tries to remove, m (keeps the linearisation valid).
    pub max_step_lin_m: f64,
    /// Largest orientation error one step tries to remove, rad.
    pub max_step_ang_rad: f64,
    /// Position tolerance of convergence, m.
    pub tol_lin_m: f64,
    /// Orientation tolerance of convergence, rad.
    pub tol_ang_rad: f64,
}

impl IkConfig {
    /// Settings for the project's HRP-2 URDF (`robots/hrp2/hrp2.urdf`).
    pub fn hrp2() -> Self {
        IkConfig {
            hand_frames: ["LARM_GRASP".into(), "RARM_GRASP".into()],
            foot_frames: ["LLEG_FT".into(), "RLEG_FT".into()],
            chest_frame: "CHEST_LINK1".into(),
            // The chest leans only where the hands need it (CHEST_JOINT1 and the hips). At
            // weight 0.03 per rad against 1 per m of hand error, a hand 5 cm beyond upright reach
            // is met within 0.2 mm by a lean of about 0.11 rad (from 0.45 m of shoulder over the
            // hips); a target reachable upright keeps the chest upright (residual zero there).
            // Upright and weight 1 (before), every pivot of a 0.25 m wide object ran out of reach
            // after 2-4 cycles, 0.03-0.07 m. 0.25 rad bounds the lean (HRP-2's chest pitch range
            // is larger, FACTS.md), so a reach that needs more is refused.
            chest_weight: 0.03,
            max_chest_tilt_rad: 0.25,
            // Without them the waist drifted in the null space of the hands: during the speaker
            // cabinet's pivot it turned -0.2 rad, then -0.52 rad (measured, chest weight 1 or
            // 0.03 alike), and while the bookshelf's robot stepped its waist pitched from 0.05
            // to 0.52 rad (the fall rule's 30 degrees). At 0.01 a hand that needs 0.5 rad of
            // waist turn to reach still gets within a fraction of a millimetre, and the
            // posture returns in some 25 steps (gain 0.01^2 / (0.01^2 + l2^2) = 0.04 per step)
            // where the hands do not need it.
            posture_weight: 0.01,
            walking_waist_weight: None,
            // The knees keep 0.3 rad of flexion while walking. Outside walks the IK sets the
            // waist's height from the hands' (it has no height row there), so for a high grasp
            // (1.0 m on the bookshelf and the cupboard) the knees end up straight, at their
            // -0.035 rad stop, after the re-grasp and the first pivot cycles. A straight knee
            // cannot extend a leg further: measured on the bookshelf pivoted to a goal 0.6 m
            // ahead, the 20th stance walk began with the stance knee at about 0.28 rad; as the
            // swing foot rose it straightened to the stop in 0.1 s, the waist went 58 mm back
            // and 33 mm up, the hands were yanked and the right grasp slipped (over 150 N).
            // At 0.2 or 0.3 rad the whole catalog is carried to its goals, and missions whose
            // knees stay bent (lift, push, the low pivots) are unchanged bit for bit.
            walking_lower_bounds: vec![("LLEG_JOINT3".into(), 0.3), ("RLEG_JOINT3".into(), 0.3)],
            // The joints that turn the whole upper body about the vertical (both hip yaws turn
            // the waist over the feet, the chest yaw turns the shoulders over the waist) move at
            // most 1 rad/s (rated: 3.54 and 4.4 rad/s). Where a hand target sits at an arm's limit
            // (a pivot's far corner at the reach limit), the arm joint that hits its stop hands
            // the hand's error to these joints, and the full-step solve turned them at their
            // rated speed: measured on the cupboard's pivot, the shoulder roll (RARM_JOINT1) at
            // its 0.17 rad stop, the hip yaws went 0 to -0.4 rad in 0.12 s (3.5 rad/s) with the
            // chest yaw counter-turning, and the left wrist read 94 N before its grasp slipped
            // (over 150 N). The lift, push and walking missions never turn them faster than
            // 0.9 rad/s (walk.yaml's 90 degree turn: 0.88 rad/s), so they are unchanged.
            speed_limits: ["LLEG_JOINT0", "RLEG_JOINT0", "CHEST_JOINT0"]
                .map(|j| (j.to_string(), 1.0))
                .to_vec(),
            locked_joints: ["LARM_JOINT6", "RARM_JOINT6", "HEAD_JOINT0", "HEAD_JOINT1"]
                .map(String::from)
                .to_vec(),
            // Level 1 Jacobian singular values are ~0.1-1 (m per rad) away from a straight
            // knee; 1e-3 changes a regular step by < (1e-3/0.1)^2 = 1e-4 relative.
            damping_level1: 1e-3,
            // Level 2 damping bounds the step near arm singularities to |e| / (2 l2) and keeps
            // Gauss-Newton from overshooting where the residual cannot vanish. Measured: with
            // 1e-2 a hand target just beyond the shoulder-roll limit makes the upper body
            // chatter in yaw (period-2, 0.027 rad per step); 5e-2 removes it. On regular steps
            // (singular values >= 0.3) it shortens the step by (0.05 / 0.3)^2 < 3%, and it never
            // moves the fixed point of a reachable target (there e = 0, so dx = 0).
            damping_level2: 5e-2,
            max_step_lin_m: 0.02,
            max_step_ang_rad: 0.1,
            tol_lin_m: 1e-3,
            tol_ang_rad: 1e-2,
        }
    }
}

/// Residuals of the targets at the current solution.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct IkReport {
    /// Foot position and orientation errors, (m, rad), `[left, right]`.
    pub feet: [(f64, f64); 2],
    /// Hand position and orientation errors, (m, rad), `[left, right]`; `None` without target.
    pub hands: [Option<(f64, f64)>; 2],
    /// Horizontal CoM error, m.
    pub com_m: f64,
    /// Chest tilt from upright, rad.
    pub chest_tilt_rad: f64,
    /// Joints clamped on a position limit in the last step.
    pub clamped_joints: usize,
    /// Factor the last step was divided by to respect velocity limits (1 = not limited).
    pub velocity_scale: f64,
    /// Norm of the last step `dx`.
    pub step_norm: f64,
    /// Steps taken (1 for [`WholeBodyIk::step`]).
    pub iterations: usize,
}

impl IkReport {
    /// Sum of every residual, m + rad (a scalar measure of progress).
    pub fn total(&self) -> f64 {
        self.feet.iter().map(|f| f.0 + f.1).sum::<f64>()
            + self.hands.iter().flatten().map(|h| h.0 + h.1).sum::<f64>()
            + self.com_m
            + self.chest_tilt_rad
    }

    /// Whether every residual is within the given tolerances, the chest's tilt within
    /// `max_chest_tilt_rad`.
    pub fn within(&self, tol_lin_m: f64, tol_ang_rad: f64, max_chest_tilt_rad: f64) -> bool {
        let pose_ok = |(l, a): (f64, f64)| l <= tol_lin_m && a <= tol_ang_rad;
        self.feet.iter().all(|&f| pose_ok(f))
            && self.hands.iter().flatten().all(|&h| pose_ok(h))
            && self.com_m <= tol_lin_m
            && self.chest_tilt_rad <= max_chest_tilt_rad
    }
}

/// Why the IK could not do what it was asked.
#[derive(Clone, Debug, PartialEq)]
pub enum IkError {
    /// The model rejected an input (a frame name, the length of `q`, a NaN).
    Model(ModelError),
    /// A target or setting is not usable (non-finite, negative weight, non-positive dt).
    BadInput {
        /// Which input, and what is wrong with it.
        what: String,
    },
    /// The solver stalled or ran out of iterations with residuals above tolerance: the targets
    /// are out of reach (or conflict with balance or the joint limits).
    Unreachable {
        /// The residuals where it stopped (boxed: keeps `Result<_, IkError>` small).
        report: Box<IkReport>,
    },
}

impl fmt::Display for IkError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IkError::Model(e) => write!(f, "whole-body IK: {e}"),
            IkError::BadInput { what } => write!(f, "whole-body IK: bad input: {what}"),
            IkError::Unreachable { report } => {
                write!(f, "whole-body IK: the targets are out of reach: {report}")
            }
        }
    }
}

impl std::error::Error for IkError {}

/// `12.3 mm and 1.2 deg`: a (position m, orientation rad) residual in words.
fn residual(f: &mut fmt::Formatter<'_>, (lin_m, ang_rad): (f64, f64)) -> fmt::Result {
    write!(
        f,
        "{:.1} mm and {:.1} deg",
        1000.0 * lin_m,
        ang_rad.to_degrees()
    )
}

/// The residuals as a sentence: each hand's and foot's distance from its target, the CoM's,
/// the chest's tilt, the joints on a limit and the velocity scaling.
impl fmt::Display for IkReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut first = true;
        for (side, h) in ["left", "right"].iter().zip(self.hands) {
            if let Some(h) = h {
                f.write_str(if first { "" } else { ", " })?;
                write!(f, "the {side} hand is ")?;
                residual(f, h)?;
                f.write_str(" from its target")?;
                first = false;
            }
        }
        f.write_str(if first { "" } else { "; " })?;
        f.write_str("the feet are ")?;
        residual(f, self.feet[0])?;
        f.write_str(" (left) and ")?;
        residual(f, self.feet[1])?;
        write!(
            f,
            " (right) off, the centre of mass {:.1} mm; the chest tilts {:.1} deg",
            1000.0 * self.com_m,
            self.chest_tilt_rad.to_degrees()
        )?;
        if self.clamped_joints > 0 {
            write!(f, "; {} joint(s) at a limit", self.clamped_joints)?;
        }
        if self.velocity_scale > 1.0 {
            write!(
                f,
                "; the last step was slowed {:.1}x by the joints' speed limits",
                self.velocity_scale
            )?;
        }
        Ok(())
    }
}

impl From<ModelError> for IkError {
    fn from(e: ModelError) -> Self {
        IkError::Model(e)
    }
}
