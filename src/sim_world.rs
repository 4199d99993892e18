//! The simulated world behind `bt-run --object`: the rapier sim, the controller and the robot
//! leaves, wired as the runner's [`World`] / [`WorldHook`].
//!
//! Between two ticks of the tree the world runs whole control periods: read the sensors, run
//! every controller service ([`MissionContext::control_period`]), command the robot, step the
//! physics. The tree's leaves see only the [`MissionContext`]; the object's physics stays in
//! `haul-sim`.
//!
//! The world also keeps what the leaves must not see: the object's ground-truth motion every
//! control period ([`ObjectSample`]). From it the summary reports, for every SPO verdict, when the
//! physical event the verdict names happened and how long after it the verdict came (paper
//! result 6, issue 4: at most 0.2 s), see [`SpoLatency`] (in [`crate::physical_event`], re-exported
//! here).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use haul_behaviors::control::controller::{Controller, ControllerConfig};
use haul_behaviors::control::gait::ZmpFeedbackParams;
use haul_behaviors::leaves::context::{MissionConfig, MissionContext};
use haul_behaviors::model::RobotModel;
use haul_behaviors::object_model::ObjectModel;
use haul_behaviors::registry::register_robot_leaves;
use haul_behaviors::robot_io::Robot;
use haul_engine::{Registry, RegistryError};
use haul_sim::{ObjectSource, ObjectTruth, World as SimWorldState, WorldConfig};
use nalgebra::Isometry3;
use serde_json::{Map, Value, json};

use crate::data::{
    DataRoot, LoadedStrategies, RootSource, list_objects, list_strategies, load_strategies,
    resolve_object,
};
pub use crate::physical_event::{
    LIFT_EVENT_FLOOR_FRACTION, LIFT_EVENT_M, LIFT_EVENT_WINDOW_S, ObjectSample, PhysicalEvent,
    SLIDE_EVENT_M, SLIDE_ONSET_SPEED_M_S, SLIDE_ONSET_WINDOW_S, SpoLatency, TILT_EVENT_RAD,
    TILT_ONSET_RATE_RAD_S, TILT_ONSET_WINDOW_S, TILT_REST_RATE_RAD_S, TILT_REST_S, spo_latencies,
};
use crate::sim_robot::SimRobot;
use crate::world::{World, WorldHook};

/// Builds simulated worlds for robot trees, from a haul data root at `root` (where `robots/`
/// and `objects/` are) and a strategy folder (by default `root/trees/strategies/`).
#[derive(Clone, Debug)]
pub struct SimHook {
    root: PathBuf,
    root_source: Option<RootSource>,
    strategies_dir: PathBuf,
    noise: bool,
    zmp_feedback: Option<ZmpFeedbackParams>,
    plan_ahead_s: Option<f64>,
    feet_on_estimate: Option<bool>,
}

impl SimHook {
    /// A hook for the data root at `root`, with exact sensors and the strategies of
    /// `root/trees/strategies/`.
    pub fn new(root: impl Into<PathBuf>) -> Self {
        let root = root.into();
        SimHook {
            strategies_dir: root.join("trees/strategies"),
            root,
            root_source: None,
            noise: false,
            zmp_feedback: None,
            plan_ahead_s: None,
            feet_on_estimate: None,
        }
    }

    /// A hook for a data root found by [`crate::data::find_data_root`] (the summary says which
    /// rule found it).
    pub fn for_data_root(root: &DataRoot) -> Self {
        SimHook {
            root_source: Some(root.source),
            ..SimHook::new(&root.dir)
        }
    }

    /// Reads the strategies from `dir` instead (`bt-run --strategies DIR`).
    pub fn with_strategies_dir(mut self, dir: impl Into<PathBuf>) -> Self {
        self.strategies_dir = dir.into();
        self
    }

    /// With `on`, every world it builds has HRP-2-class sensor noise and biases drawn from the
    /// run's seed ([`haul_sim::SensorNoise::hrp2_class`]; `bt-run --noise`).
    pub fn with_noise(mut self, on: bool) -> Self {
        self.noise = on;
        self
    }

    /// Walks with these settings of ZMP feedback on the CoM command (`ZmpFeedbackParams`, on
    /// or off), and/or hands walks to preview control `plan_ahead_s` ahead
    /// (`GaitParams::plan_ahead_s`); `None` keeps the controller's default.
    pub fn with_walking(
        mut self,
        zmp_feedback: Option<ZmpFeedbackParams>,
        plan_ahead_s: Option<f64>,
    ) -> Self {
        self.zmp_feedback = zmp_feedback;
        self.plan_ahead_s = plan_ahead_s;
        self
    }

    /// Stands the IK's feet on the base estimate or on the walk plan
    /// (`ControllerConfig::feet_on_estimate`); `None` keeps the controller's default (off).
    pub fn with_feet_on_estimate(mut self, on: Option<bool>) -> Self {
        self.feet_on_estimate = on;
        self
    }

    /// The data root.
    pub fn root(&self) -> &Path {
        &self.root
    }

    fn objects_dir(&self) -> PathBuf {
        self.root.join("objects")
    }

