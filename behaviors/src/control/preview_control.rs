//! Preview control of the CoM from a ZMP reference (Kajita et al., ICRA 2003): the cart-table
//! model with jerk input, an LQ servo with preview, gains from the discrete Riccati equation
//! solved here by fixed-point iteration.
//!
//! # Model
//! Per horizontal axis, the state `x = (c, ċ, c̈)` (CoM position m, velocity m/s, acceleration
//! m/s²) advances over a period `T` under a jerk `u` held constant:
//! `x⁺ = A x + B u`, `A = [[1, T, T²/2], [0, 1, T], [0, 0, 1]]`, `B = (T³/6, T²/2, T)`, and the
//! cart-table ZMP is `p = C x`, `C = (1, 0, −z_c/g)`.
//!
//! # Controller
//! The servo form of Kajita 2003 (after Katayama): on the augmented system
//! `Ã = [[1, C A], [0, A]]`, `B̃ = (C B, B)`, `Q̃ = diag(Q, 0, 0, 0)`, the Riccati equation
//! `P = Q̃ + Ãᵀ P Ã − Ãᵀ P B̃ (R + B̃ᵀ P B̃)⁻¹ B̃ᵀ P Ã` gives `[G_I, G_x] = (R + B̃ᵀPB̃)⁻¹ B̃ᵀ P Ã`
//! and the preview gains `G_d(1) = −G_I`, `G_d(j) = (R + B̃ᵀPB̃)⁻¹ B̃ᵀ X(j−1)`,
//! `X(1) = −Ã_cᵀ P (1, 0, 0, 0)ᵀ`, `X(j) = Ã_cᵀ X(j−1)`, `Ã_c = Ã − B̃ [G_I, G_x]`. The input is
//!
//! `u(k) = −G_I Σ_{i≤k} (p(i) − p_ref(i)) − G_x x(k) − Σ_{j=1..N} G_d(j) p_ref(k+j)`,
//!
//! with `N = round(window / T)`. The reference given to [`PreviewController::step`] is the
//! *modified* ZMP reference of [`crate::control::zmp_modification`] when hands push or pull.
//!
//! Gravity defaults to [`GRAVITY_M_S2`].

use std::fmt;

use nalgebra::{Matrix3, Matrix4, RowVector3, Vector2, Vector3, Vector4};

use crate::control::zmp_modification::GRAVITY_M_S2;

/// Parameters of the preview controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PreviewParams {
    /// Control period `T`, s. Default 0.005.
    pub dt_s: f64,
    /// Height of the cart-table model `z_c`, m. Default 0.814 (HRP-2, FACTS.md).
    pub com_height_m: f64,
    /// Preview window, s. Default 1.6.
    pub window_s: f64,
    /// Weight on the ZMP error, `Q`. Default 1.
    pub q: f64,
    /// Weight on the jerk, `R`. Default 1e-6.
    pub r: f64,
    /// Gravity, m/s². Default [`GRAVITY_M_S2`].
    pub gravity_m_s2: f64,
    /// Riccati iteration stops when `max |P⁺ − P| ≤ tol · max |P|`. Default 1e-13.
    pub riccati_tolerance: f64,
    /// Riccati iteration cap. Default 200 000.
    pub riccati_max_iterations: usize,
}

impl Default for PreviewParams {
    fn default() -> Self {
        PreviewParams {
            dt_s: 0.005,
            com_height_m: 0.814,
            window_s: 1.6,
            q: 1.0,
            r: 1e-6,
            gravity_m_s2: GRAVITY_M_S2,
            riccati_tolerance: 1e-13,
            riccati_max_iterations: 200_000,
        }
    }
}

