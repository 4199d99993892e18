//! The simulated world behind `bt-run --object`: the rapier sim, the controller and the robot
//! leaves, wired as the runner's [`World`] / [`WorldHook`].
//!
//! Between two ticks of the tree the world runs whole control periods: read the sensors, run
//! every controller service ([`MissionContext::control_period`]), command the robot, step the
//! physics. The tree's leaves see only the [`MissionContext`]; the object's physics stays in
//! `haul-sim`.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use haul_behaviors::control::controller::{Controller, ControllerConfig};
use haul_behaviors::leaves::context::{MissionConfig, MissionContext};
use haul_behaviors::model::RobotModel;
use haul_behaviors::registry::register_robot_leaves;
use haul_behaviors::robot_io::Robot;
use haul_behaviors::strategy::StrategySet;
use haul_engine::{Registry, RegistryError};
use haul_sim::{ObjectSource, World as SimWorldState, WorldConfig};
use nalgebra::Isometry3;
use serde_json::{Map, Value, json};

use crate::sim_robot::SimRobot;
use crate::world::{World, WorldHook};

/// Builds simulated worlds for robot trees, from a haul checkout at `root` (where `robots/`,
/// `objects/` and `trees/strategies/` are).
#[derive(Clone, Debug)]
pub struct SimHook {
    root: PathBuf,
}

impl SimHook {
    /// A hook for the checkout at `root`.
    pub fn new(root: impl Into<PathBuf>) -> Self {
        SimHook { root: root.into() }
    }
}

/// The running simulated world.
pub struct SimWorld {
    robot: SimRobot,
    ctx: MissionContext,
    object_start: Option<Isometry3<f64>>,
}

/// `--object` names a catalog entry (`drawer`) or, when it looks like a path, an object file.
fn object_source(object: &str) -> ObjectSource {
    if object.ends_with(".yaml") || object.contains('/') {
        ObjectSource::File(PathBuf::from(object))
    } else {
        ObjectSource::Catalog(object.to_string())
    }
}

fn build(root: &Path, object: &str, seed: u64) -> Result<SimWorld, String> {
    let urdf = root.join("robots/hrp2/hrp2.urdf");
    if !urdf.is_file() {
        return Err(format!(
            "no robot description at {} (run bt-run from the haul repository root)",
            urdf.display()
        ));
    }
    let mut config = WorldConfig::for_workspace(root);
    config.object = Some(object_source(object));
    config.seed = seed;
    let robot = SimRobot::new(SimWorldState::new(config).map_err(|e| e.to_string())?);
    let model = Arc::new(RobotModel::from_urdf_file(&urdf).map_err(|e| format!("{e:?}"))?);
    if model.joint_names() != robot.joint_names() {
        return Err("the controller's and the simulator's joint orders differ".into());
    }
    let object_model = match robot.object_model() {
        Some(m) => m.map_err(|e| e.to_string())?,
        None => return Err(format!("object `{object}` gave no kinematic description")),
    };
    let strategies =
        StrategySet::load_dir(&root.join("trees/strategies")).map_err(|e| e.to_string())?;
    let controller = Controller::new(
        model,
        ControllerConfig {
            dt_s: robot.control_period_s(),
            ..ControllerConfig::default()
        },
    )
    .map_err(|e| e.to_string())?;
    let mut ctx = MissionContext::new(
        controller,
        object_model,
        strategies,
        MissionConfig::default(),
    )
    .map_err(|e| e.to_string())?;
    // Start the controller on the t = 0 frame (anchoring the feet and the IK where the robot
    // stands) so that the first tick's requests find it running; time does not advance.
    let mut robot = robot;
    let frame = robot.read();
    ctx.control_period(&frame).map_err(|e| e.to_string())?;
    let object_start = robot.world().ground_truth().object.map(|o| o.pose);
    Ok(SimWorld {
        robot,
        ctx,
        object_start,
    })
}

impl WorldHook for SimHook {
    type Ctx = MissionContext;

    fn register(&self, registry: &mut Registry<MissionContext>) -> Result<(), RegistryError> {
        register_robot_leaves(registry)
    }

    fn make_world(
        &self,
        object: Option<&str>,
        seed: u64,
    ) -> Result<Box<dyn World<MissionContext>>, String> {
        let Some(object) = object else {
            return Err("robot trees need --object NAME|PATH (see objects/)".into());
        };
        Ok(Box::new(build(&self.root, object, seed)?))
    }
}

impl World<MissionContext> for SimWorld {
    fn context(&mut self) -> &mut MissionContext {
        &mut self.ctx
    }

    fn advance(&mut self, dt_s: f64) -> Result<(), String> {
        let period = self.robot.control_period_s();
        let n = (dt_s / period).round().max(1.0) as usize;
        for _ in 0..n {
            let frame = self.robot.read();
            let cmd = self.ctx.control_period(&frame).map_err(|e| e.to_string())?;
            self.robot
                .command_and_step(&cmd)
                .map_err(|e| e.to_string())?;
            if self.fell() {
                break;
            }
        }
        Ok(())
    }

    fn fell(&self) -> bool {
        self.robot.world().ground_truth().fell
    }

    /// Ground truth for the summary (metrics, never seen by the leaves): how far the object
    /// moved and turned.
    fn report(&self) -> Map<String, Value> {
        let mut m = Map::new();
        let truth = self.robot.world().ground_truth();
        if let (Some(start), Some(now)) = (self.object_start, truth.object) {
            let d = now.pose.translation.vector - start.translation.vector;
            m.insert("object_displacement_m".into(), json!([d.x, d.y, d.z]));
            m.insert("object_tilt_deg".into(), json!(now.tilt_rad.to_degrees()));
            m.insert(
                "object_lift_m".into(),
                json!(now.lowest_corner_z_m.max(0.0)),
            );
        }
        m.insert(
            "notes".into(),
            json!(
                self.ctx
                    .record
                    .notes
                    .iter()
                    .map(|(t, s)| format!("{t:.2} s: {s}"))
                    .collect::<Vec<_>>()
            ),
        );
        m
    }

    /// The paper's Figs. 10, 11 and 15 from the mission record (see [`crate::plot`]).
    fn write_plots(&self, dir: &Path) -> Result<Vec<PathBuf>, String> {
        crate::plot::write_mission_plots(&self.ctx.record, dir).map_err(|e| e.to_string())
    }
}
