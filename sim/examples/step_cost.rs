//! Cost of one 1 ms step in the benchmark scenes of [`haul_sim::scenes`], robust to a loaded
//! machine.
//!
//! `cargo run -p haul-sim --release --example step_cost -- [--scene NAME]... [--runs R]
//! [--seconds S]` runs each scene (default: all four, `standing`, `box_in_front`,
//! `holding_20kg`, `pushing_20kg`) `R` times (default 3), each from a freshly built world for `S`
//! simulated seconds (default 10), and prints one JSON line per scene:
//!
//! * `us_per_step`: per run, wall time of the whole run / steps (the world's construction and
//!   the grasp step are not timed), with `min_us` and `median_us` over the runs;
//! * `cpu_us_per_step`: the same from the thread's CPU time (less disturbed by other jobs on a
//!   shared machine), with `cpu_min_us` and `cpu_median_us`;
//! * `best_100_us`: the cheapest batch of 100 consecutive steps over all runs;
//! * `object_x_span_m`: how far the object's x ranged (least over the runs; pushing: ~0.06);
//! * `state_digest`: a hash of the final state's bits (first run; every run of a scene is the
//!   same): equal for two builds that simulate bit for bit alike;
//! * `ok`: the scene's own check ([`haul_sim::SceneRun::check`]: no fall, held, box slid).
//!
//! The scenes of a round run one after the other, rounds repeat: a load change hits every scene.

use std::path::PathBuf;
use std::time::Instant;

use haul_sim::Scene;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// This thread's CPU time, s: Linux `/proc/thread-self/schedstat` (time on the CPU, ns), or
/// `/proc/thread-self/stat` (utime + stime, 10 ms ticks) without scheduler statistics.
fn thread_cpu_s() -> Option<f64> {
    if let Ok(s) = std::fs::read_to_string("/proc/thread-self/schedstat")
        && let Some(ns) = s
            .split_whitespace()
            .next()
            .and_then(|v| v.parse::<f64>().ok())
    {
        return Some(ns * 1.0e-9);
    }
    let stat = std::fs::read_to_string("/proc/thread-self/stat").ok()?;
    let rest = &stat[stat.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

/// FNV-1a over the bits of the final state (joint angles and velocities, waist pose, object
/// pose): equal digests mean bit-identical runs (to compare two builds of the vendored rapier).
fn digest(s: &haul_sim::SceneRun) -> u64 {
    let sensors = s.world.sensors();
    let truth = s.world.ground_truth();
    let mut values: Vec<f64> = sensors
        .q_rad
        .iter()
        .chain(&sensors.dq_rad_s)
        .copied()
        .collect();
    let mut pose = |p: &nalgebra::Isometry3<f64>| {
        values.extend(p.translation.vector.iter());
        values.extend(p.rotation.coords.iter());
    };
    pose(&truth.waist);
    if let Some(o) = &truth.object {
        pose(&o.pose);
    }
    values.iter().fold(0xcbf2_9ce4_8422_2325, |h, v| {
        v.to_bits()
            .to_le_bytes()
            .iter()
            .fold(h, |h, b| (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3))
    })
}

/// One run's result: wall µs per step, CPU µs per step, cheapest 100-step batch µs per step, the
/// scene's check, the object's x span (m), the final state's digest.
type Run = (f64, Option<f64>, f64, Result<(), String>, f64, u64);

/// One run of `scene` for `seconds` of simulated time.
fn run(scene: Scene, seconds: f64) -> Run {
    let mut s = scene.build(&root()).expect("scene");
    let steps = (seconds / s.world.control_period_s()).round() as usize;
    let mut best = f64::INFINITY;
    let cpu0 = thread_cpu_s();
    let start = Instant::now();
    let mut batch = Instant::now();
    for k in 0..steps {
        s.step().expect("step");
        if k % 100 == 99 {
            best = best.min(batch.elapsed().as_secs_f64() * 1.0e4);
            s.sample();
            batch = Instant::now();
        }
    }
    let wall = start.elapsed().as_secs_f64() * 1.0e6 / steps as f64;
    let cpu = cpu0
        .zip(thread_cpu_s())
        .map(|(a, b)| (b - a) * 1.0e6 / steps as f64);
    (wall, cpu, best, s.check(), s.object_x_span_m(), digest(&s))
}

const USAGE: &str = "usage: step_cost [--scene standing|box_in_front|holding_20kg|pushing_20kg]... [--runs R] [--seconds S]";

/// The command line: scenes (default all four), runs per scene (default 3) and simulated
/// seconds per run (default 10); a message for a wrong one.
fn parse_args() -> Result<(Vec<Scene>, usize, f64), String> {
    let mut scenes = Vec::new();
    let mut runs = 3;
    let mut seconds = 10.0;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--scene" => {
                let v = value()?;
                scenes.push(Scene::from_name(&v).ok_or(format!(
                    "unknown scene `{v}`: standing, box_in_front, holding_20kg, pushing_20kg"
                ))?);
            }
            "--runs" => {
                runs = value()?
                    .parse()
                    .ok()
                    .filter(|&r| r > 0)
                    .ok_or("--runs needs a positive integer")?
            }
            "--seconds" => {
                seconds = value()?
                    .parse()
                    .ok()
                    .filter(|&s: &f64| s >= 0.1 && s.is_finite())
                    .ok_or("--seconds needs a number >= 0.1")?
            }
            "-h" | "--help" => return Err(String::new()),
            _ => return Err(format!("unknown argument `{a}`")),
        }
    }
    Ok((scenes, runs, seconds))
}

