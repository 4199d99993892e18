//! Walks the robot alone (no object) with the controller closed on the simulator: `--forward M`
//! metres straight ahead (default 2.0), then a turn in place by `--turn DEG` (default 90, left
//! positive), and prints one JSON line of what the ground truth saw: the feet's final middle
//! frame, the walk's duration and average forward speed, footsteps, the smallest ZMP margin
//! inside the stance sole in single support, the largest slide of a supporting foot, the wall
//! time and real-time factor, and whether the robot fell.
//!
//! `--no-stabilizer` walks with the foot damping stabilizer off; `--push N` pushes the waist
//! sideways (+y) with N newtons for 0.2 s half way through the forward walk.
//!
//! Run from the workspace root: `cargo run --release --example walk -- --forward 2 --turn 90`.

use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

use haul::sim_robot::SimRobot;
use haul_behaviors::control::controller::{Controller, ControllerConfig};
use haul_behaviors::control::gait::footstep_planner::{middle_frame, yaw_of};
use haul_behaviors::model::RobotModel;
use haul_behaviors::robot_io::Robot;
use haul_sim::{Disturbance, World, WorldConfig};
use nalgebra::{Isometry3, Point3, Vector2, Vector3};

struct Args {
    forward_m: f64,
    turn_deg: f64,
    stabilizer: bool,
    push_n: f64,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        forward_m: 2.0,
        turn_deg: 90.0,
        stabilizer: true,
        push_n: 0.0,
    };
    let mut it = std::env::args().skip(1);
    let num = |v: Option<String>, what: &str| -> Result<f64, String> {
        let v = v.ok_or(format!("{what} needs a value"))?;
        v.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or(format!("bad {what} {v}"))
    };
    while let Some(s) = it.next() {
        match s.as_str() {
            "--forward" => a.forward_m = num(it.next(), "--forward")?,
            "--turn" => a.turn_deg = num(it.next(), "--turn")?,
            "--push" => a.push_n = num(it.next(), "--push")?,
            "--no-stabilizer" => a.stabilizer = false,
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok(a)
}

/// Signed distance of `p` inside the conservative sole polygon of `foot` (FACTS.md: x in
/// [-0.08, 0.11], y in [-0.045, 0.07] for the left foot, mirrored for the right), m.
fn margin(foot: &Isometry3<f64>, left: bool, p: &Vector2<f64>) -> f64 {
    let l = foot.inverse_transform_point(&Point3::new(p.x, p.y, foot.translation.z));
    let (y0, y1) = if left { (-0.045, 0.07) } else { (-0.07, 0.045) };
    (l.x + 0.08).min(0.11 - l.x).min(l.y - y0).min(y1 - l.y)
}

fn main() -> ExitCode {
    let args = match parse() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("walk: {e}");
            return ExitCode::from(2);
        }
    };
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let world = World::new(WorldConfig::for_workspace(&root)).expect("world");
    let mut robot = SimRobot::new(world);
    let model =
        Arc::new(RobotModel::from_urdf_file(root.join("robots/hrp2/hrp2.urdf")).expect("urdf"));
    let mut config = ControllerConfig {
        dt_s: robot.control_period_s(),
        ..ControllerConfig::default()
    };
    config.stabilizer.on = args.stabilizer;
    if let Ok(v) = std::env::var("STAB_D") {
        config.stabilizer.damping_nms_rad = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("STAB_T") {
        config.stabilizer.relax_s = v.parse().unwrap();
    }
    for (k, f) in [
        ("GAIT_SS", &mut config.gait.single_support_s),
        ("GAIT_DS", &mut config.gait.double_support_s),
        ("GAIT_STRIDE", &mut config.gait.max_stride_m),
        ("GAIT_SHIFT", &mut config.gait.start_shift_s),
        ("GAIT_SETTLE", &mut config.gait.settle_s),
    ] {
        if let Ok(v) = std::env::var(k) {
            *f = v.parse().unwrap();
        }
    }
    if let Ok(v) = std::env::var("GAIT_ZY") {
        config.gait.zmp_in_sole_m.y = v.parse().unwrap();
    }
    if let Ok(v) = std::env::var("GAIT_ZX") {
        config.gait.zmp_in_sole_m.x = v.parse().unwrap();
    }
    if std::env::var("STAB_DS").is_ok() {
        config.stabilizer.double_support = true;
    }
    let mut ctl = Controller::new(model, config).expect("controller");
    let dt = robot.control_period_s();
    let wall = Instant::now();
    let mut min_margin = f64::INFINITY;
    let mut max_slide = 0.0f64;
    let mut anchor: [Option<Vector2<f64>>; 2] = [None, None];
    let mut fell = false;
    let mut step = |robot: &mut SimRobot, ctl: &mut Controller| -> bool {
        let frame = robot.read();
        let cmd = match ctl.update(&frame) {
            Ok(c) => c,
            Err(e) => {
                eprintln!("walk: controller: {e}");
                return false;
            }
        };
        if let Err(e) = robot.command_and_step(&cmd) {
            eprintln!("walk: sim: {e:?}");
            return false;
        }
        let gt = robot.world().ground_truth();
        fell |= gt.fell;
        let feet = ["LLEG_FT", "RLEG_FT"].map(|n| robot.world().frame_pose(n).expect("sole"));
        let loaded = [0, 1].map(|i| gt.foot_force_n[i].z > 50.0);
        for i in 0..2 {
            let p = feet[i].translation.vector.xy();
            match (loaded[i], anchor[i]) {
                (true, None) => anchor[i] = Some(p),
                (true, Some(a)) => max_slide = max_slide.max((p - a).norm()),
                (false, _) => anchor[i] = None,
            }
        }
        if ctl.state().walking && loaded[0] != loaded[1] {
            if let Some(z) = gt.zmp_m {
                let i = if loaded[0] { 0 } else { 1 };
                let m = margin(&feet[i], i == 0, &z.xy());
                if m < min_margin && std::env::var("WALK_DEBUG").is_ok() {
                    let l = feet[i].inverse_transform_point(&Point3::new(z.x, z.y, 0.0));
                    eprintln!("t {:.3} foot {i} local zmp ({:.4}, {:.4}) margin {m:.4} ref {:?}", ctl.state().time_s, l.x, l.y, ctl.state().zmp_ref_m);
                }
                min_margin = min_margin.min(m);
            }
        }
        !gt.fell
    };
    // Stand 1 s, then walk.
    for _ in 0..(1.0 / dt) as usize {
        if !step(&mut robot, &mut ctl) {
            return ExitCode::FAILURE;
        }
    }
    let start = ctl.state().time_s;
    let n1 = ctl
        .walk_to(args.forward_m, 0.0, 0.0, false)
        .expect("walk forward");
    let walk_s = n1 as f64 * ctl.config().gait.step_s() + 2.0;
    if args.push_n != 0.0 {
        let t = start + 0.5 * walk_s;
        robot
            .world_mut()
            .add_disturbance(Disturbance::RobotForce {
                start_s: t,
                duration_s: 0.2,
                force_n: Vector3::new(0.0, args.push_n, 0.0),
                link: "BODY".into(),
            })
            .expect("push");
    }
    while ctl.walking() {
        if !step(&mut robot, &mut ctl) {
            break;
        }
    }
    let forward_end = ctl.state().time_s;
    let turn = args.turn_deg.to_radians();
    let mut n2 = 0;
    if !robot.world().ground_truth().fell && turn != 0.0 {
        n2 = ctl
            .walk_to(args.forward_m, 0.0, turn, false)
            .expect("turn");
        while ctl.walking() {
            if !step(&mut robot, &mut ctl) {
                break;
            }
        }
    }
    for _ in 0..(0.5 / dt) as usize {
        if !step(&mut robot, &mut ctl) {
            break;
        }
    }
    drop(step);
    let feet = ["LLEG_FT", "RLEG_FT"].map(|n| robot.world().frame_pose(n).expect("sole"));
    let mid = middle_frame(&feet);
    let sim_s = ctl.state().time_s;
    let wall_s = wall.elapsed().as_secs_f64();
    println!(
        "{{\"x_m\": {:.4}, \"y_m\": {:.4}, \"yaw_rad\": {:.4}, \"forward_s\": {:.3}, \
         \"forward_speed_m_s\": {:.3}, \"steps\": {}, \"min_zmp_margin_m\": {:.4}, \
         \"max_foot_slide_m\": {:.4}, \"fell\": {}, \"sim_s\": {:.2}, \"wall_s\": {:.2}, \
         \"rtf\": {:.2}}}",
        mid.translation.x,
        mid.translation.y,
        yaw_of(&mid),
        forward_end - start,
        args.forward_m / (forward_end - start),
        n1 + n2,
        min_margin,
        max_slide,
        fell,
        sim_s,
        wall_s,
        sim_s / wall_s
    );
    if fell {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
