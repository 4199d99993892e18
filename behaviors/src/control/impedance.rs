//! Hand impedance control, eq. (27): a position-commanded (admittance) law that moves the hand
//! reference so that the measured hand wrench approaches the target wrench.
//!
//! Eq. (27) is `M_v ξ̈ + D_v (ξ̇ − ξ̇_ref) + K_v (ξ − ξ_ref) = f_msr − f_trg`. With the offset
//! `e = ξ − ξ_ref` it reads, per axis (the matrices are diagonal here, one `M, D, K` per axis),
//!
//! `M ë + D ė + K e = (f_msr − f_trg) − M ξ̈_ref`,
//!
//! which is what [`HandImpedance::step`] integrates; the caller passes `ξ̈_ref` (zero for a
//! quasi-static reference, which is what hrpsys-base's impedance controller assumes).
//!
//! Signs follow [`crate::robot_io`]: `f_msr` and `f_trg` are the wrench the object exerts on the
//! hand. Pushing an object forward means `f_trg.x < 0`; with the hand free (`f_msr = 0`) the
//! steady offset is `e_x = −f_trg.x / K > 0`, so the hand advances into the object, as it must.
//!
//! Frames: `ξ` is the hand pose in the world frame; the first three components of `e` are a
//! translation (m), the last three a small rotation vector (rad) applied on the left of the
//! reference orientation ([`HandImpedance::apply_offset`]). Both wrenches must therefore be in the
//! world frame with the torque about the hand point; rotating sensor readings there is the
//! controller loop's job.
//!
//! # Discretisation
//! Exact zero-order hold: the force error is held constant over one period `T`, and the state
//! `z = (e, ė)` advances by `z⁺ = Φ z + Γ u` with `Φ = exp(A T)`, `Γ = ∫₀ᵀ exp(A s) ds B`,
//! `A = [[0, 1], [−K/M, −D/M]]`, `B = (0, 1/M)`, both taken from the exponential of the augmented
//! matrix `[[A, B], [0, 0]] T`. For a piecewise-constant input the samples equal the continuous
//! solution exactly, and the discrete poles are `exp(λ T)`: the scheme is stable for every period
//! whenever the continuous system is (`M > 0`, `D > 0`, `K > 0`). For the hrpsys defaults
//! (10, 200, 400) and (5, 100, 200) both continuous systems have the poles −2.254 s⁻¹ and
//! −17.75 s⁻¹ (damping ratio 1.58), so the spectral radius is `exp(−2.254 T)`: 0.99775 at
//! 1 ms and 0.99550 at 2 ms; [`HandImpedance::spectral_radius`] reports the measured values.
//! `K = 0` (a pure damper: force control without a spring) is allowed and is marginally stable
//! (one pole at 1).

use std::fmt;

use nalgebra::{Isometry3, Matrix2, Matrix3, UnitQuaternion, Vector2, Vector3, Vector6};

use crate::robot_io::Wrench;

/// Virtual inertia, viscosity and stiffness of one axis of eq. (27).
///
/// Translation axes: kg, N·s/m, N/m. Rotation axes: kg·m², N·m·s/rad, N·m/rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisImpedance {
    /// Virtual inertia `M_v`, > 0.
    pub mass: f64,
    /// Virtual viscosity `D_v`, > 0.
    pub damping: f64,
    /// Virtual stiffness `K_v`, ≥ 0.
    pub stiffness: f64,
}

impl AxisImpedance {
    /// hrpsys-base's translational default: M, D, K = 10, 200, 400.
    pub const TRANSLATION_DEFAULT: AxisImpedance = AxisImpedance {
        mass: 10.0,
        damping: 200.0,
        stiffness: 400.0,
    };
    /// hrpsys-base's rotational default: M, D, K = 5, 100, 200.
    pub const ROTATION_DEFAULT: AxisImpedance = AxisImpedance {
        mass: 5.0,
        damping: 100.0,
        stiffness: 200.0,
    };
}

