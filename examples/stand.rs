//! Stands the robot at half-sitting for `--seconds N` (default 10), optionally holding
//! `--object NAME` (a catalog entry, placed in the hands at the start), and prints one JSON line:
//! `rtf` (simulated seconds per wall second), `waist_drift_m`, `max_joint_error_rad`, `fell`.
//! `--period-ms P` sets the control period (default 1 ms); `--root DIR` the workspace root.
//!
//! Run from the workspace root: `cargo run --release --example stand -- --seconds 10`.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use haul_sim::{GripCommand, JointTargets, World, WorldConfig};

fn parse_args() -> Result<(f64, Option<String>, PathBuf, f64), String> {
    let mut seconds: f64 = 10.0;
    let mut period_s: f64 = 0.001;
    let mut object = None;
    let mut root = PathBuf::from(".");
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--seconds" => {
                let v = args.next().ok_or("--seconds needs a value")?;
                seconds = v.parse().map_err(|_| format!("bad --seconds {v}"))?;
                if !(seconds.is_finite() && seconds > 0.0) {
                    return Err(format!("--seconds must be positive, got {v}"));
                }
            }
            "--object" => object = Some(args.next().ok_or("--object needs a name")?),
            "--root" => root = PathBuf::from(args.next().ok_or("--root needs a path")?),
            "--period-ms" => {
                let v = args.next().ok_or("--period-ms needs a value")?;
                let ms: f64 = v.parse().map_err(|_| format!("bad --period-ms {v}"))?;
                period_s = ms / 1000.0;
            }
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok((seconds, object, root, period_s))
}

fn main() -> ExitCode {
    let (seconds, object, root, period_s) = match parse_args() {
        Ok(v) => v,
        Err(e) => {
            eprintln!("stand: {e}");
            return ExitCode::from(2);
        }
    };
    let mut cfg = WorldConfig::for_workspace(&root);
    cfg.control_period_s = period_s;
    let holding = object.is_some();
    if let Some(name) = &object {
        cfg = cfg.with_catalog_object(name);
        cfg.hold_object_at_start = true;
    }
    let mut world = match World::new(cfg) {
        Ok(w) => w,
        Err(e) => {
            eprintln!("stand: {e}");
            return ExitCode::from(2);
        }
    };
    let q_target = world.initial_q_rad();
    let waist0 = world.ground_truth().waist.translation.vector;
    let steps = (seconds / world.control_period_s()).round() as usize;
    let mut max_err: f64 = 0.0;
    let start = Instant::now();
    for k in 0..steps {
        let grip = if holding && k == 0 {
            [GripCommand::Grasp; 2]
        } else {
            [GripCommand::Keep; 2]
        };
        let targets = JointTargets {
            q_rad: q_target.clone(),
            grip,
        };
        if let Err(e) = world.step(&targets) {
            eprintln!("stand: {e}");
            return ExitCode::from(1);
        }
        let s = world.sensors();
        for (q, t) in s.q_rad.iter().zip(&q_target) {
            max_err = max_err.max((q - t).abs());
        }
    }
    let wall = start.elapsed().as_secs_f64();
    let gt = world.ground_truth();
    let drift = (gt.waist.translation.vector - waist0).norm();
    let line = serde_json::json!({
        "rtf": world.time_s() / wall,
        "waist_drift_m": drift,
        "max_joint_error_rad": max_err,
        "fell": gt.fell,
        "held": world.held(),
        "seconds": world.time_s(),
    });
    println!("{line}");
    ExitCode::SUCCESS
}
