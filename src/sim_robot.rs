//! The adapter between the simulator and the robot interface the controllers use.
//!
//! Only this package sees both `haul-sim` and `haul-behaviors`. It copies what an HRP-2 could
//! measure from [`haul_sim::Sensors`] into a [`SensorFrame`] and passes commands back; the
//! object's physical parameters have no field to travel in.

use haul_behaviors::object_model::{
    GraspPair, KinematicSpec, ObjectModel, ObjectModelError, PoseSpec, ShapeBox,
};
use haul_behaviors::robot_io::{
    GripRequest, ImuReading, JointCommand, Robot, RobotError, SensorFrame, Wrench,
};
use haul_sim::{GripCommand, JointTargets, World};

/// The simulated robot behind the [`Robot`] interface.
pub struct SimRobot {
    world: World,
    targets: JointTargets,
}

impl SimRobot {
    /// Wraps a world.
    pub fn new(world: World) -> Self {
        SimRobot {
            world,
            targets: JointTargets::default(),
        }
    }

    /// The world, for ground truth, disturbances and metrics (never for controllers).
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The world, mutably (scripted disturbances).
    pub fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    /// What the robot may know of the object: its kinematic part only (shape, start pose,
    /// grasp candidates), validated as the robot's own model.
    pub fn object_model(&self) -> Option<Result<ObjectModel, ObjectModelError>> {
        let k = self.world.object_view()?;
        let (roll, pitch, yaw) = k.start_pose.rotation.euler_angles();
        let spec = KinematicSpec {
            pose: PoseSpec {
                xyz: k.start_pose.translation.vector.into(),
                rpy: [roll, pitch, yaw],
            },
            boxes: k
                .boxes
                .iter()
                .map(|b| ShapeBox {
                    size: b.size_m.into(),
                    center: b.center_m.into(),
                })
                .collect(),
            grasp_points: k
                .grasp_points
                .iter()
                .map(|g| GraspPair {
                    name: g.name.clone(),
                    left: g.left_m.into(),
                    right: g.right_m.into(),
                })
                .collect(),
        };
        Some(ObjectModel::from_spec(&k.name, &spec, &k.name))
    }
}

fn wrench(w: &haul_sim::Wrench) -> Wrench {
    Wrench {
        force: w.force_n,
        torque: w.torque_nm,
    }
}

fn grip(r: GripRequest) -> GripCommand {
    match r {
        GripRequest::Keep => GripCommand::Keep,
        GripRequest::Grasp => GripCommand::Grasp,
        GripRequest::Release => GripCommand::Release,
    }
}

impl Robot for SimRobot {
    fn joint_names(&self) -> Vec<String> {
        self.world.joint_names()
    }

    fn read(&mut self) -> SensorFrame {
        let s = self.world.sensors();
        SensorFrame {
            time_s: s.time_s,
            q: s.q_rad,
            dq: s.dq_rad_s,
            wrist: [wrench(&s.wrist[0]), wrench(&s.wrist[1])],
            ankle: [wrench(&s.ankle[0]), wrench(&s.ankle[1])],
            imu: ImuReading {
                orientation: s.imu.orientation,
                gyro_rad_s: s.imu.gyro_rad_s,
                accel_m_s2: s.imu.accel_m_s2,
            },
            holding: s.holding,
        }
    }

    fn control_period_s(&self) -> f64 {
        self.world.control_period_s()
    }

    fn command_and_step(&mut self, cmd: &JointCommand) -> Result<(), RobotError> {
        self.targets.q_rad.clone_from(&cmd.q_target);
        self.targets.grip = [grip(cmd.grip[0]), grip(cmd.grip[1])];
        self.world
            .step(&self.targets)
            .map_err(|e| RobotError(e.to_string()))
    }
}