/// Parameters of one hand's impedance controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImpedanceParams {
    /// Gains of the axes `(x, y, z, rx, ry, rz)` in the world frame.
    /// Default: [`AxisImpedance::TRANSLATION_DEFAULT`] ×3, [`AxisImpedance::ROTATION_DEFAULT`] ×3.
    pub axes: [AxisImpedance; 6],
    /// Control period, s. Default 0.001.
    pub dt_s: f64,
}

impl Default for ImpedanceParams {
    fn default() -> Self {
        let t = AxisImpedance::TRANSLATION_DEFAULT;
        let r = AxisImpedance::ROTATION_DEFAULT;
        ImpedanceParams {
            axes: [t, t, t, r, r, r],
            dt_s: 0.001,
        }
    }
}

/// Why an impedance controller could not be built or stepped.
#[derive(Clone, Debug, PartialEq)]
pub enum ImpedanceError {
    /// The period is not a finite positive number of seconds.
    BadPeriod {
        /// The rejected period, s.
        dt_s: f64,
    },
    /// An axis has `M ≤ 0`, `D ≤ 0`, `K < 0` or a non-finite gain.
    BadGains {
        /// Axis index, 0..6 for `(x, y, z, rx, ry, rz)`.
        axis: usize,
        /// The rejected gains.
        gains: AxisImpedance,
    },
    /// An input to [`HandImpedance::step`] is not finite.
    NonFiniteInput {
        /// Which input: `"f_msr"`, `"f_trg"` or `"xi_ref_ddot"`.
        what: &'static str,
    },
}

impl fmt::Display for ImpedanceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ImpedanceError::BadPeriod { dt_s } => {
                write!(
                    f,
                    "impedance: control period {dt_s} s is not finite and positive"
                )
            }
            ImpedanceError::BadGains { axis, gains } => write!(
                f,
                "impedance: axis {axis} gains M={} D={} K={} need M > 0, D > 0, K >= 0, all finite",
                gains.mass, gains.damping, gains.stiffness
            ),
            ImpedanceError::NonFiniteInput { what } => {
                write!(f, "impedance: input {what} has a non-finite component")
            }
        }
    }
}

impl std::error::Error for ImpedanceError {}

/// One hand's eq. (27) admittance, discretised by exact zero-order hold (see the module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct HandImpedance {
    params: ImpedanceParams,
    phi: [Matrix2<f64>; 6],
    gamma: [Vector2<f64>; 6],
    offset: Vector6<f64>,
    velocity: Vector6<f64>,
}

/// Stacks a wrench into `(force, torque)`.
fn wrench_vector(w: &Wrench) -> Vector6<f64> {
    Vector6::new(
        w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z,
    )
}

impl HandImpedance {
    /// Builds the controller at rest (zero offset), checking every gain and the period.
    pub fn new(params: ImpedanceParams) -> Result<Self, ImpedanceError> {
        if !(params.dt_s.is_finite() && params.dt_s > 0.0) {
            return Err(ImpedanceError::BadPeriod { dt_s: params.dt_s });
        }
        let mut phi = [Matrix2::zeros(); 6];
        let mut gamma = [Vector2::zeros(); 6];
        for (axis, g) in params.axes.iter().enumerate() {
            let ok = g.mass.is_finite()
                && g.damping.is_finite()
                && g.stiffness.is_finite()
                && g.mass > 0.0
                && g.damping > 0.0
                && g.stiffness >= 0.0;
            if !ok {
                return Err(ImpedanceError::BadGains { axis, gains: *g });
            }
            // Augmented matrix [[A, B], [0, 0]] * T; its exponential holds Φ and Γ.
            let t = params.dt_s;
            #[rustfmt::skip]
            let aug = Matrix3::new(
                0.0, 1.0, 0.0,
                -g.stiffness / g.mass, -g.damping / g.mass, 1.0 / g.mass,
                0.0, 0.0, 0.0,
            ) * t;
            let e = aug.exp();
            phi[axis] = Matrix2::new(e[(0, 0)], e[(0, 1)], e[(1, 0)], e[(1, 1)]);
            gamma[axis] = Vector2::new(e[(0, 2)], e[(1, 2)]);
        }
        Ok(HandImpedance {
            params,
            phi,
            gamma,
            offset: Vector6::zeros(),
            velocity: Vector6::zeros(),
        })
    }

