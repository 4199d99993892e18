//! The robot's own model, from its URDF: kinematics, Jacobians, centre of mass, gravity torques
//! and base-state estimation.
//!
//! * [`RobotModel`]: the parsed tree (joints in URDF document order, links in topological order),
//!   limits, masses, frame lookup by name.
//! * [`KinematicState`]: floating-base forward kinematics of one configuration, frame Jacobians,
//!   CoM and its Jacobian (velocity convention in [`kinematic_state`]).
//! * [`gravity_torques()`]: `tau0` for eqs. (23)-(25).
//! * [`BaseEstimator`]: base pose from IMU + encoders + feet assumed flat where they stand.
//!
//! Frames, units and signs follow [`crate::robot_io`].

pub mod base_estimator;
pub mod error;
pub mod gravity_torques;
pub mod kinematic_state;
pub mod robot_model;

pub use base_estimator::BaseEstimator;
pub use error::ModelError;
pub use gravity_torques::{GRAVITY_M_S2, gravity_torques};
pub use kinematic_state::{KinematicState, integrate_base};
pub use robot_model::{FrameId, JointInfo, JointKind, RobotModel};
