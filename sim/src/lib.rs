//! haul-sim: a rapier world with an HRP-2-like humanoid, its sensors and the objects it carries.
//!
//! Object physical parameters (mass, centre of mass, friction) live only in this crate.
//!
//! * Build a [`World`] from a [`WorldConfig`] (URDF path, optional object by catalog name or file,
//!   control period, seed, sensor noise).
//! * Each control period: [`World::step`] with [`JointTargets`] (one target per joint in URDF
//!   order, grasp/release per hand), then [`World::sensors`]: joint angles and velocities, the
//!   four F/T wrenches in their sensor frames, the chest IMU and the gripper flags; everything a
//!   real HRP-2 measures, nothing more.
//! * [`World::object_view`] is what the robot may know of the object (shape, start pose, grasp
//!   points). [`World::ground_truth`] is for tests and metrics only.
//! * [`scenes`]: the benchmark scenes (standing, a box in front, holding 20 kg, pushing 20 kg).
//! * Disturbances: [`World::add_disturbance`] (a push for a while, mass added mid-run) and
//!   [`World::add_obstacle`].
//!
//! Frames, units, signs and joint order are those of `behaviors/src/robot_io.rs` (module doc).

#![warn(missing_docs)]

pub mod config;
pub(crate) mod contacts;
pub(crate) mod convert;
pub mod disturbance;
pub mod error;
pub mod grasp;
pub(crate) mod ground_truth;
pub(crate) mod groups;
pub mod io;
pub mod noise;
pub mod objects;
pub mod robot;
pub mod scenes;
pub(crate) mod step;
pub mod world;

pub use config::{ObjectSource, WorldConfig};
pub use disturbance::{Disturbance, Obstacle};
pub use error::SimError;
pub use grasp::GraspConfig;
pub use io::{
    FloorContact, GripCommand, GroundTruth, ImuReading, JointTargets, ObjectTruth, Sensors, Wrench,
};
pub use noise::{ChannelNoise, Rng, SensorNoise};
pub use objects::{ObjectKinematics, ObjectSpec, Strategy};
pub use robot::{RobotModel, ServoGains};
pub use scenes::{Scene, SceneRun};
pub use world::World;
