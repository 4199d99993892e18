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
//! result 6, issue 4: at most 0.2 s), see [`SpoLatency`].

use std::path::{Path, PathBuf};
use std::sync::Arc;

use haul_behaviors::control::controller::{Controller, ControllerConfig};
use haul_behaviors::leaves::VerdictRecord;
use haul_behaviors::leaves::context::{MissionConfig, MissionContext};
use haul_behaviors::model::RobotModel;
use haul_behaviors::object_model::ObjectModel;
use haul_behaviors::registry::register_robot_leaves;
use haul_behaviors::robot_io::Robot;
use haul_engine::{Registry, RegistryError};
use haul_sim::{ObjectSource, ObjectTruth, World as SimWorldState, WorldConfig};
use nalgebra::{Isometry3, Vector3};
use serde_json::{Map, Value, json};

use crate::data::{
    DataRoot, LoadedStrategies, RootSource, list_objects, list_strategies, load_strategies,
    resolve_object,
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

/// A verdict lies about the physics if the object did not move so: the thresholds below say
/// when it did, from ground truth. Each sits well above what the sim shows of an object at rest
/// and well below what the probes need to decide, so the event time is the onset of the motion,
/// not the noise floor nor the verdict's own threshold. At rest under the grasp (measured on
/// the garbage box and the drawer, the seconds before each probe): the floor reaction jitters
/// by 0.05 % of its value, the pose by under 1 µm and 1e-6 rad (rapier's resting penetration
/// is a steady 30-50 µm).
///
/// Lifted (the paper's "saturation", Sec. III-C): the floor reaction on the object, averaged
/// over [`LIFT_EVENT_WINDOW_S`] from a sample on, fell below this fraction of its value at the
/// probe start (the hands then carry the whole weight; 1 % is 20x the resting jitter and, on the
/// garbage box's ramp, within 10 ms of the reaction reaching zero), or every corner rose
/// [`LIFT_EVENT_M`] since the probe started.
pub const LIFT_EVENT_FLOOR_FRACTION: f64 = 0.01;
/// Window of the floor reaction's average in the lift event, s. An object the pull has tipped
/// onto its far bottom edge rests on that edge's two corners, and the solver's reaction there
/// swings with a 4 ms period: measured on a 2.9 kg sweep box (issue 12), between 0.15 and 3.7 N
/// around a mean of 2.5 N, 0.45 s before the edge let go. One such sample below 1 % of the
/// weight is not the object leaving the floor; a 10 ms mean (the tree tick, and two and a half
/// of those periods) is, within its own length.
pub const LIFT_EVENT_WINDOW_S: f64 = 0.010;
/// Lifted, geometrically: the lowest corner rose more than 1 mm (the lowest corner is the last
/// to leave the floor). A quasi-static lift probe stops at the saturation, so the object has
/// risen only a few tenths of a millimetre at the verdict (measured: 0.18 mm on the garbage box)
/// and the force criterion above comes first; this one covers a lift that jumps.
pub const LIFT_EVENT_M: f64 = 0.001;
/// Tilt onset: the object tipped *forward* (its z axis turned towards +x, the push direction of
/// the tilt/slide probe, as β of eq. 16) more than 0.002 rad beyond the least forward pitch it
/// had since the probe start (0.1°: at the catalog's grasp heights of 0.65-1.0 m, 1.3-2 mm of hand
/// motion, a tenth of the eq. (20) threshold θ_h,th). Signed and from the running minimum, so
/// that an object an earlier probe had tipped, settling back while this one starts, is not a
/// tilt, and its tilt by this probe counts from where it had settled
/// (issue 12: the leaving-floor pull had tipped objects, and their settling counted as the
/// tilt, 3-4 s before the push tipped them).
pub const TILT_EVENT_RAD: f64 = 0.002;
/// Slide onset: the object frame's origin (the centre of its footprint) moved more than 0.5 mm
/// horizontally while the tilt stayed under [`TILT_EVENT_RAD`]. A pure tilt about a bottom edge
/// moves that origin horizontally by only c (1 - cos θ) (c = the origin's distance from the
/// edge, at most 0.33 m in the sweep: 0.7 µm at 0.002 rad), so 0.5 mm is a slide; it is 500
/// times the at-rest jitter. (With 2 mm, the slide verdicts came 15-34 ms *before* the event:
/// the probe sees the hands speed up while the object has moved about a millimetre.) Since the
/// slide is tested at floor level (`trees/strategies/push.yaml`), a slow slide's verdict comes
/// before this mark, on an object moving at 3-5 mm/s (issue 12), so the event is timed back to
/// the motion's onset ([`SLIDE_ONSET_SPEED_M_S`]). A lower mark does not time the onset
/// better: at 0.1 mm, boxes that crept 0.1 mm under the ramping push and slid only later (three
/// of the 500-box sweep) had "events" 0.5-2.3 s before their slides.
pub const SLIDE_EVENT_M: f64 = 0.0005;
/// The slide's onset, timed back from the [`SLIDE_EVENT_M`] mark: the motion that reached it
/// began where the object's horizontal speed last rose to 1 mm/s (over
/// [`SLIDE_ONSET_WINDOW_S`]). At rest the origin jitters by under 1 µm (0.1 mm/s over 10 ms at
/// worst); a creep under the ramping push (three boxes of the sweep crept 0.1 mm over seconds
/// before they slid) stays far below 1 mm/s. Without this, the floor-level slide test's
/// verdicts all came before the 0.5 mm mark (2-32 ms, 129 slides of the 500-box sweep): the
/// mark was 0.1-0.2 s after a slow slide had begun.
pub const SLIDE_ONSET_SPEED_M_S: f64 = 0.001;
/// Window of the speed in [`SLIDE_ONSET_SPEED_M_S`], s.
pub const SLIDE_ONSET_WINDOW_S: f64 = 0.010;

/// One ground-truth sample of the object (world frame, robot_io axes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectSample {
    /// Sim time, s.
    pub time_s: f64,
    /// Object frame origin, m.
    pub origin_m: Vector3<f64>,
    /// The object's z axis in the world.
    pub up: Vector3<f64>,
    /// Lowest z of any box corner, m.
    pub lowest_corner_z_m: f64,
    /// Normal force of the floor on the object, N.
    pub floor_normal_force_n: f64,
}