fn main() -> std::process::ExitCode {
    let (mut scenes, runs, seconds) = match parse_args() {
        Ok(a) => a,
        Err(e) if e.is_empty() => {
            println!("{USAGE}");
            return std::process::ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("step_cost: {e}\n{USAGE}");
            return std::process::ExitCode::from(2);
        }
    };
    if scenes.is_empty() {
        scenes = Scene::ALL.to_vec();
    }
    let mut results: Vec<Vec<Run>> = vec![Vec::new(); scenes.len()];
    for _ in 0..runs {
        for (i, &scene) in scenes.iter().enumerate() {
            results[i].push(run(scene, seconds));
        }
    }
    for (scene, rs) in scenes.iter().zip(&results) {
        let mut wall: Vec<f64> = rs.iter().map(|r| r.0).collect();
        wall.sort_by(f64::total_cmp);
        let mut cpu: Vec<f64> = rs.iter().filter_map(|r| r.1).collect();
        cpu.sort_by(f64::total_cmp);
        let cpu_list: Vec<String> = cpu.iter().map(|c| format!("{c:.2}")).collect();
        let (cpu_min, cpu_med) = if cpu.is_empty() {
            ("null".to_string(), "null".to_string())
        } else {
            (
                format!("{:.2}", cpu[0]),
                format!("{:.2}", cpu[cpu.len() / 2]),
            )
        };
        let best = rs.iter().map(|r| r.2).fold(f64::INFINITY, f64::min);
        let ok = rs.iter().find_map(|r| r.3.clone().err());
        let span = rs.iter().map(|r| r.4).fold(f64::INFINITY, f64::min);
        let digest = format!("{:016x}", rs[0].5);
        let list: Vec<String> = rs.iter().map(|r| format!("{:.2}", r.0)).collect();
        println!(
            "{{\"scene\": \"{}\", \"seconds\": {seconds}, \"runs\": {runs}, \"us_per_step\": [{}], \"min_us\": {:.2}, \"median_us\": {:.2}, \"cpu_us_per_step\": [{}], \"cpu_min_us\": {cpu_min}, \"cpu_median_us\": {cpu_med}, \"best_100_us\": {best:.2}, \"object_x_span_m\": {span:.4}, \"state_digest\": \"{digest}\", \"ok\": {}}}",
            scene.name(),
            list.join(", "),
            wall[0],
            wall[wall.len() / 2],
            cpu_list.join(", "),
            ok.map_or("true".to_string(), |e| format!("{e:?}")),
        );
    }
    std::process::ExitCode::SUCCESS
}
