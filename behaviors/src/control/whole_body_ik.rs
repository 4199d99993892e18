//! Whole-body inverse kinematics with balance: the paper's full-body IK (Sec. IV-A (ii), and
//! the posture modification of Sec. IV-B 2, Fig. 13 right), which keeps balance by resolved
//! momentum control (Kajita et al. 2003, ref. \[16\]): the CoM, i.e. the linear momentum
//! `P = M dc/dt`, is a task of the same velocity-level solve as the hands and feet.
//!
//! # Method: two-level task-priority damped least squares, with limit clamping
//!
//! One call of [`WholeBodyIk::step`] is one resolved-rate step `dx` (length `6 + n`, the
//! generalised velocity of [`crate::model::kinematic_state`] times one second) from the current
//! solution `theta_all = (base pose, q)` toward the targets:
//!
//! * level 1 (balance and contacts, exact): both feet 6-D and the CoM horizontal position,
//!   `J1 dx = e1` solved by damped least squares, `dx1 = J1^T (J1 J1^T + l1^2 I)^-1 e1`;
//! * level 2 (manipulation, weighted, in the null space of level 1): the hands 6-D (each
//!   optional, with weights), the chest upright (its z axis on world z, 2 rows, weight 0.03:
//!   it leans where a hand needs it, up to [`IkConfig::max_chest_tilt_rad`]) and the posture
//!   (the waist upright, the waist and the chest facing where the feet face, 4 rows, weight
//!   0.01: without them the waist drifted in the hands' null space),
//!   `dx = dx1 + B^T (B B^T + l2^2 I)^-1 (W e2 - W J2 dx1)`, `B = W J2 P1`,
//!   `P1 = I - J1^T (J1 J1^T + l1^2 I)^-1 J1`;
//! * position limits: a joint whose step would cross a limit is clamped exactly onto it, its
//!   column is removed from both levels and the step is solved again with the rest (repeated
//!   until no free joint crosses a limit); while walking, the knees' lower limits are raised
//!   to keep them bent ([`IkConfig::walking_lower_bounds`]);
//! * velocity limits: the whole step is scaled by one factor so that every `|dq_i| <=
//!   v_max,i dt` (`v_max,i`: the rated velocity, or [`IkConfig::speed_limits`]). Uniform
//!   scaling keeps the step's direction (so the feet stay on their constraint) and stays inside
//!   the position box, which contains `dq = 0`.
//!
//! Why damped least squares rather than a QP (clarabel): the only inequalities are box bounds on
//! `dq`, which clamping plus re-solving never crosses (though its step is not always the QP's
//! optimum on the remaining joints), and the step must fit a 1-2 ms control period. Measured on the 30-DoF HRP-2 (benches/kinematics.rs, same step, same tasks and
//! weights, on a shared 2-core machine under load 6-10): this solver 32 us per step (about
//! 21 us of CPU time), clarabel on the equivalent QP (level 1 as equalities, the joint box as
//! inequalities, 36 variables) 0.62 ms, 19 times slower and a third of a 2 ms period by itself.
//!
//! Targets that cannot be reached are not clipped silently: every step returns an [`IkReport`]
//! with the residuals, [`WholeBodyIk::solve_to_convergence`] returns
//! [`IkError::Unreachable`] with the final residuals when it stalls above tolerance, and
//! [`WholeBodyIk::preview`] runs that check on a copy.

use std::sync::Arc;

use nalgebra::{
    Cholesky, DMatrix, DVector, Isometry3, Matrix6xX, Translation3, UnitQuaternion, Vector2,
    Vector3,
};

pub use crate::control::ik_settings::{IkConfig, IkError, IkReport};
use crate::model::{FrameId, KinematicState, RobotModel};

mod walking_posture;

/// Rows of level 1: two feet (6 each) and the CoM (x, y).
const L1_ROWS: usize = 14;
/// Rows of level 2: hands (6 each), chest tilt (2), waist and chest yaw (1 each), waist tilt
/// (2); plus the waist height while [`WholeBodyIk::hold_waist_height`] holds one (buffers resized
/// then, so that without it the solve is the 18-row one, bit for bit).
const L2_ROWS: usize = 18;

/// A 6-D target for one hand's grasp frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HandTarget {
    /// Target pose of the grasp frame in world.
    pub pose: Isometry3<f64>,
    /// Weight of the position error (per metre).
    pub weight_lin: f64,
    /// Weight of the orientation error (per radian).
    pub weight_ang: f64,
}

