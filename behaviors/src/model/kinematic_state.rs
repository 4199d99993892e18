//! Floating-base forward kinematics, frame Jacobians, centre of mass and its Jacobian.
//!
//! # Velocity convention
//!
//! The generalised velocity is `v = [v_B; w_B; dq]` (length `6 + n`): `v_B` the linear velocity
//! of the base (root link) origin in world, m/s, `w_B` the angular velocity of the base in world,
//! rad/s, then the joint rates in joint order. A frame *twist* is `[v_F; w_F]`: the linear
//! velocity of the frame origin in world and the frame's angular velocity in world. A frame
//! Jacobian is the 6 x (6+n) matrix with `twist = J v`; the CoM Jacobian is 3 x (6+n) with
//! `dc/dt = J_c v`. Integrating `v` over `dt` moves the base by `p_B += v_B dt`,
//! `R_B = exp([w_B dt]x) R_B` (world-frame rotation, applied on the left), see
//! [`integrate_base`].
//!
//! [`KinematicState::update`] does all the hot-path work without allocating: link poses, joint
//! axes in world, CoM and the CoM Jacobian. Frame Jacobians are written into caller buffers.

use std::sync::Arc;

use nalgebra::{
    DVector, Isometry3, Matrix3, Matrix3xX, Matrix6xX, Rotation3, Translation3, UnitQuaternion,
    Vector3,
};

use super::error::ModelError;
use super::robot_model::{FrameId, Motion, RobotModel};

/// Moves a base pose by a base twist `[v; w]` (world frame) held for `dt_s`, in the convention
/// of this module: `p += v dt`, `R = exp([w dt]x) R`.
pub fn integrate_base(
    base: &Isometry3<f64>,
    v_m_s: &Vector3<f64>,
    w_rad_s: &Vector3<f64>,
    dt_s: f64,
) -> Isometry3<f64> {
    let rot = UnitQuaternion::from_scaled_axis(w_rad_s * dt_s) * base.rotation;
    Isometry3::from_parts(
        Translation3::from(base.translation.vector + v_m_s * dt_s),
        rot,
    )
}

/// A revolute axis as a signed basis vector (the common case, 2 columns to rotate) or general.
#[derive(Clone, Copy, Debug, PartialEq)]
enum AxisKind {
    /// Along +-x, +-y or +-z: (index, sign).
    Basis(usize, f64),
    /// Any other unit axis (Rodrigues' formula).
    General,
}

impl AxisKind {
    fn of(axis: &Vector3<f64>) -> Self {
        for k in 0..3 {
            let others = (0..3).filter(|&j| j != k).all(|j| axis[j] == 0.0);
            if others && axis[k].abs() == 1.0 {
                return AxisKind::Basis(k, axis[k]);
            }
        }
        AxisKind::General
    }
}

/// `r * Rot(axis, angle)` given `(sin, cos)` of the angle.
fn rotate(r: &Matrix3<f64>, axis: &Vector3<f64>, kind: AxisKind, s: f64, c: f64) -> Matrix3<f64> {
    match kind {
        AxisKind::Basis(k, sign) => {
            // Rotation about basis axis k by +-angle leaves column k and turns the other two
            // (i, j), cyclic after k, as col_i' = c col_i + s col_j, col_j' = -s col_i + c col_j.
            let s = s * sign;
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            let (ci, cj) = (r.column(i).into_owned(), r.column(j).into_owned());
            let mut out = *r;
            out.set_column(i, &(ci * c + cj * s));
            out.set_column(j, &(cj * c - ci * s));
            out
        }
        AxisKind::General => {
            // Rodrigues: Rot = c I + s [a]x + (1 - c) a a^T.
            let rq = Matrix3::identity() * c
                + axis.cross_matrix() * s
                + axis * axis.transpose() * (1.0 - c);
            r * rq
        }
    }
}

/// The evaluated kinematics of one configuration `(base pose, q)` of a [`RobotModel`].
///
/// Create once per model, then call [`KinematicState::update`] every control period; it reuses
/// its buffers.
#[derive(Clone, Debug)]
pub struct KinematicState {
    model: Arc<RobotModel>,
    q: DVector<f64>,
    base: Isometry3<f64>,
    rot: Vec<Matrix3<f64>>,
    pos: Vec<Vector3<f64>>,
    /// Joint axis in world, per dof.
    axis_w: Vec<Vector3<f64>>,
    /// Joint frame origin in world, per dof.
    origin_w: Vec<Vector3<f64>>,
    /// Child link of each dof, as a link index.
    dof_link: Vec<usize>,
    /// Whether each dof is prismatic.
    dof_prismatic: Vec<bool>,
    /// Per link: whether the joint origin rotation is the identity (skips a 3x3 product).
    origin_identity: Vec<bool>,
    /// Per link: the revolute axis as a signed basis vector, or general.
    axis_kind: Vec<AxisKind>,
    /// Mass of the subtree rooted at each link, kg.
    sub_mass: Vec<f64>,
    /// Mass-weighted CoM sum of the subtree rooted at each link, kg*m (world).
    sub_moment: Vec<Vector3<f64>>,
    com: Vector3<f64>,
    com_jac: Matrix3xX<f64>,
}