/// Why the preview controller could not be built or stepped.
#[derive(Clone, Debug, PartialEq)]
pub enum PreviewError {
    /// A parameter is out of range.
    BadParameter {
        /// Its name.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// The Riccati iteration did not converge, or its residual is too large.
    RiccatiNotConverged {
        /// Iterations done.
        iterations: usize,
        /// Relative residual `max |RHS(P) − P| / max |P|` at the end.
        residual: f64,
    },
    /// The ZMP reference given to `step` is empty.
    EmptyReference,
    /// A reference sample is not finite.
    NonFiniteReference {
        /// Index of the sample in the given slice.
        index: usize,
    },
}

impl fmt::Display for PreviewError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PreviewError::BadParameter { what, value } => {
                write!(
                    f,
                    "preview control: parameter {what} = {value} is out of range"
                )
            }
            PreviewError::RiccatiNotConverged {
                iterations,
                residual,
            } => write!(
                f,
                "preview control: Riccati iteration stopped after {iterations} iterations with \
                 relative residual {residual:e}"
            ),
            PreviewError::EmptyReference => {
                write!(f, "preview control: the ZMP reference slice is empty")
            }
            PreviewError::NonFiniteReference { index } => {
                write!(
                    f,
                    "preview control: ZMP reference sample {index} is not finite"
                )
            }
        }
    }
}

impl std::error::Error for PreviewError {}

/// The gains of the LQ servo with preview, shared by both horizontal axes.
#[derive(Clone, Debug, PartialEq)]
pub struct PreviewGains {
    /// Integral gain `G_I`.
    pub integral: f64,
    /// State gain `G_x` on `(c, ċ, c̈)`.
    pub state: RowVector3<f64>,
    /// Preview gains `G_d(1..=N)`; `preview[j-1]` multiplies `p_ref(k+j)`.
    pub preview: Vec<f64>,
    /// Suffix sums of the preview gains, `preview_tail[j] = Σ_{i ≥ j} preview[i]` (length
    /// `N + 1`, last entry 0): a reference held from sample `j` on costs one product.
    pub preview_tail: Vec<f64>,
    /// Riccati iterations used.
    pub riccati_iterations: usize,
    /// Relative residual of the returned `P` in the Riccati equation.
    pub riccati_residual: f64,
    /// The Riccati solution `P` (4×4).
    pub riccati_solution: Matrix4<f64>,
}

/// One Riccati right-hand side: `Q̃ + ÃᵀPÃ − ÃᵀPB̃ (R + B̃ᵀPB̃)⁻¹ B̃ᵀPÃ`.
fn riccati_rhs(
    a: &Matrix4<f64>,
    b: &Vector4<f64>,
    q: &Matrix4<f64>,
    r: f64,
    p: &Matrix4<f64>,
) -> Matrix4<f64> {
    let pb = p * b;
    let s = r + b.dot(&pb);
    let atpb = a.transpose() * pb;
    q + a.transpose() * p * a - atpb * atpb.transpose() / s
}

fn max_abs(m: &Matrix4<f64>) -> f64 {
    m.iter().fold(0.0_f64, |acc, v| acc.max(v.abs()))
}

/// The cart-table model `(A, B, C)` for one axis.
fn cart_table(dt: f64, zc: f64, g: f64) -> (Matrix3<f64>, Vector3<f64>, RowVector3<f64>) {
    #[rustfmt::skip]
    let a = Matrix3::new(
        1.0, dt, dt * dt / 2.0,
        0.0, 1.0, dt,
        0.0, 0.0, 1.0,
    );
    let b = Vector3::new(dt * dt * dt / 6.0, dt * dt / 2.0, dt);
    let c = RowVector3::new(1.0, 0.0, -zc / g);
    (a, b, c)
}