impl HandTarget {
    /// A target with the default weights: 1 per metre, 0.5 per radian (a 1 cm error weighs as
    /// much as a 0.02 rad error).
    pub fn new(pose: Isometry3<f64>) -> Self {
        HandTarget {
            pose,
            weight_lin: 1.0,
            weight_ang: 0.5,
        }
    }
}

/// Everything the IK is asked to achieve in one step. Sides are `[left, right]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkTargets {
    /// Hand grasp-frame targets; `None` leaves a hand free (it is then carried along).
    pub hands: [Option<HandTarget>; 2],
    /// Sole-frame poses of the feet in world (fixed, or one sample of a foot trajectory).
    pub feet: [Isometry3<f64>; 2],
    /// Horizontal CoM target (x, y) in world, m.
    pub com_xy_m: Vector2<f64>,
}

/// Position and orientation error `[p_t - p; log(R_t R^T)]` (world), as a 6-vector.
fn pose_error(target: &Isometry3<f64>, current: &Isometry3<f64>) -> [f64; 6] {
    let d = target.translation.vector - current.translation.vector;
    let w = (target.rotation * current.rotation.inverse()).scaled_axis();
    [d.x, d.y, d.z, w.x, w.y, w.z]
}

fn clamp_norm(v: &mut [f64], max: f64) {
    let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    if n > max {
        v.iter_mut().for_each(|x| *x *= max / n);
    }
}

fn finite_pose(p: &Isometry3<f64>) -> bool {
    p.translation.vector.iter().all(|v| v.is_finite())
        && p.rotation.coords.iter().all(|v| v.is_finite())
}

/// The whole-body IK solver; holds the current solution `theta_all`.
#[derive(Clone, Debug)]
pub struct WholeBodyIk {
    config: IkConfig,
    state: KinematicState,
    hands: [FrameId; 2],
    feet: [FrameId; 2],
    chest: FrameId,
    /// The floating base's frame (the waist).
    model_root: FrameId,
    locked: Vec<bool>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Speed bound per joint, rad/s: rated, or lower from [`IkConfig::speed_limits`].
    velocity: Vec<f64>,
    base: Isometry3<f64>,
    q: DVector<f64>,
    // Work buffers, sized once.
    jac: Matrix6xX<f64>,
    j1: DMatrix<f64>,
    e1: DVector<f64>,
    j2: DMatrix<f64>,
    e2: DVector<f64>,
    a1: DMatrix<f64>,
    a2: DMatrix<f64>,
    y1: DMatrix<f64>,
    m21: DMatrix<f64>,
    g1: DMatrix<f64>,
    g2: DMatrix<f64>,
    b: DMatrix<f64>,
    dx: DVector<f64>,
    fixed: Vec<bool>,
    /// Waist height task: target height of the waist above the feet's mean sole height, m.
    waist_height_m: Option<f64>,
    /// Lower position bounds while walking ([`IkConfig::walking_lower_bounds`] over `lower`).
    walk_lower: Vec<f64>,
    /// Whether a walk holds the waist height (and `walk_lower` applies).
    walking: bool,
}