    /// The parameters this controller was built with.
    pub fn params(&self) -> &ImpedanceParams {
        &self.params
    }

    /// Advances one period with the force error held constant and returns the new offset
    /// `e = ξ − ξ_ref` (m for the first three components, rad for the last three).
    ///
    /// `f_msr`, `f_trg`: wrench the object exerts on the hand, world frame, torque about the
    /// hand point. `xi_ref_ddot`: the reference's acceleration (m/s², rad/s²), zero if
    /// quasi-static.
    pub fn step(
        &mut self,
        f_msr: &Wrench,
        f_trg: &Wrench,
        xi_ref_ddot: &Vector6<f64>,
    ) -> Result<Vector6<f64>, ImpedanceError> {
        let msr = wrench_vector(f_msr);
        let trg = wrench_vector(f_trg);
        if msr.iter().any(|v| !v.is_finite()) {
            return Err(ImpedanceError::NonFiniteInput { what: "f_msr" });
        }
        if trg.iter().any(|v| !v.is_finite()) {
            return Err(ImpedanceError::NonFiniteInput { what: "f_trg" });
        }
        if xi_ref_ddot.iter().any(|v| !v.is_finite()) {
            return Err(ImpedanceError::NonFiniteInput {
                what: "xi_ref_ddot",
            });
        }
        for axis in 0..6 {
            // eq. (27) in offset coordinates: M ë + D ė + K e = (f_msr − f_trg) − M ξ̈_ref.
            let u = msr[axis] - trg[axis] - self.params.axes[axis].mass * xi_ref_ddot[axis];
            let z = Vector2::new(self.offset[axis], self.velocity[axis]);
            let next = self.phi[axis] * z + self.gamma[axis] * u;
            self.offset[axis] = next.x;
            self.velocity[axis] = next.y;
        }
        Ok(self.offset)
    }

    /// Current offset `e = ξ − ξ_ref`: translation (m), then small rotation vector (rad).
    pub fn offset(&self) -> Vector6<f64> {
        self.offset
    }

    /// Current offset rate `ė`: m/s, then rad/s.
    pub fn velocity(&self) -> Vector6<f64> {
        self.velocity
    }

    /// Returns to rest: zero offset and zero rate.
    pub fn reset(&mut self) {
        self.offset = Vector6::zeros();
        self.velocity = Vector6::zeros();
    }

    /// The commanded hand pose `ξ = ξ_ref ⊕ e`: translation added in the world frame, rotation
    /// `exp(e_rot) · R_ref` (rotation vector applied in the world frame).
    pub fn apply_offset(&self, reference: &Isometry3<f64>) -> Isometry3<f64> {
        let dp = Vector3::new(self.offset[0], self.offset[1], self.offset[2]);
        let dr = UnitQuaternion::from_scaled_axis(Vector3::new(
            self.offset[3],
            self.offset[4],
            self.offset[5],
        ));
        Isometry3::from_parts(
            (reference.translation.vector + dp).into(),
            dr * reference.rotation,
        )
    }

    /// The one-period transition `(Φ, Γ)` of an axis (0..6); `None` for a bad index.
    pub fn transition(&self, axis: usize) -> Option<(Matrix2<f64>, Vector2<f64>)> {
        (axis < 6).then(|| (self.phi[axis], self.gamma[axis]))
    }

    /// Spectral radius of each axis' `Φ`: below 1 means the discrete loop is asymptotically
    /// stable.
    pub fn spectral_radius(&self) -> [f64; 6] {
        let mut out = [0.0; 6];
        for (axis, p) in self.phi.iter().enumerate() {
            let half_tr = 0.5 * (p[(0, 0)] + p[(1, 1)]);
            let det = p.determinant();
            let disc = half_tr * half_tr - det;
            out[axis] = if disc >= 0.0 {
                let s = disc.sqrt();
                (half_tr + s).abs().max((half_tr - s).abs())
            } else {
                det.abs().sqrt()
            };
        }
        out
    }
}
