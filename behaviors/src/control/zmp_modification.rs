//! ZMP modification, eq. (28): where the ZMP lies under given hand wrenches, and where the CoM
//! must go so that the ZMP stays at its reference.
//!
//! # Derivation and sign
//! Take the robot as a point mass `M` at the CoM `(x_g, y_g, z_g)` with `z̈_g = 0` and no
//! angular momentum about the CoM (the cart-table model of preview control). External forces on
//! the robot: gravity, the floor reaction acting at the ZMP `p = (p_x, p_y, 0)` with no
//! horizontal moment there (the definition of the ZMP), and at each hand point `x_h` the wrench
//! `(F_h, τ_h)` the object exerts **on the robot**. Moment balance about `p`, y component
//! (`(r × F)_y = r_z F_x − r_x F_z`):
//!
//! `M z_g ẍ_g = M g (x_g − p_x) + Σ_h [z_h F_hx − (x_h − p_x) F_hz + τ_hy]`,
//!
//! so `p_x = [M g x_g − M z_g ẍ_g + Σ_h (z_h F_hx − x_h F_hz + τ_hy)] / (M g − Σ_h F_hz)`,
//! which is eq. (28) letter for letter. About x (`(r × F)_x = r_y F_z − r_z F_y`) the same steps
//! give `p_y = [M g y_g − M z_g ÿ_g + Σ_h (z_h F_hy − y_h F_hz − τ_hx)] / (M g − Σ_h F_hz)`.
//!
//! Hence eq. (28) holds with `f_h` = the force the object exerts on the hand, which is exactly
//! the sign of [`crate::robot_io`]'s readings and targets: **this service uses `f_trg` as it is,
//! it does not negate** (`robot_io` records this). Read with the hand's force on the object
//! instead, the load-in-front case below would move the ZMP backwards, which is wrong.
//! Checks: a 2.5 kg load held in front pulls the hand down, `F_hz = −24.5 N`, the numerator gains
//! `+x_h · 24.5`, the ZMP moves forward, so the CoM must move back; pushing a wall forward, the
//! wall pushes the hands back (`F_hx < 0`), the ZMP moves back (weight goes to the heels), so the
//! CoM must move **forward** (the robot leans into the push).
//!
//! # Composition with preview control
//! Write `N = Σ_h (z_h F_hx − x_h F_hz + τ_hy)` and `F_z = Σ_h F_hz`. The cart-table ZMP that the
//! preview controller tracks is `p_ct = x_g − (z_g/g) ẍ_g`, and eq. (28) reads
//! `p_x (M g − F_z) = M g p_ct + N`. So the full ZMP equals the reference `p_ref` exactly when
//! `p_ct = p_ref − (N + p_ref F_z)/(M g)`: this is the *modified ZMP reference*
//! ([`ZmpModifier::modified_zmp_reference`]) fed to preview control, sample by sample over the
//! preview window (with the current target wrenches held over the window, since future targets
//! are not known). Statically (`ẍ_g = 0`) `p_ct = x_g`, which is [`ZmpModifier::static_com`].
//!
//! All positions are in the world frame of [`crate::robot_io`], with the floor at `z = 0`.

use std::fmt;

use nalgebra::{Vector2, Vector3};

use crate::robot_io::Wrench;

/// Standard gravity, m/s², used by every control service of this project (ZMP modification,
/// preview control, force limits). `robot_io`'s IMU doc rounds it to 9.81 for readability only.
pub const GRAVITY_M_S2: f64 = 9.80665;

/// A wrench at a hand: where it acts and what the object exerts on the robot there.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct HandWrench {
    /// Hand point in the world frame, m (`z` above the floor).
    pub point_m: Vector3<f64>,
    /// Wrench the object exerts on the hand, world frame, torque about `point_m`
    /// (the sign of [`crate::robot_io::Wrench`]).
    pub wrench: Wrench,
}

/// Why the ZMP could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum ZmpError {
    /// The robot mass or gravity is not finite and positive.
    BadParameter {
        /// Parameter name.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// An input is not finite.
    NonFiniteInput {
        /// Which input.
        what: &'static str,
    },
    /// `M g − Σ f_hz ≤ 0`: the hands would carry the robot's whole weight and the floor nothing,
    /// so no ZMP exists.
    NoFloorLoad {
        /// `M g − Σ f_hz`, N.
        floor_load_n: f64,
    },
}

impl fmt::Display for ZmpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ZmpError::BadParameter { what, value } => {
                write!(
                    f,
                    "zmp modification: {what} = {value} must be finite and positive"
                )
            }
            ZmpError::NonFiniteInput { what } => {
                write!(f, "zmp modification: input {what} is not finite")
            }
            ZmpError::NoFloorLoad { floor_load_n } => write!(
                f,
                "zmp modification: floor load M g - sum f_hz = {floor_load_n} N is not positive; \
                 the hand forces would lift the robot"
            ),
        }
    }
}

impl std::error::Error for ZmpError {}