impl ObjectSample {
    /// The object's pitch towards +x (the robot's forward at the start), rad: positive when its
    /// top leans away from the robot, the sign of β (eq. 16).
    pub fn forward_pitch_rad(&self) -> f64 {
        self.up.x.atan2(self.up.z)
    }

    fn from_truth(time_s: f64, o: &ObjectTruth) -> Self {
        ObjectSample {
            time_s,
            origin_m: o.pose.translation.vector,
            up: o.pose.rotation * Vector3::z(),
            lowest_corner_z_m: o.lowest_corner_z_m,
            floor_normal_force_n: o.floor.normal_force_n,
        }
    }
}

/// The physical event an SPO verdict claims.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PhysicalEvent {
    /// The object left the floor (verdict `lifted`; the reaction force saturates then).
    Lift,
    /// The object started to tilt (verdict `tilt`).
    Tilt,
    /// The object started to slide (verdict `slide`).
    Slide,
}

impl PhysicalEvent {
    /// The event a verdict label names; `None` for `still` (nothing happened) and for labels
    /// of other probes.
    pub fn for_verdict(verdict: &str) -> Option<Self> {
        match verdict {
            "lifted" => Some(PhysicalEvent::Lift),
            "tilt" => Some(PhysicalEvent::Tilt),
            "slide" => Some(PhysicalEvent::Slide),
            _ => None,
        }
    }

    /// Its name in the summary and the trace.
    pub fn name(self) -> &'static str {
        match self {
            PhysicalEvent::Lift => "lift",
            PhysicalEvent::Tilt => "tilt",
            PhysicalEvent::Slide => "slide",
        }
    }

    /// Whether `ahead[0]` shows this event relative to `s0`, the sample at the probe start, given
    /// the least forward pitch since then, `min_pitch_rad` (see [`TILT_EVENT_RAD`]). `ahead` is
    /// the record from that sample on (the lift event averages the floor reaction over
    /// [`LIFT_EVENT_WINDOW_S`] of it).
    fn seen(self, s0: &ObjectSample, ahead: &[ObjectSample], min_pitch_rad: f64) -> bool {
        let s = &ahead[0];
        let tilt_rad = s.forward_pitch_rad() - min_pitch_rad;
        match self {
            PhysicalEvent::Lift => {
                let window = ahead
                    .iter()
                    .take_while(|a| a.time_s < s.time_s + LIFT_EVENT_WINDOW_S - 1e-9);
                let (sum_n, count) = window.fold((0.0, 0usize), |(sum, n), a| {
                    (sum + a.floor_normal_force_n, n + 1)
                });
                let mean_n = sum_n / count.max(1) as f64;
                // Only a whole window counts (the record, cut at the next probe's start, may
                // end inside it).
                let whole = ahead
                    .last()
                    .is_some_and(|a| a.time_s >= s.time_s + LIFT_EVENT_WINDOW_S - 1e-9);
                whole && mean_n < LIFT_EVENT_FLOOR_FRACTION * s0.floor_normal_force_n
                    || s.lowest_corner_z_m - s0.lowest_corner_z_m > LIFT_EVENT_M
            }
            PhysicalEvent::Tilt => tilt_rad > TILT_EVENT_RAD,
            PhysicalEvent::Slide => {
                let d = s.origin_m - s0.origin_m;
                d.x.hypot(d.y) > SLIDE_EVENT_M && tilt_rad <= TILT_EVENT_RAD
            }
        }
    }
}

