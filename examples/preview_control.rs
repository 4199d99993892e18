//! Preview control of the CoM (Kajita 2003) on a stepping ZMP reference.
//!
//! Prints CSV `t,zmp_ref,zmp,com` (s, m, m, m; x axis) for a ZMP reference that steps by 0.1 m
//! every 2 s over 10 s, the reference holding its last value beyond the run for the preview.
//!
//! ```text
//! cargo run --release --example preview_control -- [--dt SECONDS] [--zc METRES]
//! ```
//! Bad flags or values print a message and exit with status 2.

use std::process::ExitCode;

use clap::Parser;
use haul_behaviors::control::preview_control::{PreviewController, PreviewParams};
use nalgebra::Vector2;

/// Preview control of the CoM from a stepping ZMP reference; CSV on stdout.
#[derive(Parser, Debug)]
#[command(about)]
struct Args {
    /// Control period, s.
    #[arg(long, default_value_t = 0.005)]
    dt: f64,
    /// Cart-table height z_c, m.
    #[arg(long, default_value_t = 0.814)]
    zc: f64,
}

/// Run length, s.
const DURATION_S: f64 = 10.0;
/// The reference steps by this much, m ...
const STEP_M: f64 = 0.1;
/// ... every this many seconds.
const STEP_PERIOD_S: f64 = 2.0;

/// The ZMP reference at sample `k`, held at its last in-run value beyond the run.
fn zmp_ref(k: usize, dt: f64, samples: usize) -> f64 {
    let t = k.min(samples - 1) as f64 * dt;
    // 1e-9 s absorbs the rounding of k * dt at the step instants.
    STEP_M * ((t + 1e-9) / STEP_PERIOD_S).floor()
}

fn main() -> ExitCode {
    let args = Args::parse();
    if !(args.dt.is_finite() && args.dt > 0.0 && args.dt <= 0.1) {
        eprintln!(
            "preview_control: --dt {} must be in (0, 0.1] seconds",
            args.dt
        );
        return ExitCode::from(2);
    }
    if !(args.zc.is_finite() && args.zc > 0.0) {
        eprintln!(
            "preview_control: --zc {} must be a positive height in metres",
            args.zc
        );
        return ExitCode::from(2);
    }
    let params = PreviewParams {
        dt_s: args.dt,
        com_height_m: args.zc,
        ..PreviewParams::default()
    };
    let mut ctl = match PreviewController::new(params, Vector2::zeros()) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("preview_control: {e}");
            return ExitCode::from(1);
        }
    };
    let samples = (DURATION_S / args.dt).round() as usize;
    let n = ctl.reference_len();
    let mut window = vec![Vector2::zeros(); n];
    println!("t,zmp_ref,zmp,com");
    for k in 0..samples {
        let state = ctl.state();
        let r = zmp_ref(k, args.dt, samples);
        println!(
            "{:.4},{:.6},{:.6},{:.6}",
            k as f64 * args.dt,
            r,
            state.zmp_m.x,
            state.com_m.x
        );
        for (j, w) in window.iter_mut().enumerate() {
            *w = Vector2::new(zmp_ref(k + j, args.dt, samples), 0.0);
        }
        if let Err(e) = ctl.step(&window) {
            eprintln!("preview_control: {e}");
            return ExitCode::from(1);
        }
    }
    ExitCode::SUCCESS
}
