//! Walks the robot alone (no object) with the controller closed on the simulator: `--forward M`
//! metres straight ahead (default 2.0), then a turn in place by `--turn DEG` (default 90, left
//! positive), and prints one JSON line of what the ground truth saw (`haul::walk_trial`): the
//! feet's final middle frame, the forward walk's duration and average speed, footsteps, the
//! smallest ZMP margins inside the stance sole in single support (conservative polygon and
//! whole sole), the largest slide of a supporting foot, the wall time and real-time factor,
//! and whether the robot fell.
//!
//! `--stabilizer` walks with the foot damping stabilizer on; `--push N` pushes the waist
//! sideways (+y) with N newtons for 0.2 s half way through the forward walk; `--plan-ahead S`
//! hands each walk to preview control S seconds before its first weight shift
//! (`GaitParams::plan_ahead_s`, default 0.1, which removes the rocking at the start of a walk);
//! `--upright-waist W` weighs the waist-upright rows of the IK W while walking
//! (`IkConfig::walking_waist_weight`); `--zmp-feedback KP,KX` sets the gains of the ZMP
//! feedback on the CoM command, k_zmp = KP and k_com = KX, 1/s (`gait::zmp_feedback`; on by
//! default at 1.0,4), and `--zmp-feedback off` walks without it.
//!
//! Run from the workspace root: `cargo run --release --example walk -- --forward 2 --turn 90`.

use std::process::ExitCode;

use haul::walk_trial::{WalkTrial, run_walk};

fn parse() -> Result<WalkTrial, String> {
    let mut a = WalkTrial {
        forward_m: 2.0,
        turn_rad: 90f64.to_radians(),
        stabilizer: false,
        push_n: 0.0,
        plan_ahead_s: None,
        walking_waist_weight: None,
        zmp_feedback: None,
    };
    let mut it = std::env::args().skip(1);
    let num = |v: Option<String>, what: &str| -> Result<f64, String> {
        let v = v.ok_or(format!("{what} needs a value"))?;
        v.parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or(format!("bad {what} {v}: expected a finite number"))
    };
    while let Some(s) = it.next() {
        match s.as_str() {
            "--forward" => a.forward_m = num(it.next(), "--forward")?,
            "--turn" => a.turn_rad = num(it.next(), "--turn")?.to_radians(),
            "--push" => a.push_n = num(it.next(), "--push")?,
            "--stabilizer" => a.stabilizer = true,
            "--plan-ahead" => a.plan_ahead_s = Some(num(it.next(), "--plan-ahead")?.max(0.0)),
            "--upright-waist" => {
                a.walking_waist_weight = Some(num(it.next(), "--upright-waist")?.max(0.0))
            }
            "--zmp-feedback" => {
                let v = it.next().ok_or("--zmp-feedback needs off or KP,KX")?;
                a.zmp_feedback = Some(haul::cli::parse_zmp_feedback(&v)?);
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok(a)
}

fn main() -> ExitCode {
    let trial = match parse() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("walk: {e}");
            return ExitCode::from(2);
        }
    };
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let r = match run_walk(&root, &trial) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("walk: {e}");
            return ExitCode::from(2);
        }
    };
    println!(
        "{{\"x_m\": {:.4}, \"y_m\": {:.4}, \"yaw_rad\": {:.4}, \"forward_s\": {:.3}, \
         \"forward_speed_m_s\": {:.3}, \"steps\": {}, \"min_zmp_margin_conservative_m\": {:.4}, \
         \"min_zmp_margin_sole_m\": {:.4}, \"max_foot_slide_m\": {:.4}, \"fell\": {}, \
         \"error\": {:?}, \"base_error_m\": {:.4}, \"base_error_rad\": {:.4}, \"sim_s\": {:.2}, \"wall_s\": {:.2}, \"rtf\": {:.2}, \"worst_zmp\": {}}}",
        r.end.0,
        r.end.1,
        r.end.2,
        r.forward_s,
        trial.forward_m / r.forward_s,
        r.steps,
        r.meter.min_margin_conservative_m,
        r.meter.min_margin_sole_m,
        r.meter.max_slide_m,
        r.meter.fell,
        r.error.unwrap_or_default(),
        r.base_error.0,
        r.base_error.1,
        r.sim_s,
        r.wall_s,
        r.sim_s / r.wall_s,
        r.meter.worst.map_or("null".to_string(), |(t, p)| format!(
            "[{t:.3}, {:.4}, {:.4}]",
            p.x, p.y
        )),
    );
    if r.meter.fell {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