/// An SPO verdict timed against the ground truth.
#[derive(Clone, Debug, PartialEq)]
pub struct SpoLatency {
    /// The verdict as the leaf recorded it.
    pub verdict: VerdictRecord,
    /// The event the verdict names (`None` for `still`).
    pub event: Option<PhysicalEvent>,
    /// Sim time of the first sample after the probe start that shows the event, s; `None` if
    /// there is no event to look for or the object never moved so before the next probe.
    pub event_s: Option<f64>,
    /// `verdict.time_s - event_s`, s (negative: the verdict came before the physics).
    pub latency_s: Option<f64>,
}

impl SpoLatency {
    /// The summary entry: probe, verdict, start_s, time_s, event, event_s, latency_s, values.
    pub fn to_json(&self) -> Value {
        let v = &self.verdict;
        let values: Map<String, Value> = v
            .values
            .iter()
            .map(|(k, x)| (k.clone(), json!(x)))
            .collect();
        json!({
            "probe": v.probe,
            "verdict": v.verdict,
            "start_s": v.start_s,
            "time_s": v.time_s,
            "event": self.event.map(PhysicalEvent::name),
            "event_s": self.event_s,
            "latency_s": self.latency_s,
            "values": values,
        })
    }
}

/// Times every verdict against `samples` (ascending in time). A verdict's event is looked for
/// from its probe's start up to the next verdict's probe start (or the end of the record).
pub fn spo_latencies(verdicts: &[VerdictRecord], samples: &[ObjectSample]) -> Vec<SpoLatency> {
    verdicts
        .iter()
        .enumerate()
        .map(|(i, v)| {
            let event = PhysicalEvent::for_verdict(&v.verdict);
            let end_s = verdicts.get(i + 1).map_or(f64::INFINITY, |n| n.start_s);
            let event_s = event.and_then(|e| {
                // The sample at the probe start is the reference (1e-9 s: times are sums of the
                // 1 ms period, the start a multiple of the 10 ms tick).
                let from = samples.partition_point(|s| s.time_s < v.start_s - 1e-9);
                let s0 = samples.get(from)?;
                let upto = samples
                    .partition_point(|s| s.time_s < end_s - 1e-9)
                    .max(from);
                let record = &samples[from..upto];
                let mut min_pitch_rad = f64::INFINITY;
                let seen = (0..record.len()).find(|&i| {
                    min_pitch_rad = min_pitch_rad.min(record[i].forward_pitch_rad());
                    e.seen(s0, &record[i..], min_pitch_rad)
                })?;
                let onset = match e {
                    PhysicalEvent::Slide => slide_onset(record, seen),
                    _ => seen,
                };
                Some(record[onset].time_s)
            });
            SpoLatency {
                verdict: v.clone(),
                event,
                event_s,
                latency_s: event_s.map(|t| v.time_s - t),
            }
        })
        .collect()
}

/// The start of the motion that carried the object past [`SLIDE_EVENT_M`] at `record[seen]`:
/// the earliest sample from which on, up to `seen`, the object's horizontal speed over the last
/// [`SLIDE_ONSET_WINDOW_S`] stayed at or above [`SLIDE_ONSET_SPEED_M_S`]; `seen` itself when it
/// was slower there (a creep past the mark).
fn slide_onset(record: &[ObjectSample], seen: usize) -> usize {
    let speed_m_s = |k: usize| {
        let t = record[k].time_s - SLIDE_ONSET_WINDOW_S + 1e-9;
        let j = record[..k].partition_point(|s| s.time_s < t);
        let dt = record[k].time_s - record[j].time_s;
        let d = record[k].origin_m - record[j].origin_m;
        if dt > 0.0 { d.x.hypot(d.y) / dt } else { 0.0 }
    };
    let mut onset = seen;
    while onset > 0 && speed_m_s(onset) >= SLIDE_ONSET_SPEED_M_S {
        onset -= 1;
    }
    if onset == seen { seen } else { onset + 1 }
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