/// Eq. (28) for a robot of known own mass (from its URDF); no object parameter enters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZmpModifier {
    robot_mass_kg: f64,
    gravity_m_s2: f64,
}

/// Sums of the hand terms: `(N_y, N_x, F_z)` with `N_y = Σ (z F_x − x F_z + τ_y)` and
/// `N_x = Σ (z F_y − y F_z − τ_x)`.
fn hand_terms(hands: &[HandWrench]) -> Result<(f64, f64, f64), ZmpError> {
    let (mut ny, mut nx, mut fz) = (0.0, 0.0, 0.0);
    for h in hands {
        let (p, f, t) = (h.point_m, h.wrench.force, h.wrench.torque);
        if !(p.iter().chain(f.iter()).chain(t.iter())).all(|v| v.is_finite()) {
            return Err(ZmpError::NonFiniteInput {
                what: "hand wrench",
            });
        }
        ny += p.z * f.x - p.x * f.z + t.y;
        nx += p.z * f.y - p.y * f.z - t.x;
        fz += f.z;
    }
    Ok((ny, nx, fz))
}

impl ZmpModifier {
    /// A modifier for a robot of `robot_mass_kg` under [`GRAVITY_M_S2`].
    pub fn new(robot_mass_kg: f64) -> Result<Self, ZmpError> {
        Self::with_gravity(robot_mass_kg, GRAVITY_M_S2)
    }

    /// A modifier with an explicit gravity, m/s².
    pub fn with_gravity(robot_mass_kg: f64, gravity_m_s2: f64) -> Result<Self, ZmpError> {
        if !(robot_mass_kg.is_finite() && robot_mass_kg > 0.0) {
            return Err(ZmpError::BadParameter {
                what: "robot mass (kg)",
                value: robot_mass_kg,
            });
        }
        if !(gravity_m_s2.is_finite() && gravity_m_s2 > 0.0) {
            return Err(ZmpError::BadParameter {
                what: "gravity (m/s^2)",
                value: gravity_m_s2,
            });
        }
        Ok(ZmpModifier {
            robot_mass_kg,
            gravity_m_s2,
        })
    }

    /// The robot's mass, kg.
    pub fn robot_mass_kg(&self) -> f64 {
        self.robot_mass_kg
    }

    /// Eq. (28) forward: the ZMP `(p_x, p_y)`, m, for the CoM `com_m`, its horizontal
    /// acceleration `com_acc_m_s2` and the hand wrenches.
    pub fn zmp(
        &self,
        com_m: &Vector3<f64>,
        com_acc_m_s2: &Vector2<f64>,
        hands: &[HandWrench],
    ) -> Result<Vector2<f64>, ZmpError> {
        if !com_m
            .iter()
            .chain(com_acc_m_s2.iter())
            .all(|v| v.is_finite())
        {
            return Err(ZmpError::NonFiniteInput { what: "CoM" });
        }
        let (ny, nx, fz) = hand_terms(hands)?;
        let mg = self.robot_mass_kg * self.gravity_m_s2;
        let load = mg - fz;
        if load <= 0.0 {
            return Err(ZmpError::NoFloorLoad { floor_load_n: load });
        }
        let m = self.robot_mass_kg;
        // eq. (28), x; and its y counterpart.
        let px = (mg * com_m.x - m * com_m.z * com_acc_m_s2.x + ny) / load;
        let py = (mg * com_m.y - m * com_m.z * com_acc_m_s2.y + nx) / load;
        Ok(Vector2::new(px, py))
    }

    /// The modified ZMP reference for the cart-table model: `p_ref − (N + p_ref F_z)/(M g)` per
    /// axis (module doc). Preview control tracking it puts the full ZMP of eq. (28) on `p_ref`.
    pub fn modified_zmp_reference(
        &self,
        zmp_ref_m: &Vector2<f64>,
        hands: &[HandWrench],
    ) -> Result<Vector2<f64>, ZmpError> {
        if !zmp_ref_m.iter().all(|v| v.is_finite()) {
            return Err(ZmpError::NonFiniteInput {
                what: "ZMP reference",
            });
        }
        let (ny, nx, fz) = hand_terms(hands)?;
        let mg = self.robot_mass_kg * self.gravity_m_s2;
        if mg - fz <= 0.0 {
            return Err(ZmpError::NoFloorLoad {
                floor_load_n: mg - fz,
            });
        }
        Ok(Vector2::new(
            zmp_ref_m.x - (ny + zmp_ref_m.x * fz) / mg,
            zmp_ref_m.y - (nx + zmp_ref_m.y * fz) / mg,
        ))
    }

    /// Eq. (28) solved for the CoM at rest (`ẍ_g = 0`): the horizontal CoM, m, that keeps the
    /// ZMP at `zmp_ref_m` under the hand wrenches. Equal to the modified ZMP reference.
    pub fn static_com(
        &self,
        zmp_ref_m: &Vector2<f64>,
        hands: &[HandWrench],
    ) -> Result<Vector2<f64>, ZmpError> {
        self.modified_zmp_reference(zmp_ref_m, hands)
    }
}
