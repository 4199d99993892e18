//! haul-behaviors: the behaviour-tree leaves of haul and the physics-free controller services they
//! share.
//!
//! Everything here sees the robot only through [`robot_io`]: joint encoders, force/torque
//! sensors and the IMU. No object mass, centre of mass or friction appears in any signature; the
//! crate graph enforces it, since this crate does not depend on `haul-sim`.

pub mod control;
pub mod leaves;
pub mod model;
pub mod object_model;
pub mod registry;
pub mod robot_io;
pub mod spo;
pub mod strategy;
