//! Grasping: a hand that is commanded to close within reach of a grasp point attaches to the
//! object through a stiff spring-damper (a compliant weld), and slips off above a grip-force
//! limit.
//!
//! Why a spring the sim applies itself, rather than a rapier joint: the wrist sensor must read
//! the exact wrench the object exerts on the hand, and rapier's joint impulses do not give a true
//! torque (issue 5: 0 for rigid-rigid joints, twice the torque with a multibody). The spring's
//! wrench is known exactly because the sim applies it, equal and opposite, to both bodies. While a
//! hand holds, its contacts with the object are switched off by collision groups (a new joint's
//! `contacts_enabled(false)` is ignored under contact recycling, issue 5).

use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use crate::error::SimError;

/// Grasp settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraspConfig {
    /// A grasp attaches only if the hand's grasp frame is within this distance of a grasp point,
    /// m (issue 5: 1 cm).
    pub capture_radius_m: f64,
    /// Above this spring force, N, the hand slips off the object.
    pub grip_force_limit_n: f64,
    /// Translational stiffness, N/m.
    pub stiffness_n_m: f64,
    /// Translational damping, N*s/m.
    pub damping_n_s_m: f64,
    /// Rotational stiffness, N*m/rad.
    pub rot_stiffness_nm_rad: f64,
    /// Rotational damping, N*m*s/rad.
    pub rot_damping_nm_s_rad: f64,
}

impl Default for GraspConfig {
    fn default() -> Self {
        // Stiffness: a 20 kg load (196 N) sags 196 / 1e5 = 2 mm. The damping values are the
        // largest that held a 1.2 kg box at 1 ms: the linear damper acts 0.045 m from the hand's
        // CoM and so also damps its rotation (1000 N*s/m made c*dt/I reach 2 and diverge, measured).
        // Rotation: 500 N*m/rad sags a 20 N*m load (20 kg, 0.1 m off the hand axis) by 0.04 rad
        // per hand. `effective` caps all four below the explicit-integration stability bounds.
        GraspConfig {
            capture_radius_m: 0.01,
            grip_force_limit_n: 150.0,
            stiffness_n_m: 2.0e4,
            damping_n_s_m: 300.0,
            rot_stiffness_nm_rad: 500.0,
            rot_damping_nm_s_rad: 0.3,
        }
    }
}

impl GraspConfig {
    /// Checks that every value is finite and positive.
    pub fn validate(&self) -> Result<(), SimError> {
        let vals = [
            self.capture_radius_m,
            self.grip_force_limit_n,
            self.stiffness_n_m,
            self.damping_n_s_m,
            self.rot_stiffness_nm_rad,
            self.rot_damping_nm_s_rad,
        ];
        if vals.iter().all(|v| v.is_finite() && *v >= 0.0) && self.capture_radius_m > 0.0 {
            Ok(())
        } else {
            Err(SimError::Config {
                message: format!("grasp settings must be finite and non-negative, got {self:?}"),
            })
        }
    }
}

impl GraspConfig {
    /// The gains actually used between a hand and an object for a step of `dt_s`: each is capped
    /// where the explicit spring would stop being well inside its stability bound. With reduced
    /// mass `mu` (hand link and object) and reduced inertia `j`, an explicitly applied
    /// spring-damper needs `k dt^2 / mu < 4` and `c dt / mu < 2`; the caps keep `k dt^2 / mu <= 1`
    /// and `c dt / mu <= 1`, a factor 2-4 of margin (the hand's effective mass along some
    /// directions is below its link mass once the arm joints move with it).
    ///
    /// `object_mass_kg` and `object_min_inertia_kgm2` are the object's share for this spring:
    /// the caller passes the object's mass as felt at the grasp point, `1 / (1/m + r²/I_min)`
    /// with `r` the grasp point's distance from the centre of mass (a force there also turns
    /// the object), and its least inertia, each divided by the number of hands holding it.
    /// Measured before (the whole mass and inertia per spring): a 1.02 kg, 1.48 m tall sweep box
    /// (issue 12, index 36) held by both hands 0.13 m below its centre of mass left the floor,
    /// and in the 7 ms after, with nothing but the springs holding it, the two springs' forces
    /// grew 12-14 % per step from 70 to 168 N, past the 150 N grip limit, and both hands let go:
    /// the explicit damper was past its bound (`c dt / mu` ≈ 2 with the box's share at the
    /// grasp point). While the floor held the box up, its contact kept the system stable.
    pub fn effective(
        &self,
        dt_s: f64,
        hand_mass_kg: f64,
        hand_min_inertia_kgm2: f64,
        object_mass_kg: f64,
        object_min_inertia_kgm2: f64,
    ) -> GraspConfig {
        let mu = hand_mass_kg * object_mass_kg / (hand_mass_kg + object_mass_kg);
        let j = hand_min_inertia_kgm2 * object_min_inertia_kgm2
            / (hand_min_inertia_kgm2 + object_min_inertia_kgm2);
        GraspConfig {
            stiffness_n_m: self.stiffness_n_m.min(mu / (dt_s * dt_s)),
            damping_n_s_m: self.damping_n_s_m.min(mu / dt_s),
            rot_stiffness_nm_rad: self.rot_stiffness_nm_rad.min(j / (dt_s * dt_s)),
            rot_damping_nm_s_rad: self.rot_damping_nm_s_rad.min(j / dt_s),
            ..*self
        }
    }
}

/// An active grasp of one hand.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Hold {
    /// The grasp frame's pose in the object frame when the hand closed: the spring's rest pose.
    pub rest_in_object: Isometry3<f64>,
    /// Name of the grasp candidate that was caught.
    pub point: String,
}

/// Kinematic state of a body point needed by the spring.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FrameState {
    /// Pose of the frame in the world.
    pub pose: Isometry3<f64>,
    /// Linear velocity of the frame origin, m/s.
    pub linvel: Vector3<f64>,
    /// Angular velocity, rad/s.
    pub angvel: Vector3<f64>,
}

/// Wrench the object exerts on the hand through the spring, world frame, torque about the hand's
/// grasp-frame origin: `(force N, torque N*m)`.
pub(crate) fn spring_wrench(
    cfg: &GraspConfig,
    hand: &FrameState,
    anchor: &FrameState,
) -> (Vector3<f64>, Vector3<f64>) {
    let dp = anchor.pose.translation.vector - hand.pose.translation.vector;
    let dv = anchor.linvel - hand.linvel;
    let force = cfg.stiffness_n_m * dp + cfg.damping_n_s_m * dv;
    let err: UnitQuaternion<f64> = anchor.pose.rotation * hand.pose.rotation.inverse();
    let torque = cfg.rot_stiffness_nm_rad * err.scaled_axis()
        + cfg.rot_damping_nm_s_rad * (anchor.angvel - hand.angvel);
    (force, torque)
}