impl KinematicState {
    /// Buffers for `model`, evaluated at the zero configuration with the base at the world origin.
    pub fn new(model: Arc<RobotModel>) -> Self {
        let nl = model.links.len();
        let n = model.dof();
        let mut dof_link = vec![0; n];
        let mut dof_prismatic = vec![false; n];
        for (i, l) in model.links.iter().enumerate() {
            match l.motion {
                Motion::Revolute { dof, .. } => dof_link[dof] = i,
                Motion::Prismatic { dof, .. } => {
                    dof_link[dof] = i;
                    dof_prismatic[dof] = true;
                }
                Motion::Fixed => {}
            }
        }
        let origin_identity = model
            .links
            .iter()
            .map(|l| l.origin_rot == Matrix3::identity())
            .collect();
        let axis_kind = model
            .links
            .iter()
            .map(|l| match l.motion {
                Motion::Revolute { axis, .. } => AxisKind::of(&axis),
                _ => AxisKind::General,
            })
            .collect();
        let mut s = KinematicState {
            origin_identity,
            axis_kind,
            q: DVector::zeros(n),
            base: Isometry3::identity(),
            rot: vec![Matrix3::identity(); nl],
            pos: vec![Vector3::zeros(); nl],
            axis_w: vec![Vector3::zeros(); n],
            origin_w: vec![Vector3::zeros(); n],
            dof_link,
            dof_prismatic,
            sub_mass: vec![0.0; nl],
            sub_moment: vec![Vector3::zeros(); nl],
            com: Vector3::zeros(),
            com_jac: Matrix3xX::zeros(6 + n),
            model,
        };
        s.evaluate();
        s
    }

    /// The model this state evaluates.
    pub fn model(&self) -> &Arc<RobotModel> {
        &self.model
    }

