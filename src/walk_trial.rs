//! A walk of the robot alone, closed on the simulator, measured by [`WalkMeter`]: stand 1 s,
//! walk straight ahead, turn in place, stand 0.5 s (`examples/walk.rs`, `tests/suite/walking_sim.rs`).

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use haul_behaviors::control::controller::{Controller, ControllerConfig};
use haul_behaviors::control::gait::ZmpFeedbackParams;
use haul_behaviors::control::gait::footstep_planner::{middle_frame, yaw_of};
use haul_behaviors::model::RobotModel;
use haul_behaviors::robot_io::Robot;
use haul_sim::{Disturbance, World, WorldConfig};
use nalgebra::Vector3;

use crate::sim_robot::SimRobot;
use crate::walk_meter::WalkMeter;

/// What to walk.
#[derive(Clone, Copy, Debug)]
pub struct WalkTrial {
    /// Straight ahead, m.
    pub forward_m: f64,
    /// Then a turn in place, rad (left positive).
    pub turn_rad: f64,
    /// Whether the stabilizer is on.
    pub stabilizer: bool,
    /// A sideways (+y, left) push on the waist for 0.2 s half way through the forward walk, N
    /// (0: none).
    pub push_n: f64,
    /// `GaitParams::plan_ahead_s` for this walk, s (`None`: the default).
    pub plan_ahead_s: Option<f64>,
    /// `IkConfig::walking_waist_weight` for this walk (`None`: the default).
    pub walking_waist_weight: Option<f64>,
    /// ZMP feedback on the CoM command (`ZmpFeedbackParams`, on or off): `None` the default.
    pub zmp_feedback: Option<ZmpFeedbackParams>,
}

/// What the walk did (ground truth).
#[derive(Clone, Debug)]
pub struct WalkReport {
    /// The feet's final middle frame: x, y (m), yaw (rad).
    pub end: (f64, f64, f64),
    /// Duration of the forward walk, from its first weight shift (the request plus
    /// `GaitParams::plan_ahead_s`) to standing still, s.
    pub forward_s: f64,
    /// Footsteps taken.
    pub steps: usize,
    /// ZMP margins, slides and the fall flag.
    pub meter: WalkMeter,
    /// Simulated time, s, and the wall time it took, s.
    pub sim_s: f64,
    /// See `sim_s`.
    pub wall_s: f64,
    /// A controller or simulator error that stopped the walk, if any.
    pub error: Option<String>,
    /// The base estimate's error at the end, against the ground-truth waist: horizontal
    /// position, m, and yaw, rad.
    pub base_error: (f64, f64),
}

/// Runs `trial` with the workspace at `root`.
pub fn run_walk(root: &Path, trial: &WalkTrial) -> Result<WalkReport, String> {
    let world = World::new(WorldConfig::for_workspace(root)).map_err(|e| e.to_string())?;
    let mut robot = SimRobot::new(world);
    let model = Arc::new(
        RobotModel::from_urdf_file(root.join("robots/hrp2/hrp2.urdf"))
            .map_err(|e| format!("{e:?}"))?,
    );
    let mut config = ControllerConfig {
        dt_s: robot.control_period_s(),
        ..ControllerConfig::default()
    };
    config.stabilizer.on = trial.stabilizer;
    if let Some(lead) = trial.plan_ahead_s {
        config.gait.plan_ahead_s = lead;
    }
    if let Some(params) = trial.zmp_feedback {
        config.zmp_feedback = params;
    }
    if trial.walking_waist_weight.is_some() {
        config.ik.walking_waist_weight = trial.walking_waist_weight;
    }
    let mut ctl = Controller::new(model, config).map_err(|e| e.to_string())?;
    let dt = robot.control_period_s();
    let wall = Instant::now();
    let mut meter = WalkMeter::default();
    let mut error = None;
    let period = |robot: &mut SimRobot, ctl: &mut Controller, meter: &mut WalkMeter| {
        let frame = robot.read();
        let cmd = ctl.update(&frame).map_err(|e| format!("controller: {e}"))?;
        robot
            .command_and_step(&cmd)
            .map_err(|e| format!("simulator: {e:?}"))?;
        meter.observe(robot.world());
        if meter.fell {
            Err("fell".to_string())
        } else {
            Ok(())
        }
    };
    let mut forward_s = 0.0;
    let mut steps = 0;
    let result = (|| -> Result<(), String> {
        for _ in 0..(1.0 / dt).round() as usize {
            period(&mut robot, &mut ctl, &mut meter)?;
        }
        let n = ctl
            .walk_to(trial.forward_m, 0.0, 0.0, false)
            .map_err(|e| e.to_string())?;
        // From the first weight shift: the walk is handed to preview control
        // `GaitParams::plan_ahead_s` ahead, and the robot stands still until then.
        let start = ctl.walk_plan().map_or(ctl.state().time_s, |p| p.start_s());
        steps += n;
        if trial.push_n != 0.0 {
            let plan_s = ctl.walk_plan().map_or(0.0, |p| p.end_s() - p.start_s());
            robot
                .world_mut()
                .add_disturbance(Disturbance::RobotForce {
                    start_s: start + 0.5 * plan_s,
                    duration_s: 0.2,
                    force_n: Vector3::new(0.0, trial.push_n, 0.0),
                    link: "BODY".into(),
                })
                .map_err(|e| e.to_string())?;
        }
        while ctl.walking() {
            period(&mut robot, &mut ctl, &mut meter)?;
        }
        forward_s = ctl.state().time_s - start;
        if trial.turn_rad != 0.0 {
            steps += ctl
                .walk_to(trial.forward_m, 0.0, trial.turn_rad, false)
                .map_err(|e| e.to_string())?;
            while ctl.walking() {
                period(&mut robot, &mut ctl, &mut meter)?;
            }
        }
        for _ in 0..(0.5 / dt).round() as usize {
            period(&mut robot, &mut ctl, &mut meter)?;
        }
        Ok(())
    })();
    if let Err(e) = result
        && e != "fell"
    {
        error = Some(e);
    }
    let feet = ["LLEG_FT", "RLEG_FT"].map(|n| robot.world().frame_pose(n).unwrap_or_default());
    let mid = middle_frame(&feet);
    let truth = robot.world().ground_truth().waist;
    let est = ctl.state().base;
    let base_error = (
        (truth.translation.vector - est.translation.vector)
            .xy()
            .norm(),
        (yaw_of(&truth) - yaw_of(&est)).abs(),
    );
    Ok(WalkReport {
        end: (mid.translation.x, mid.translation.y, yaw_of(&mid)),
        forward_s,
        steps,
        meter,
        sim_s: ctl.state().time_s,
        wall_s: wall.elapsed().as_secs_f64(),
        error,
        base_error,
    })
}