    /// The strategy folder, loaded (every error names its file).
    pub fn strategies(&self) -> Result<LoadedStrategies, String> {
        load_strategies(&self.strategies_dir)
    }
}

/// The running simulated world.
pub struct SimWorld {
    robot: SimRobot,
    ctx: MissionContext,
    /// The waist's ground-truth pose at t = 0 (`robot_displacement_m`, `robot_yaw_rad`).
    waist_start: Isometry3<f64>,
    object_start: Option<Isometry3<f64>>,
    /// The object's ground truth, one sample per control period from t = 0 (metrics only).
    object_samples: Vec<ObjectSample>,
    /// Highest lowest-corner height over the run, m (`object_max_lift_m`).
    max_lowest_corner_z_m: f64,
    /// The robot description, for the replay's drawn links.
    urdf: PathBuf,
    /// `bt-run --replay`: ground-truth poses and controller signals (drawing only).
    replay: Option<crate::replay::Recorder>,
}

/// `--object` names a catalog entry (`drawer`) or, when it looks like a path, an object file.
fn object_source(object: &str) -> ObjectSource {
    if object.ends_with(".yaml") || object.contains('/') {
        ObjectSource::File(PathBuf::from(object))
    } else {
        ObjectSource::Catalog(object.to_string())
    }
}

fn build(hook: &SimHook, object: Option<&str>, seed: u64) -> Result<SimWorld, String> {
    let (root, noise) = (hook.root.as_path(), hook.noise);
    let urdf = root.join("robots/hrp2/hrp2.urdf");
    if !urdf.is_file() {
        return Err(format!(
            "no robot description at {} (give the haul data root with --root DIR or HAUL_ROOT)",
            urdf.display()
        ));
    }
    let mut config = WorldConfig::for_workspace(root);
    config.object = object.map(object_source);
    config.seed = seed;
    if noise {
        config.noise = haul_sim::SensorNoise::hrp2_class(seed);
    }
    let robot = SimRobot::new(SimWorldState::new(config).map_err(|e| e.to_string())?);
    let model = Arc::new(RobotModel::from_urdf_file(&urdf).map_err(|e| e.to_string())?);
    if model.joint_names() != robot.joint_names() {
        return Err("the controller's and the simulator's joint orders differ".into());
    }
    let object_model = match (object, robot.object_model()) {
        (None, _) => ObjectModel::none(),
        (Some(_), Some(m)) => m.map_err(|e| e.to_string())?,
        (Some(object), None) => {
            return Err(format!("object `{object}` gave no kinematic description"));
        }
    };
    let strategies = hook.strategies()?.set;
    let mut control = ControllerConfig {
        dt_s: robot.control_period_s(),
        ..ControllerConfig::default()
    };
    if let Some(params) = hook.zmp_feedback {
        control.zmp_feedback = params;
    }
    if let Some(lead_s) = hook.plan_ahead_s {
        control.gait.plan_ahead_s = lead_s;
    }
    if let Some(on) = hook.feet_on_estimate {
        control.feet_on_estimate = on;
    }
    let controller = Controller::new(model, control).map_err(|e| e.to_string())?;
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
    let truth = robot.world().ground_truth();
    let object_start = truth.object.as_ref().map(|o| o.pose);
    let mut world = SimWorld {
        robot,
        ctx,
        waist_start: truth.waist,
        object_start,
        object_samples: Vec::new(),
        max_lowest_corner_z_m: 0.0,
        urdf,
        replay: None,
    };
    world.observe(truth.time_s, truth.object.as_ref());
    Ok(world)
}

impl WorldHook for SimHook {
    type Ctx = MissionContext;

    /// Registers the robot leaves; their `strategy` inputs take only the names of the
    /// strategy folder's strategies, so a misspelt name is a located load error.
    fn register(&self, registry: &mut Registry<MissionContext>) -> Result<(), RegistryError> {
        register_robot_leaves(registry)?;
        let loaded = self.strategies().map_err(RegistryError)?;
        let names: Vec<&'static str> = loaded
            .names()
            .into_iter()
            .map(|n| &*Box::leak(n.into_boxed_str()))
            .collect();
        registry.restrict_string_inputs("strategy", Box::leak(names.into_boxed_slice()));
        Ok(())
    }

    fn resolve_object(&self, object: &str) -> Result<String, String> {
        let cwd = std::env::current_dir().unwrap_or_default();
        resolve_object(object, &cwd, &self.root, &self.objects_dir()).map(|c| c.to_arg())
    }

    fn list_objects(&self) -> Result<String, String> {
        list_objects(&self.objects_dir())
    }

    fn list_strategies(&self) -> Result<String, String> {
        self.strategies().map(|s| list_strategies(&s))
    }

    fn summary_fields(&self) -> Map<String, Value> {
        let mut m = Map::new();
        m.insert("data_root".into(), json!(self.root.display().to_string()));
        if let Some(s) = self.root_source {
            m.insert("data_root_from".into(), json!(s.describe()));
        }
        m.insert(
            "strategies_dir".into(),
            json!(self.strategies_dir.display().to_string()),
        );
        m
    }

