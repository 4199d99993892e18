//! One object of a sweep: its file written, the mission run in the simulator in this process,
//! and the row of results.

use std::path::{Path, PathBuf};
use std::time::Instant;

use haul_behaviors::leaves::leaving_floor_spo::tip_observation;
use haul_engine::{Loader, Registry};
use serde_json::Value;

use crate::runner::{RunOptions, run};
use crate::sim_world::SimHook;
use crate::sweep::draw::DrawnObject;
use crate::sweep::statics::{Expected, Limits, expected};
use crate::world::WorldHook;

/// What one sweep run needs besides the object.
#[derive(Clone, Debug)]
pub struct RunSpec {
    /// The haul checkout (robots/, trees/strategies/).
    pub root: PathBuf,
    /// The tree: `trees/decide.yaml`, or `trees/carry.yaml` with `--execute`.
    pub tree: PathBuf,
    /// Where object files are written.
    pub objects_dir: PathBuf,
    /// Sensor noise on (`--noise`).
    pub noise: bool,
    /// `--feet-on-estimate`: `None` keeps the controller's default.
    pub feet_on_estimate: Option<bool>,
    /// The sweep's seed (each object's sim seed derives from it and the index).
    pub seed: u64,
    /// Simulation-time cap per object, s.
    pub max_time_s: f64,
    /// With the carry: a goal this far straight ahead of each object's start, m (the tree's
    /// blackboard key `goal`, as `bt-run --goal`); `None` works at arm's reach.
    pub goal_ahead_m: Option<f64>,
    /// The robot limits of the statics.
    pub limits: Limits,
}

/// One row of `sweep.csv`.
#[derive(Clone, Debug)]
pub struct Row {
    /// The object drawn.
    pub object: DrawnObject,
    /// The statics.
    pub expected: Expected,
    /// The decided strategy, or `None` (no strategy: "still everywhere" or an error).
    pub decided: Option<String>,
    /// `success` / `failure`, or `error: ...` if the run could not be made.
    pub status: String,
    /// Whether the robot fell.
    pub fell: bool,
    /// Leaving-floor verdict and its latency after the physical event, s.
    pub lf: (Option<String>, Option<f64>),
    /// Tilt/slide verdict and its latency, s.
    pub ts: (Option<String>, Option<f64>),
    /// The leaving-floor probe's tip observation (`ahead`, `behind`, `left`, `right`, `none`).
    pub tip: Option<String>,
    /// Object displacement, m (ground truth), and its highest lift, m.
    pub displacement_m: [f64; 3],
    /// Highest lowest-corner height over the run, m.
    pub max_lift_m: f64,
    /// Horizontal distance of the object's origin from its goal at the end, m (ground truth);
    /// `None` without a goal.
    pub goal_error_m: Option<f64>,
    /// Footsteps taken.
    pub steps: usize,
    /// Simulated time, s.
    pub sim_time_s: f64,
    /// Wall time of the run, s.
    pub wall_time_s: f64,
}

impl Row {
    /// Whether the decision is what the statics say: the same strategy, or for `still` a
    /// clean failure (no strategy, no fall).
    pub fn agree(&self) -> bool {
        match self.expected.strategy {
            "still" => self.decided.is_none() && self.status == "failure" && !self.fell,
            s => self.decided.as_deref() == Some(s),
        }
    }
}

fn verdict_of(spo: &[Value], probe: &str) -> (Option<String>, Option<f64>) {
    spo.iter()
        .rev()
        .find(|e| e["probe"] == probe)
        .map_or((None, None), |e| {
            (
                e["verdict"].as_str().map(str::to_string),
                e["latency_s"].as_f64(),
            )
        })
}

/// Runs `object`: writes its file, runs the tree against the simulator, returns the row.
/// Errors of the run itself land in `status` (a sweep goes on).
pub fn run_object(spec: &RunSpec, object: &DrawnObject) -> Row {
    let ex = expected(
        object.mass_kg,
        object.friction,
        object.depth_m,
        object.com_offset_m[0],
        object.grasp_height_m,
        &spec.limits,
    );
    let wall = Instant::now();
    let mut row = Row {
        object: object.clone(),
        expected: ex.clone(),
        decided: None,
        status: String::new(),
        fell: false,
        lf: (None, None),
        ts: (None, None),
        tip: None,
        displacement_m: [0.0; 3],
        max_lift_m: 0.0,
        goal_error_m: None,
        steps: 0,
        sim_time_s: 0.0,
        wall_time_s: 0.0,
    };
    if let Err(e) = run_into(spec, object, ex.strategy, &mut row) {
        row.status = format!("error: {e}");
    }
    row.wall_time_s = wall.elapsed().as_secs_f64();
    row
}

fn run_into(
    spec: &RunSpec,
    object: &DrawnObject,
    expected: &str,
    row: &mut Row,
) -> Result<(), String> {
    let path = spec.objects_dir.join(format!("{}.yaml", object.name()));
    std::fs::write(&path, object.to_yaml(expected))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    let hook = SimHook::new(&spec.root)
        .with_noise(spec.noise)
        .with_feet_on_estimate(spec.feet_on_estimate);
    let mut registry = Registry::new();
    hook.register(&mut registry).map_err(|e| e.to_string())?;
    let mut tree = Loader::new(&registry)
        .load_file(&spec.tree)
        .map_err(|e| e.to_string())?;
    if let Some(ahead) = spec.goal_ahead_m {
        let goal = format!("{},0", object.origin_x_m() + ahead);
        tree.set_initial("goal", haul_engine::Value::Str(goal.as_str().into()))
            .map_err(|e| format!("--goal-ahead: {e}"))?;
    }
    let obj_path = absolute(&path);
    let seed = spec.seed ^ (object.index as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    let mut world = hook.make_world(Some(&obj_path.to_string_lossy()), seed)?;
    let opts = RunOptions {
        dt_s: hook.tick_period_s(),
        max_time_s: spec.max_time_s,
    };
    let out = run(&mut tree, world.as_mut(), &opts, None)?;
    row.decided = out.strategy.clone();
    row.status = if out.status == haul_engine::Status::Success {
        "success".into()
    } else {
        "failure".into()
    };
    row.fell = out.fell;
    row.sim_time_s = out.sim_time_s;
    let spo = out
        .extra
        .get("spo")
        .and_then(Value::as_array)
        .cloned()
        .unwrap_or_default();
    row.lf = verdict_of(&spo, "leaving_floor");
    row.ts = verdict_of(&spo, "tilt_slide");
    row.tip = spo
        .iter()
        .find(|e| e["probe"] == "leaving_floor")
        .and_then(|e| {
            let v = &e["values"];
            Some(tip_observation(
                v["tip_pitch_rad"].as_f64()?,
                v["tip_roll_rad"].as_f64()?,
            ))
        })
        .map(str::to_string);
    if let Some(d) = out
        .extra
        .get("object_displacement_m")
        .and_then(Value::as_array)
    {
        for (k, v) in d.iter().take(3).enumerate() {
            row.displacement_m[k] = v.as_f64().unwrap_or(0.0);
        }
    }
    row.max_lift_m = out
        .extra
        .get("object_max_lift_m")
        .and_then(Value::as_f64)
        .unwrap_or(0.0);
    row.goal_error_m = out.extra.get("goal_error_m").and_then(Value::as_f64);
    row.steps = out
        .extra
        .get("steps")
        .and_then(Value::as_u64)
        .map_or(0, |n| n as usize);
    Ok(())
}

fn absolute(p: &Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}