impl WholeBodyIk {
    /// A solver for `model`, starting at the zero configuration with the base at the origin;
    /// call [`WholeBodyIk::reset`] with the robot's state before use.
    pub fn new(model: Arc<RobotModel>, config: IkConfig) -> Result<Self, IkError> {
        let frame = |n: &str| model.frame_id(n);
        let hands = [
            frame(&config.hand_frames[0])?,
            frame(&config.hand_frames[1])?,
        ];
        let feet = [
            frame(&config.foot_frames[0])?,
            frame(&config.foot_frames[1])?,
        ];
        let chest = frame(&config.chest_frame)?;
        let n = model.dof();
        let mut locked = vec![false; n];
        for name in &config.locked_joints {
            locked[model.joint_index(name)?] = true;
        }
        for (what, v) in [
            ("damping_level1", config.damping_level1),
            ("damping_level2", config.damping_level2),
            ("max_step_lin_m", config.max_step_lin_m),
            ("max_step_ang_rad", config.max_step_ang_rad),
            ("tol_lin_m", config.tol_lin_m),
            ("tol_ang_rad", config.tol_ang_rad),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(IkError::BadInput {
                    what: format!("config.{what} = {v}, must be positive"),
                });
            }
        }
        let nv = 6 + n;
        let (lower, upper) = model.position_limits();
        let walk_lower = walking_posture::walking_lower(&model, &config, &lower, &upper)?;
        let mut velocity: Vec<f64> = model.joints().iter().map(|j| j.velocity).collect();
        for (name, cap) in &config.speed_limits {
            if !(cap.is_finite() && *cap > 0.0) {
                return Err(IkError::BadInput {
                    what: format!("config.speed_limits: {name} = {cap} rad/s, must be positive"),
                });
            }
            let i = model.joint_index(name)?;
            velocity[i] = velocity[i].min(*cap);
        }
        let model_root = model.root();
        Ok(WholeBodyIk {
            state: KinematicState::new(model),
            config,
            hands,
            feet,
            chest,
            model_root,
            locked,
            lower,
            upper,
            velocity,
            base: Isometry3::identity(),
            q: DVector::zeros(n),
            jac: Matrix6xX::zeros(nv),
            j1: DMatrix::zeros(L1_ROWS, nv),
            e1: DVector::zeros(L1_ROWS),
            j2: DMatrix::zeros(L2_ROWS, nv),
            e2: DVector::zeros(L2_ROWS),
            a1: DMatrix::zeros(L1_ROWS, nv),
            a2: DMatrix::zeros(L2_ROWS, nv),
            y1: DMatrix::zeros(L1_ROWS, L2_ROWS),
            m21: DMatrix::zeros(L2_ROWS, L1_ROWS),
            g1: DMatrix::zeros(L1_ROWS, L1_ROWS),
            g2: DMatrix::zeros(L2_ROWS, L2_ROWS),
            b: DMatrix::zeros(L2_ROWS, nv),
            dx: DVector::zeros(nv),
            fixed: vec![false; n],
            waist_height_m: None,
            walk_lower,
            walking: false,
        })
    }

    /// Sets the current solution (e.g. from the base estimator and the encoders).
    pub fn reset(&mut self, base: &Isometry3<f64>, q: &[f64]) -> Result<(), IkError> {
        self.state.update(base, q)?;
        self.base = *base;
        self.q.as_mut_slice().copy_from_slice(q);
        Ok(())
    }

    /// The current solution: base pose in world and joint positions (joint order).
    pub fn theta_all(&self) -> (Isometry3<f64>, &[f64]) {
        (self.base, self.q.as_slice())
    }

    /// The settings.
    pub fn config(&self) -> &IkConfig {
        &self.config
    }

    /// Kinematics of the current solution (valid after `reset`, `step` or `residuals`).
    pub fn kinematics(&self) -> &KinematicState {
        &self.state
    }

    fn check_targets(targets: &IkTargets) -> Result<(), IkError> {
        for (i, f) in targets.feet.iter().enumerate() {
            if !finite_pose(f) {
                return Err(IkError::BadInput {
                    what: format!("foot target {i} is not finite"),
                });
            }
        }
        for (i, h) in targets.hands.iter().enumerate() {
            if let Some(h) = h {
                let w_ok = |w: f64| w.is_finite() && w >= 0.0;
                if !finite_pose(&h.pose) || !w_ok(h.weight_lin) || !w_ok(h.weight_ang) {
                    return Err(IkError::BadInput {
                        what: format!("hand target {i} is not finite or has a negative weight"),
                    });
                }
            }
        }
        if !targets.com_xy_m.iter().all(|v| v.is_finite()) {
            return Err(IkError::BadInput {
                what: "CoM target is not finite".into(),
            });
        }
        Ok(())
    }

    /// Fills the task Jacobians and errors at the evaluated state; returns the residuals.
    fn build_tasks(&mut self, targets: &IkTargets) -> Result<IkReport, IkError> {
        let mut report = IkReport {
            velocity_scale: 1.0,
            ..IkReport::default()
        };
        let (ml, ma) = (self.config.max_step_lin_m, self.config.max_step_ang_rad);
        // Level 1: feet (rows 0..12), CoM x, y (rows 12, 13).
        for s in 0..2 {
            let pose = self.state.frame_pose(self.feet[s]).unwrap_or_default();
            let mut e = pose_error(&targets.feet[s], &pose);
            report.feet[s] = (
                Vector3::from_column_slice(&e[..3]).norm(),
                Vector3::from_column_slice(&e[3..]).norm(),
            );
            clamp_norm(&mut e[..3], ml);
            clamp_norm(&mut e[3..], ma);
            self.state
                .frame_jacobian_into(self.feet[s], &mut self.jac)?;
            self.j1.rows_mut(6 * s, 6).copy_from(&self.jac);
            self.e1.rows_mut(6 * s, 6).copy_from_slice(&e);
        }
        let c = self.state.com();
        let mut ec = [targets.com_xy_m.x - c.x, targets.com_xy_m.y - c.y];
        report.com_m = Vector2::new(ec[0], ec[1]).norm();
        clamp_norm(&mut ec, ml);
        self.j1
            .rows_mut(12, 2)
            .copy_from(&self.state.com_jacobian().rows(0, 2));
        self.e1[12] = ec[0];
        self.e1[13] = ec[1];
        // Level 2: hands (rows 0..12, zero without target), chest tilt (rows 12, 13).
        for s in 0..2 {
            match targets.hands[s] {
                None => {
                    self.j2.rows_mut(6 * s, 6).fill(0.0);
                    self.e2.rows_mut(6 * s, 6).fill(0.0);
                }
                Some(h) => {
                    let pose = self.state.frame_pose(self.hands[s]).unwrap_or_default();
                    let mut e = pose_error(&h.pose, &pose);
                    report.hands[s] = Some((
                        Vector3::from_column_slice(&e[..3]).norm(),
                        Vector3::from_column_slice(&e[3..]).norm(),
                    ));
                    clamp_norm(&mut e[..3], ml);
                    clamp_norm(&mut e[3..], ma);
                    self.state
                        .frame_jacobian_into(self.hands[s], &mut self.jac)?;
                    for (r, e_r) in e.iter().enumerate() {
                        let w = if r < 3 { h.weight_lin } else { h.weight_ang };
                        self.j2.row_mut(6 * s + r).copy_from(&(self.jac.row(r) * w));
                        self.e2[6 * s + r] = e_r * w;
                    }
                }
            }
        }
        // Chest upright: the rotation taking the chest z axis onto world z is about
        // z_c x e_z with angle asin(|z_c x e_z|); its x and y components are the error, and
        // the x, y rows of the chest's angular Jacobian map dx onto them.
        let zc = self
            .state
            .frame_rotation(self.chest)
            .unwrap_or_default()
            .column(2)
            .into_owned();
        let tilt = zc.cross(&Vector3::z());
        report.chest_tilt_rad = tilt.norm().min(1.0).asin();
        if zc.z < 0.0 {
            report.chest_tilt_rad = std::f64::consts::PI - report.chest_tilt_rad;
        }
        // Waist and chest facing the feet: the yaw error about world z, on the z row of each
        // frame's angular Jacobian; the waist upright as the chest. One Jacobian per frame.
        let feet_yaw = {
            let (l, f) = (&targets.feet[0].rotation, &targets.feet[1].rotation);
            l.slerp(f, 0.5).euler_angles().2
        };
        let yaw_error = |r: &nalgebra::Matrix3<f64>| {
            let yaw = r[(1, 0)].atan2(r[(0, 0)]);
            ((feet_yaw - yaw + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI)
                .clamp(-ma, ma)
        };
        let (wc, wp) = (self.config.chest_weight, self.config.posture_weight);
        let chest_rot = self.state.frame_rotation(self.chest).unwrap_or_default();
        self.state.frame_jacobian_into(self.chest, &mut self.jac)?;
        for r in 0..2 {
            self.j2
                .row_mut(12 + r)
                .copy_from(&(self.jac.row(3 + r) * wc));
            self.e2[12 + r] = tilt[r].clamp(-ma, ma) * wc;
        }
        self.j2.row_mut(15).copy_from(&(self.jac.row(5) * wp));
        self.e2[15] = yaw_error(&chest_rot) * wp;
        let root = self.model_root;
        let root_rot = self.state.frame_rotation(root).unwrap_or_default();
        let tilt = root_rot.column(2).into_owned().cross(&Vector3::z());
        self.state.frame_jacobian_into(root, &mut self.jac)?;
        self.j2.row_mut(14).copy_from(&(self.jac.row(5) * wp));
        self.e2[14] = yaw_error(&root_rot) * wp;
        // While walking, the waist upright may weigh more (`IkConfig::walking_waist_weight`).
        let wt = match (self.waist_height_m, self.config.walking_waist_weight) {
            (Some(_), Some(w)) => w,
            _ => wp,
        };
        for r in 0..2 {
            self.j2
                .row_mut(16 + r)
                .copy_from(&(self.jac.row(3 + r) * wt));
            self.e2[16 + r] = tilt[r].clamp(-ma, ma) * wt;
        }
        if let Some(h) = self.waist_height_m {
            // The lower sole: the stance foot's, while the other swings.
            let floor = targets.feet[0]
                .translation
                .z
                .min(targets.feet[1].translation.z);
            let z = self.state.frame_position(root).unwrap_or_default().z;
            self.j2.row_mut(L2_ROWS).copy_from(&(self.jac.row(2) * wp));
            self.e2[L2_ROWS] = (floor + h - z).clamp(-ml, ml) * wp;
        }
        Ok(report)
    }

    /// Solves the two levels with the columns in `self.fixed` held at their `self.dx` values.
    fn solve_levels(&mut self) -> Result<(), IkError> {
        let nv = self.dx.len();
        let fixed_dx: DVector<f64> = DVector::from_fn(nv, |i, _| {
            if i >= 6 && self.fixed[i - 6] {
                self.dx[i]
            } else {
                0.0
            }
        });
        self.a1.copy_from(&self.j1);
        self.a2.copy_from(&self.j2);
        for (i, &f) in self.fixed.iter().enumerate() {
            if f {
                self.a1.column_mut(6 + i).fill(0.0);
                self.a2.column_mut(6 + i).fill(0.0);
            }
        }
        // Level 1: r1 = e1 - J1 dx_C; dx1 = A1^T (A1 A1^T + l1^2 I)^-1 r1.
        let r1 = &self.e1 - &self.j1 * &fixed_dx;
        let l1 = self.config.damping_level1;
        self.g1.gemm(1.0, &self.a1, &self.a1.transpose(), 0.0);
        for k in 0..L1_ROWS {
            self.g1[(k, k)] += l1 * l1;
        }
        let g1 = Cholesky::new(self.g1.clone()).ok_or_else(|| IkError::BadInput {
            what: "level-1 system is not positive definite (non-finite Jacobian?)".into(),
        })?;
        let dx1 = self.a1.tr_mul(&g1.solve(&r1));
        // B = A2 P1 with P1 = I - A1^T G1^-1 A1, without forming the (6+n)^2 projector:
        // B = A2 - X A1 with X = (A2 A1^T) G1^-1. G1 is symmetric, so X^T = G1^-1 (A2 A1^T)^T:
        // 14 right-hand sides for the triangular solves instead of the 6 + n of G1^-1 A1
        // (measured: those solves were 17% of a control period).
        self.m21.gemm(1.0, &self.a2, &self.a1.transpose(), 0.0);
        self.y1.tr_copy_from(&self.m21);
        g1.solve_mut(&mut self.y1);
        self.b.copy_from(&self.a2);
        self.b.gemm_tr(-1.0, &self.y1, &self.a1, 1.0);
        // Level 2: r2 = e2 - J2 dx_C - A2 dx1; dx = dx1 + B^T (B B^T + l2^2 I)^-1 r2.
        let r2 = &self.e2 - &self.j2 * &fixed_dx - &self.a2 * &dx1;
        let l2 = self.config.damping_level2;
        self.g2.gemm(1.0, &self.b, &self.b.transpose(), 0.0);
        for k in 0..self.e2.len() {
            self.g2[(k, k)] += l2 * l2;
        }
        let g2 = Cholesky::new(self.g2.clone()).ok_or_else(|| IkError::BadInput {
            what: "level-2 system is not positive definite (non-finite Jacobian?)".into(),
        })?;
        let dx = dx1 + self.b.tr_mul(&g2.solve(&r2));
        for i in 0..nv {
            if i < 6 || !self.fixed[i - 6] {
                self.dx[i] = dx[i];
            }
        }
        Ok(())
    }

    /// One step from the current solution toward `targets`, for a control period of `dt_s`
    /// seconds (joint velocity limits times `dt_s` bound the step). Returns the residuals
    /// *before* the step (those the step acted on).
    pub fn step(&mut self, targets: &IkTargets, dt_s: f64) -> Result<IkReport, IkError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(IkError::BadInput {
                what: format!("dt_s = {dt_s}, must be positive"),
            });
        }
        Self::check_targets(targets)?;
        self.state.update(&self.base, self.q.as_slice())?;
        let mut report = self.build_tasks(targets)?;
        let n = self.q.len();
        self.dx.fill(0.0);
        self.fixed.copy_from_slice(&self.locked);
        // Clamp onto position limits and re-solve until no free joint crosses one; each pass
        // fixes at least one more joint, so at most n + 1 passes.
        for _ in 0..=n {
            self.solve_levels()?;
            let mut crossed = false;
            for i in 0..n {
                if self.fixed[i] {
                    continue;
                }
                let (lo, hi) = (self.joint_lower(i) - self.q[i], self.upper[i] - self.q[i]);
                let d = self.dx[6 + i];
                if d < lo.min(0.0) || d > hi.max(0.0) {
                    self.dx[6 + i] = d.clamp(lo.min(0.0), hi.max(0.0));
                    self.fixed[i] = true;
                    crossed = true;
                }
            }
            if !crossed {
                break;
            }
        }
        report.clamped_joints = (0..n).filter(|&i| self.fixed[i] && !self.locked[i]).count();
        // Velocity limits: one uniform scale factor for the whole step.
        let mut scale: f64 = 1.0;
        for i in 0..n {
            let limit = self.velocity[i] * dt_s;
            scale = scale.max(self.dx[6 + i].abs() / limit);
        }
        self.dx /= scale;
        report.velocity_scale = scale;
        report.step_norm = self.dx.norm();
        report.iterations = 1;
        // Apply: base by the twist convention of the model, joints clamped into their box.
        let v = Vector3::new(self.dx[0], self.dx[1], self.dx[2]);
        let w = Vector3::new(self.dx[3], self.dx[4], self.dx[5]);
        self.base = Isometry3::from_parts(
            Translation3::from(self.base.translation.vector + v),
            UnitQuaternion::from_scaled_axis(w) * self.base.rotation,
        );
        for i in 0..n {
            self.q[i] = (self.q[i] + self.dx[6 + i]).clamp(self.lower[i], self.upper[i]);
        }
        Ok(report)
    }

    /// Residuals of `targets` at the current solution (evaluates its kinematics).
    pub fn residuals(&mut self, targets: &IkTargets) -> Result<IkReport, IkError> {
        Self::check_targets(targets)?;
        self.state.update(&self.base, self.q.as_slice())?;
        self.build_tasks(targets)
    }

    /// Steps until every residual is within the configured tolerances (`Ok`, with the final
    /// residuals), or until `max_iterations` steps or a stall (an `IkError::Unreachable` with
    /// the residuals where it stopped). `dt_s` plays the role of the control period in the
    /// velocity limits.
    pub fn solve_to_convergence(
        &mut self,
        targets: &IkTargets,
        dt_s: f64,
        max_iterations: usize,
    ) -> Result<IkReport, IkError> {
        let (tl, ta) = (self.config.tol_lin_m, self.config.tol_ang_rad);
        let tc = self.config.max_chest_tilt_rad.max(ta);
        // Stall: the summed residual (m + rad) has not improved by 1e-7 (a tenth of a micrometre,
        // 1e-4 of the position tolerance) in 100 steps.
        let mut best = f64::INFINITY;
        let mut since_best = 0;
        for it in 0..max_iterations {
            let before = self.step(targets, dt_s)?;
            if before.within(tl, ta, tc) {
                let mut r = self.residuals(targets)?;
                r.iterations = it + 1;
                if r.within(tl, ta, tc) {
                    return Ok(r);
                }
            }
            // Progress as the solver weighs it: a chest that leans to let a hand reach further
            // is no loss by its unweighted radians.
            let cost =
                before.total() - (1.0 - self.config.chest_weight.min(1.0)) * before.chest_tilt_rad;
            if cost < best - 1e-7 {
                best = cost;
                since_best = 0;
            } else {
                since_best += 1;
            }
            if since_best >= 100 {
                let mut r = self.residuals(targets)?;
                r.iterations = it + 1;
                if r.within(tl, ta, tc) {
                    return Ok(r);
                }
                return Err(IkError::Unreachable {
                    report: Box::new(r),
                });
            }
        }
        let mut r = self.residuals(targets)?;
        r.iterations = max_iterations;
        if r.within(tl, ta, tc) {
            Ok(r)
        } else {
            Err(IkError::Unreachable {
                report: Box::new(r),
            })
        }
    }

    /// Runs [`WholeBodyIk::solve_to_convergence`] on a copy: whether `targets` are reachable
    /// from the current solution, without changing it.
    pub fn preview(
        &self,
        targets: &IkTargets,
        dt_s: f64,
        max_iterations: usize,
    ) -> Result<IkReport, IkError> {
        self.clone()
            .solve_to_convergence(targets, dt_s, max_iterations)
    }
}