impl PreviewGains {
    /// Solves the Riccati equation and builds the gains for `params`.
    pub fn compute(params: &PreviewParams) -> Result<Self, PreviewError> {
        let checks: [(&'static str, f64, bool); 6] = [
            ("dt_s", params.dt_s, params.dt_s > 0.0),
            (
                "com_height_m",
                params.com_height_m,
                params.com_height_m > 0.0,
            ),
            ("window_s", params.window_s, params.window_s >= params.dt_s),
            ("q", params.q, params.q > 0.0),
            ("r", params.r, params.r > 0.0),
            (
                "gravity_m_s2",
                params.gravity_m_s2,
                params.gravity_m_s2 > 0.0,
            ),
        ];
        for (what, value, ok) in checks {
            if !(value.is_finite() && ok) {
                return Err(PreviewError::BadParameter { what, value });
            }
        }
        if !(params.riccati_tolerance.is_finite() && params.riccati_tolerance > 0.0) {
            return Err(PreviewError::BadParameter {
                what: "riccati_tolerance",
                value: params.riccati_tolerance,
            });
        }
        let (a, b, c) = cart_table(params.dt_s, params.com_height_m, params.gravity_m_s2);
        // Augmented system on (e, Δx).
        let ca = c * a;
        let mut at = Matrix4::zeros();
        at[(0, 0)] = 1.0;
        for j in 0..3 {
            at[(0, j + 1)] = ca[j];
            for i in 0..3 {
                at[(i + 1, j + 1)] = a[(i, j)];
            }
        }
        let bt = Vector4::new((c * b)[0], b[0], b[1], b[2]);
        let mut qt = Matrix4::zeros();
        qt[(0, 0)] = params.q;
        let r = params.r;

        let mut p = qt;
        let mut iterations = 0;
        loop {
            let next = riccati_rhs(&at, &bt, &qt, r, &p);
            iterations += 1;
            let change = max_abs(&(next - p));
            p = next;
            if change <= params.riccati_tolerance * max_abs(&p) {
                break;
            }
            if iterations >= params.riccati_max_iterations {
                let residual = max_abs(&(riccati_rhs(&at, &bt, &qt, r, &p) - p)) / max_abs(&p);
                return Err(PreviewError::RiccatiNotConverged {
                    iterations,
                    residual,
                });
            }
        }
        let residual = max_abs(&(riccati_rhs(&at, &bt, &qt, r, &p) - p)) / max_abs(&p);
        // Accept the solution only if it satisfies the equation ten times tighter than the
        // stopping rule could leave it off by a geometric tail (ratio ≥ 0.9 typical here).
        if residual.is_nan() || residual > 10.0 * params.riccati_tolerance {
            return Err(PreviewError::RiccatiNotConverged {
                iterations,
                residual,
            });
        }

        let s = r + bt.dot(&(p * bt));
        let k = (bt.transpose() * p * at) / s; // 1×4: [G_I, G_x]
        let integral = k[0];
        let state = RowVector3::new(k[1], k[2], k[3]);
        let ac = at - bt * k;
        let n = (params.window_s / params.dt_s).round() as usize;
        let mut preview = Vec::with_capacity(n);
        preview.push(-integral);
        let mut x = -(ac.transpose() * p * Vector4::new(1.0, 0.0, 0.0, 0.0));
        for _ in 1..n {
            preview.push(bt.dot(&x) / s);
            x = ac.transpose() * x;
        }
        let mut preview_tail = vec![0.0; preview.len() + 1];
        for j in (0..preview.len()).rev() {
            preview_tail[j] = preview_tail[j + 1] + preview[j];
        }
        Ok(PreviewGains {
            integral,
            state,
            preview,
            preview_tail,
            riccati_iterations: iterations,
            riccati_residual: residual,
            riccati_solution: p,
        })
    }

    /// Number of preview samples `N`.
    pub fn horizon(&self) -> usize {
        self.preview.len()
    }
}

/// State of the CoM along both horizontal axes.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct CartTableState {
    /// CoM position `(x, y)`, m.
    pub com_m: Vector2<f64>,
    /// CoM velocity, m/s.
    pub com_vel_m_s: Vector2<f64>,
    /// CoM acceleration, m/s².
    pub com_acc_m_s2: Vector2<f64>,
    /// Cart-table ZMP `c − (z_c/g) c̈`, m.
    pub zmp_m: Vector2<f64>,
}

