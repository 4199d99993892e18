//! Disturbances a test can script: a push on the object or on a robot link for a while, mass
//! added mid-run, and obstacle boxes.

use nalgebra::{Isometry3, Vector3};

use crate::error::SimError;

/// A scripted disturbance of the object.
#[derive(Clone, Debug, PartialEq)]
pub enum Disturbance {
    /// An external force on the object during `[start_s, start_s + duration_s)` (a person
    /// interfering, Fig. 16 (13)-(14)).
    ObjectForce {
        /// Start time, s.
        start_s: f64,
        /// Duration, s.
        duration_s: f64,
        /// Force, world frame, N.
        force_n: Vector3<f64>,
        /// Application point, object frame, m.
        point_object_m: Vector3<f64>,
    },
    /// An external force on a robot link during `[start_s, start_s + duration_s)`, applied at
    /// the link's centre of mass (a shove on the waist while walking).
    RobotForce {
        /// Start time, s.
        start_s: f64,
        /// Duration, s.
        duration_s: f64,
        /// Force, world frame, N.
        force_n: Vector3<f64>,
        /// The URDF link pushed (e.g. `BODY`, the waist).
        link: String,
    },
    /// A point mass fixed to the object from time `at_s` on (the 8 kg weight of Fig. 16 (15)).
    AddMass {
        /// When the mass appears, s.
        at_s: f64,
        /// Added mass, kg.
        mass_kg: f64,
        /// Where it sits, object frame, m.
        point_object_m: Vector3<f64>,
    },
}

impl Disturbance {
    /// Checks the numbers.
    pub fn validate(&self) -> Result<(), SimError> {
        let fin = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
        let ok = match self {
            Disturbance::ObjectForce {
                start_s,
                duration_s,
                force_n,
                point_object_m,
            } => {
                start_s.is_finite()
                    && duration_s.is_finite()
                    && *duration_s >= 0.0
                    && fin(force_n)
                    && fin(point_object_m)
            }
            Disturbance::RobotForce {
                start_s,
                duration_s,
                force_n,
                ..
            } => {
                start_s.is_finite() && duration_s.is_finite() && *duration_s >= 0.0 && fin(force_n)
            }
            Disturbance::AddMass {
                at_s,
                mass_kg,
                point_object_m,
            } => at_s.is_finite() && mass_kg.is_finite() && *mass_kg > 0.0 && fin(point_object_m),
        };
        if ok {
            Ok(())
        } else {
            Err(SimError::Input {
                message: format!("bad disturbance {self:?}"),
            })
        }
    }
}

/// A fixed box in the world (an obstacle in the object's path).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Obstacle {
    /// Box centre pose in the world.
    pub pose: Isometry3<f64>,
    /// Full sizes, m.
    pub size_m: Vector3<f64>,
    /// Friction coefficient against whatever touches it.
    pub friction: f64,
}