    fn make_world(
        &self,
        object: Option<&str>,
        seed: u64,
    ) -> Result<Box<dyn World<MissionContext>>, String> {
        Ok(Box::new(build(self, object, seed)?))
    }
}

impl SimWorld {
    /// Records the object's ground truth at `time_s` (metrics only, never for the leaves).
    fn observe(&mut self, time_s: f64, object: Option<&ObjectTruth>) {
        if let Some(o) = object {
            self.object_samples
                .push(ObjectSample::from_truth(time_s, o));
            self.max_lowest_corner_z_m = self.max_lowest_corner_z_m.max(o.lowest_corner_z_m);
        }
    }

    /// Every SPO verdict so far, timed against the ground truth.
    pub fn spo_latencies(&self) -> Vec<SpoLatency> {
        spo_latencies(&self.ctx.record.verdicts, &self.object_samples)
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
            let truth = self.robot.world().ground_truth();
            self.observe(truth.time_s, truth.object.as_ref());
            if let Some(r) = self.replay.as_mut() {
                let record = self.ctx.record.samples.last();
                r.observe(
                    self.robot.world(),
                    &truth,
                    self.ctx.controller.state(),
                    record,
                    self.ctx.controller.walk_plan(),
                );
            }
            if truth.fell {
                break;
            }
        }
        Ok(())
    }

    fn fell(&self) -> bool {
        self.robot.world().ground_truth().fell
    }

    /// Ground truth for the summary (metrics, never seen by the leaves): how far the object
    /// moved and turned, how high it was raised (`object_max_lift_m`: the highest lowest-corner
    /// height over the run, so a lift that ends set down still shows), and every SPO verdict
    /// timed against the physical event (`spo`, see [`SpoLatency::to_json`]).
    fn report(&self) -> Map<String, Value> {
        let mut m = Map::new();
        let truth = self.robot.world().ground_truth();
        if let (Some(start), Some(now)) = (self.object_start, truth.object) {
            let d = now.pose.translation.vector - start.translation.vector;
            m.insert("object_displacement_m".into(), json!([d.x, d.y, d.z]));
            let p = now.pose.translation.vector;
            m.insert("object_position_m".into(), json!([p.x, p.y, p.z]));
            m.insert("object_tilt_deg".into(), json!(now.tilt_rad.to_degrees()));
            m.insert(
                "object_lift_m".into(),
                json!(now.lowest_corner_z_m.max(0.0)),
            );
            m.insert(
                "object_max_lift_m".into(),
                json!(self.max_lowest_corner_z_m.max(0.0)),
            );
        }
        let d = truth.waist.translation.vector - self.waist_start.translation.vector;
        m.insert("robot_displacement_m".into(), json!([d.x, d.y, d.z]));
        let yaw = |p: &Isometry3<f64>| {
            let r = p.rotation.to_rotation_matrix();
            r[(1, 0)].atan2(r[(0, 0)])
        };
        let turn = yaw(&truth.waist) - yaw(&self.waist_start);
        let turn =
            (turn + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        m.insert("robot_yaw_rad".into(), json!(turn));
        m.insert("steps".into(), json!(self.ctx.controller.state().steps));
        m.insert(
            "spo".into(),
            Value::Array(
                self.spo_latencies()
                    .iter()
                    .map(SpoLatency::to_json)
                    .collect(),
            ),
        );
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

    /// Records the robot's drawn links (from the URDF), the object's boxes, and from now on a
    /// frame every 20 ms ([`crate::replay::Recorder`]).
    fn start_replay(&mut self) -> Result<(), String> {
        let scene = crate::replay::scene::RobotScene::from_urdf_file(&self.urdf)?;
        let world = self.robot.world();
        let object = world
            .object_view()
            .map_or(Value::Null, crate::replay::scene::object_json);
        let mut r = crate::replay::Recorder::new(scene, object);
        let truth = world.ground_truth();
        r.observe(
            world,
            &truth,
            self.ctx.controller.state(),
            self.ctx.record.samples.last(),
            self.ctx.controller.walk_plan(),
        );
        self.replay = Some(r);
        Ok(())
    }

    /// The recorder's data and the controller's events and the notes as markers.
    fn replay_json(&self) -> Option<Value> {
        let mut v = self.replay.as_ref()?.to_json();
        let markers = crate::replay::world_markers::world_markers(
            &self.ctx.controller.state().events,
            &self.ctx.record.notes,
        );
        v["world_markers"] = Value::Array(markers);
        Some(v)
    }

    /// The paper's Figs. 10, 11 and 15 from the mission record (see [`crate::plot`]).
    fn write_plots(&self, dir: &Path) -> Result<Vec<PathBuf>, String> {
        let path: Vec<(f64, f64)> = self
            .object_samples
            .iter()
            .step_by(10)
            .map(|o| (o.origin_m.x, o.origin_m.y))
            .collect();
        crate::plot::write_mission_plots(&self.ctx.record, &path, dir).map_err(|e| e.to_string())
    }
}