/// The preview servo for the two horizontal axes.
#[derive(Clone, Debug, PartialEq)]
pub struct PreviewController {
    params: PreviewParams,
    gains: PreviewGains,
    a: Matrix3<f64>,
    b: Vector3<f64>,
    c: RowVector3<f64>,
    /// Per axis `(c, ċ, c̈)`.
    x: [Vector3<f64>; 2],
    /// Per axis `Σ (p − p_ref)`.
    error_sum: [f64; 2],
}

impl PreviewController {
    /// Builds the controller (solving the Riccati equation) with the CoM at rest at `com_m`.
    pub fn new(params: PreviewParams, com_m: Vector2<f64>) -> Result<Self, PreviewError> {
        let gains = PreviewGains::compute(&params)?;
        let (a, b, c) = cart_table(params.dt_s, params.com_height_m, params.gravity_m_s2);
        let mut ctl = PreviewController {
            params,
            gains,
            a,
            b,
            c,
            x: [Vector3::zeros(); 2],
            error_sum: [0.0; 2],
        };
        ctl.reset(com_m);
        Ok(ctl)
    }

    /// Puts the CoM at rest at `com_m` and clears the integral.
    pub fn reset(&mut self, com_m: Vector2<f64>) {
        self.x = [
            Vector3::new(com_m.x, 0.0, 0.0),
            Vector3::new(com_m.y, 0.0, 0.0),
        ];
        self.error_sum = [0.0; 2];
    }

    /// The gains in use.
    pub fn gains(&self) -> &PreviewGains {
        &self.gains
    }

    /// The parameters in use.
    pub fn params(&self) -> &PreviewParams {
        &self.params
    }

    /// Number of reference samples `step` reads: the current one and `N` ahead.
    pub fn reference_len(&self) -> usize {
        self.gains.horizon() + 1
    }

    /// The current state (before the next `step`).
    pub fn state(&self) -> CartTableState {
        let get = |f: &dyn Fn(&Vector3<f64>) -> f64| Vector2::new(f(&self.x[0]), f(&self.x[1]));
        CartTableState {
            com_m: get(&|x| x[0]),
            com_vel_m_s: get(&|x| x[1]),
            com_acc_m_s2: get(&|x| x[2]),
            zmp_m: get(&|x| (self.c * x)[0]),
        }
    }

    /// Advances one period. `zmp_ref_m[0]` is the reference now, `zmp_ref_m[j]` the one `j`
    /// periods ahead; samples beyond the slice repeat its last one (the plan holds its end).
    /// Returns the state after the period: its `com_m` is the target CoM.
    pub fn step(&mut self, zmp_ref_m: &[Vector2<f64>]) -> Result<CartTableState, PreviewError> {
        let Some(last) = zmp_ref_m.last() else {
            return Err(PreviewError::EmptyReference);
        };
        if let Some(index) = zmp_ref_m
            .iter()
            .position(|v| !(v.x.is_finite() && v.y.is_finite()))
        {
            return Err(PreviewError::NonFiniteReference { index });
        }
        // Preview term Σ G_d(j) p_ref(k+j) for both axes in one pass; samples beyond the slice
        // repeat its last one, so their gains are summed and applied to it.
        let gains = &self.gains.preview;
        let avail = (zmp_ref_m.len() - 1).min(gains.len());
        let (mut px, mut py) = (0.0, 0.0);
        for (g, r) in gains[..avail].iter().zip(&zmp_ref_m[1..=avail]) {
            px += g * r.x;
            py += g * r.y;
        }
        if avail < gains.len() {
            let tail = self.gains.preview_tail[avail];
            px += tail * last.x;
            py += tail * last.y;
        }
        for (axis, preview) in [px, py].into_iter().enumerate() {
            let x = self.x[axis];
            let p = (self.c * x)[0];
            self.error_sum[axis] += p - zmp_ref_m[0][axis];
            let u =
                -self.gains.integral * self.error_sum[axis] - (self.gains.state * x)[0] - preview;
            self.x[axis] = self.a * x + self.b * u;
        }
        Ok(self.state())
    }
}