    /// Sets the configuration and evaluates link poses, CoM and CoM Jacobian. `q` is in joint
    /// order (rad, m for prismatic joints). Allocation-free.
    pub fn update(&mut self, base: &Isometry3<f64>, q: &[f64]) -> Result<(), ModelError> {
        if q.len() != self.q.len() {
            return Err(ModelError::WrongLength {
                what: "q",
                expected: self.q.len(),
                got: q.len(),
            });
        }
        if q.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::NonFinite { what: "q" });
        }
        let b = base.to_homogeneous();
        if b.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::NonFinite { what: "base pose" });
        }
        self.q.as_mut_slice().copy_from_slice(q);
        self.base = *base;
        self.evaluate();
        Ok(())
    }

    fn evaluate(&mut self) {
        let model = &*self.model;
        self.rot[0] = *self.base.rotation.to_rotation_matrix().matrix();
        self.pos[0] = self.base.translation.vector;
        for i in 1..model.links.len() {
            let l = &model.links[i];
            // Parents precede children in topological order, so `p < i` is already evaluated.
            let p = l.parent.unwrap_or(0);
            let rp = self.rot[p];
            let r_joint = if self.origin_identity[i] {
                rp
            } else {
                rp * l.origin_rot
            };
            let o = self.pos[p] + rp * l.origin_pos;
            match l.motion {
                Motion::Fixed => {
                    self.rot[i] = r_joint;
                    self.pos[i] = o;
                }
                Motion::Revolute { dof, axis } => {
                    let a = r_joint * axis;
                    self.axis_w[dof] = a;
                    self.origin_w[dof] = o;
                    let (sin, cos) = self.q[dof].sin_cos();
                    self.rot[i] = rotate(&r_joint, &axis, self.axis_kind[i], sin, cos);
                    self.pos[i] = o;
                }
                Motion::Prismatic { dof, axis } => {
                    let a = r_joint * axis;
                    self.axis_w[dof] = a;
                    self.origin_w[dof] = o;
                    self.rot[i] = r_joint;
                    self.pos[i] = o + a * self.q[dof];
                }
            }
        }
        // Subtree masses and first moments, leaves to root.
        for i in 0..model.links.len() {
            let l = &model.links[i];
            self.sub_mass[i] = l.mass_kg;
            self.sub_moment[i] = (self.pos[i] + self.rot[i] * l.com_local_m) * l.mass_kg;
        }
        for i in (1..model.links.len()).rev() {
            let p = model.links[i].parent.unwrap_or(0);
            let (m, mc) = (self.sub_mass[i], self.sub_moment[i]);
            self.sub_mass[p] += m;
            self.sub_moment[p] += mc;
        }
        let total = self.sub_mass[0];
        self.com = self.sub_moment[0] / total;
        // CoM Jacobian: base translation moves the CoM one to one; base rotation w gives
        // w x (c - p_B); joint i moves the subtree below it: a x (sum m_k c_k - m_sub o) / M.
        let rc = self.com - self.pos[0];
        self.com_jac
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        self.com_jac
            .fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-rc.cross_matrix()));
        for dof in 0..self.axis_w.len() {
            let k = self.dof_link[dof];
            let a = self.axis_w[dof];
            let col = if self.dof_prismatic[dof] {
                a * (self.sub_mass[k] / total)
            } else {
                a.cross(&(self.sub_moment[k] - self.origin_w[dof] * self.sub_mass[k])) / total
            };
            self.com_jac
                .fixed_view_mut::<3, 1>(0, 6 + dof)
                .copy_from(&col);
        }
    }

    /// The joint positions of the evaluated configuration.
    pub fn q(&self) -> &DVector<f64> {
        &self.q
    }

    /// The base pose of the evaluated configuration.
    pub fn base(&self) -> &Isometry3<f64> {
        &self.base
    }

    /// World pose of a frame; `None` if the id is out of range.
    pub fn frame_pose(&self, id: FrameId) -> Option<Isometry3<f64>> {
        let r = self.rot.get(id.0)?;
        let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r));
        Some(Isometry3::from_parts(
            Translation3::from(self.pos[id.0]),
            rot,
        ))
    }

    /// World position of a frame origin, m; `None` if the id is out of range.
    pub fn frame_position(&self, id: FrameId) -> Option<Vector3<f64>> {
        self.pos.get(id.0).copied()
    }

    /// World rotation matrix of a frame (columns are the frame axes in world).
    pub fn frame_rotation(&self, id: FrameId) -> Option<Matrix3<f64>> {
        self.rot.get(id.0).copied()
    }

    /// World pose of a frame looked up by name.
    pub fn pose_of(&self, name: &str) -> Result<Isometry3<f64>, ModelError> {
        let id = self.model.frame_id(name)?;
        self.frame_pose(id)
            .ok_or(ModelError::UnknownFrame { name: name.into() })
    }

    /// Centre of mass of the whole robot in world, m.
    pub fn com(&self) -> Vector3<f64> {
        self.com
    }

    /// The 3 x (6+n) CoM Jacobian, see the module doc for the velocity convention.
    pub fn com_jacobian(&self) -> &Matrix3xX<f64> {
        &self.com_jac
    }

    /// Joint axis (unit, world) and joint frame origin (world, m) of one dof.
    pub fn joint_axis_world(&self, dof: usize) -> Option<(Vector3<f64>, Vector3<f64>)> {
        Some((*self.axis_w.get(dof)?, self.origin_w[dof]))
    }

    /// Mass of the subtree rooted at a frame, kg, and its centre of mass in world, m.
    pub fn subtree_mass_com(&self, id: FrameId) -> Option<(f64, Vector3<f64>)> {
        let m = *self.sub_mass.get(id.0)?;
        let c = if m > 0.0 {
            self.sub_moment[id.0] / m
        } else {
            self.pos[id.0]
        };
        Some((m, c))
    }

    /// Writes the 6 x (6+n) Jacobian of a frame (origin linear velocity and angular velocity,
    /// both in world; see the module doc) into `out`. Allocation-free.
    pub fn frame_jacobian_into(
        &self,
        id: FrameId,
        out: &mut Matrix6xX<f64>,
    ) -> Result<(), ModelError> {
        let nv = 6 + self.q.len();
        if out.ncols() != nv {
            return Err(ModelError::WrongLength {
                what: "Jacobian buffer columns",
                expected: nv,
                got: out.ncols(),
            });
        }
        let Some(&p_f) = self.pos.get(id.0) else {
            return Err(ModelError::UnknownFrame {
                name: format!("#{}", id.0),
            });
        };
        // The storage is contiguous: a slice fill is a memset, where `Matrix::fill` walks a
        // strided iterator (measured: 60% of the Jacobian's cost).
        out.as_mut_slice().fill(0.0);
        let r = p_f - self.pos[0];
        out.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        out.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-r.cross_matrix()));
        out.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&Matrix3::identity());
        let links = &self.model.links;
        let mut cur = Some(id.0);
        while let Some(c) = cur {
            match links[c].motion {
                Motion::Revolute { dof, .. } => {
                    let a = self.axis_w[dof];
                    let lin = a.cross(&(p_f - self.origin_w[dof]));
                    out.fixed_view_mut::<3, 1>(0, 6 + dof).copy_from(&lin);
                    out.fixed_view_mut::<3, 1>(3, 6 + dof).copy_from(&a);
                }
                Motion::Prismatic { dof, .. } => {
                    out.fixed_view_mut::<3, 1>(0, 6 + dof)
                        .copy_from(&self.axis_w[dof]);
                }
                Motion::Fixed => {}
            }
            cur = links[c].parent;
        }
        Ok(())
    }

    /// The Jacobian of a frame, freshly allocated (see [`KinematicState::frame_jacobian_into`]).
    pub fn frame_jacobian(&self, id: FrameId) -> Result<Matrix6xX<f64>, ModelError> {
        let mut j = Matrix6xX::zeros(6 + self.q.len());
        self.frame_jacobian_into(id, &mut j)?;
        Ok(j)
    }
}
