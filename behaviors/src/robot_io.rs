//! The robot interface: what an HRP-2 itself can measure and command, nothing more.
//!
//! A simulator (through the root package's adapter), a real robot or a ROS 2 bridge implements
//! [`Robot`]. No object mass, centre of mass or friction can cross this boundary: there is no
//! field for them.
//!
//! # Frames, units and signs (stated here once for the whole project)
//!
//! * **Units** are SI everywhere in code: metres, radians, seconds, kilograms, newtons,
//!   newton-metres. Degrees appear only in printed reports.
//! * **World frame**: right-handed, x forward (towards the object), y left, z up. Its origin is
//!   on the floor, midway between the two ankles at the start of a run.
//! * **Robot frames** follow the URDF in `robots/hrp2/hrp2.urdf` (x forward, y left, z up at the
//!   zero pose; every joint frame parallel to the waist `BODY` frame at zero).
//! * **Joint order**: every `Vec` indexed by joint uses the order of the non-fixed joints as they
//!   appear in the URDF file ([`SensorFrame::q`], [`JointCommand::q_target`]). Both sides parse
//!   the same file; the adapter checks that the names agree at start-up.
//! * **Wrenches** are the wrench the *environment exerts on the robot* through the sensor,
//!   expressed in the sensor frame (the URDF link named by [`ForceSensor::frame`]), torque taken
//!   about the sensor origin. So a hand holding a hanging 2.5 kg load reads `f_z = -24.5 N` in a
//!   z-up frame, as hrpsys-base does, and a foot standing on the floor reads `f_z > 0`.
//!   Readings are compensated for the mass of the links distal to the sensor (the hand below the
//!   wrist sensor), as hrpsys-base's force-offset removal does: a free hand reads zero.
//! * **Force targets** (`f_trg` of eqs. (27)-(29)) use the same sign as the readings: the force
//!   the object exerts on the hand. The force the hand exerts on the object is its negative.
//!   Eq. (28) holds letter for letter with this sign (derived in `control::zmp_modification`):
//!   no service negates.
//! * **Gravity** is `control::zmp_modification::GRAVITY_M_S2` (9.80665 m/s^2) for every
//!   controller service.
//! * **IMU** orientation is the chest IMU frame in the world frame; the gyro reads the angular
//!   velocity in the IMU frame (rad/s); the accelerometer reads specific force in the IMU frame
//!   (m/s^2, +9.81 on z when upright and still).

use nalgebra::{UnitQuaternion, Vector3};

/// A robot side. Arrays indexed by side use `[Left, Right]` order, see [`Side::index`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Side {
    /// The robot's left (+y).
    Left,
    /// The robot's right (-y).
    Right,
}

impl Side {
    /// Both sides, in array order.
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];

    /// Index of this side in `[Left, Right]` arrays.
    pub fn index(self) -> usize {
        match self {
            Side::Left => 0,
            Side::Right => 1,
        }
    }

    /// Lower-case name, `"left"` or `"right"`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// A 6-axis force/torque reading or target, in the frame its owner names.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Wrench {
    /// Force, N, exerted by the environment on the robot.
    pub force: Vector3<f64>,
    /// Torque about the frame origin, N*m, exerted by the environment on the robot.
    pub torque: Vector3<f64>,
}

/// Where a force/torque sensor sits: the URDF link (frame) it reports in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForceSensor {
    /// Wrist sensor of one arm; frame `LARM_FT` or `RARM_FT`.
    Wrist(Side),
    /// Ankle (sole) sensor of one leg; frame `LLEG_FT` or `RLEG_FT`.
    Ankle(Side),
}

impl ForceSensor {
    /// The URDF link whose frame this sensor reports in.
    pub fn frame(self) -> &'static str {
        match self {
            ForceSensor::Wrist(Side::Left) => "LARM_FT",
            ForceSensor::Wrist(Side::Right) => "RARM_FT",
            ForceSensor::Ankle(Side::Left) => "LLEG_FT",
            ForceSensor::Ankle(Side::Right) => "RLEG_FT",
        }
    }
}

/// URDF link of the chest IMU frame.
pub const IMU_FRAME: &str = "IMU";

/// URDF link of each hand's grasp frame, `[left, right]`.
pub const GRASP_FRAMES: [&str; 2] = ["LARM_GRASP", "RARM_GRASP"];

/// The chest IMU.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImuReading {
    /// Orientation of the IMU frame in the world frame.
    pub orientation: UnitQuaternion<f64>,
    /// Angular velocity in the IMU frame, rad/s.
    pub gyro_rad_s: Vector3<f64>,
    /// Specific force (acceleration minus gravity) in the IMU frame, m/s^2.
    pub accel_m_s2: Vector3<f64>,
}

impl Default for ImuReading {
    fn default() -> Self {
        ImuReading {
            orientation: UnitQuaternion::identity(),
            gyro_rad_s: Vector3::zeros(),
            accel_m_s2: Vector3::new(0.0, 0.0, 9.81),
        }
    }
}

/// Everything the robot measures in one control period.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct SensorFrame {
    /// Simulation (or robot) time, s. The one clock of a run.
    pub time_s: f64,
    /// Joint angles, rad, in URDF joint order.
    pub q: Vec<f64>,
    /// Joint velocities, rad/s, in URDF joint order.
    pub dq: Vec<f64>,
    /// Wrist force/torque sensors, `[left, right]`, each in its sensor frame.
    pub wrist: [Wrench; 2],
    /// Ankle force/torque sensors, `[left, right]`, each in its sensor frame.
    pub ankle: [Wrench; 2],
    /// Chest IMU.
    pub imu: ImuReading,
    /// Whether each gripper reports that it holds something, `[left, right]` (a gripper's own
    /// closure sensing; it says nothing about the object's physics).
    pub holding: [bool; 2],
}

/// What a hand should do with its gripper this period.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum GripRequest {
    /// Keep the current state.
    #[default]
    Keep,
    /// Close on whatever is at the grasp frame (the robot attaches if within reach of a grasp point).
    Grasp,
    /// Open and let go.
    Release,
}

/// Everything the controller commands in one control period.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct JointCommand {
    /// Target joint angles, rad, in URDF joint order; the robot's servos track them.
    pub q_target: Vec<f64>,
    /// Gripper requests, `[left, right]`.
    pub grip: [GripRequest; 2],
}

/// A robot the controller can drive: the sim (via the root package's adapter) or a real one.
pub trait Robot {
    /// Names of the non-fixed joints, in URDF order: the index space of `q` and `q_target`.
    fn joint_names(&self) -> Vec<String>;
    /// Reads every sensor at the current time.
    fn read(&mut self) -> SensorFrame;
    /// The robot's control period, s: how far [`Robot::command_and_step`] advances time.
    fn control_period_s(&self) -> f64;
    /// Sends joint targets and gripper requests, then advances time by one control period.
    fn command_and_step(&mut self, cmd: &JointCommand) -> Result<(), RobotError>;
}

/// A robot refused a command or could not advance (a sim error, a bridge that went down).
#[derive(Clone, Debug, PartialEq)]
pub struct RobotError(pub String);

impl std::fmt::Display for RobotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "robot: {}", self.0)
    }
}

impl std::error::Error for RobotError {}
