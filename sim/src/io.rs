//! The plain data crossing the sim's robot interface: joint targets and grip commands in, sensor
//! readings out. They mirror `behaviors/src/robot_io.rs` (which this crate cannot depend on);
//! frames, units, signs and joint order are the ones fixed in that module's doc.

use nalgebra::{UnitQuaternion, Vector3};

/// What a gripper should do this period.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum GripCommand {
    /// Keep the current state.
    #[default]
    Keep,
    /// Close: attach to the object if the grasp frame is within reach of a grasp point.
    Grasp,
    /// Open and let go.
    Release,
}

/// Commands for one control period.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct JointTargets {
    /// Target angle of every joint, rad, in URDF order (clamped to the URDF limits).
    pub q_rad: Vec<f64>,
    /// Gripper commands, `[left, right]`.
    pub grip: [GripCommand; 2],
}

/// A 6-axis force/torque reading: what the environment exerts on the robot through the sensor,
/// in the sensor frame, torque about the sensor origin.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Wrench {
    /// Force, N.
    pub force_n: Vector3<f64>,
    /// Torque, N*m.
    pub torque_nm: Vector3<f64>,
}

/// The chest IMU reading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImuReading {
    /// Orientation of the `IMU` frame in the world.
    pub orientation: UnitQuaternion<f64>,
    /// Angular velocity in the IMU frame, rad/s.
    pub gyro_rad_s: Vector3<f64>,
    /// Specific force (acceleration minus gravity) in the IMU frame, m/s^2 (+9.81 on z still).
    pub accel_m_s2: Vector3<f64>,
}

/// Everything the robot measures in one control period, nothing more.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensors {
    /// Simulation time, s.
    pub time_s: f64,
    /// Joint angles, rad, URDF order.
    pub q_rad: Vec<f64>,
    /// Joint velocities, rad/s, URDF order.
    pub dq_rad_s: Vec<f64>,
    /// Wrist sensors `[left, right]` in `LARM_FT` / `RARM_FT`, compensated for the hand's own
    /// mass: they read the wrench the environment exerts on the hand (a free hand reads zero).
    pub wrist: [Wrench; 2],
    /// Ankle sensors `[left, right]` in `LLEG_FT` / `RLEG_FT` (on the soles).
    pub ankle: [Wrench; 2],
    /// Chest IMU.
    pub imu: ImuReading,
    /// Whether each gripper holds something, `[left, right]`.
    pub holding: [bool; 2],
}

/// State of the object's contact with the floor (ground truth).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct FloorContact {
    /// Number of solver contact points between object and floor.
    pub points: usize,
    /// Total normal force of the floor on the object, N.
    pub normal_force_n: f64,
    /// Total friction force of the floor on the object, world frame, N.
    pub friction_force_n: Vector3<f64>,
}

/// Ground truth about the object (tests and metrics only).
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectTruth {
    /// Object frame in the world.
    pub pose: nalgebra::Isometry3<f64>,
    /// Centre-of-mass velocity, m/s.
    pub linvel_m_s: Vector3<f64>,
    /// Angular velocity, rad/s.
    pub angvel_rad_s: Vector3<f64>,
    /// Angle between the object's z axis and the world's, rad.
    pub tilt_rad: f64,
    /// Lowest z of any box corner, m (above 0: lifted clear of the floor).
    pub lowest_corner_z_m: f64,
    /// Contact with the floor.
    pub floor: FloorContact,
    /// Which hands hold it, `[left, right]`.
    pub held: [bool; 2],
}

/// Ground truth for tests and metrics only; never part of the robot interface.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundTruth {
    /// Simulation time, s.
    pub time_s: f64,
    /// Waist (`BODY`) pose in the world.
    pub waist: nalgebra::Isometry3<f64>,
    /// Whole-robot centre of mass, m.
    pub com_m: Vector3<f64>,
    /// ZMP from the robot's floor contact forces, on the floor, m (`None` when airborne).
    pub zmp_m: Option<Vector3<f64>>,
    /// Total floor force on each foot, world frame, `[left, right]`, N.
    pub foot_force_n: [Vector3<f64>; 2],
    /// Whether the robot has fallen (trunk tilt above 30 degrees, or a link other than a foot on
    /// the floor); latched.
    pub fell: bool,
    /// The object, if any.
    pub object: Option<ObjectTruth>,
}
