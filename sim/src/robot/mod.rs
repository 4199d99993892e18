//! The robot: URDF model, rapier build, servos and the half-sitting pose.

pub(crate) mod build;
pub mod model;
pub mod pose;
pub mod reach;
pub mod servo;

pub use model::{CollisionShape, FrameSpec, JointSpec, LinkSpec, Primitive, RobotModel};
pub use pose::{half_sitting, half_sitting_angle, start_base_pose};
pub use servo::ServoGains;
