//! `sweep`: runs the decision (or, with `--execute`, the whole carry) on many random boxes
//! and judges each by statics (issue 12). See `sweep --help`.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use haul::sweep::draw::{DrawRanges, draw_random, grid, linspace};
use haul::sweep::maps::{MAP_FILES, write_maps};
use haul::sweep::report::{CSV_HEADER, csv_line, summary};
use haul::sweep::run::{RunSpec, run_object};
use haul::sweep::statics::Limits;
use haul_behaviors::leaves::MissionConfig;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

const AFTER_HELP: &str = "\
Examples:
  sweep --count 20 --seed 1 --out /tmp/sweep              # 20 random boxes, decision only
  sweep --count 500 --seed 1 --jobs 2 --out /tmp/sweep     # the README's sweep
  sweep --count 500 --seed 1 --noise --out /tmp/sweep-noise
  sweep --grid 8x6 --out /tmp/grid                         # mass x friction at one shape
  sweep --count 1000 --seed 1 --shard 3/10 --out /tmp/s3   # the 3rd of 10 slices (Slurm, GNU parallel)
  sweep --count 100 --seed 7 --execute --goal-ahead 0.6 --max-time 300 --out /tmp/goal
                                                           # carried 0.6 m on, walking

Each object is a box drawn over mass 1-40 kg (log-uniform), floor friction 0.02-0.9 (a fifth
on casters, friction <= 0.07), depth 0.25-0.65 m, width 0.25-0.42 m, height 0.7-1.9 m, centre
of mass up to +-20 % of depth and height and +-10 % of width off centre, grasp height
0.65-1.0 m. The statics of eqs. (13), (14), (21) say what the probes must find; an object whose
deciding ratio lies within 10 % of its threshold is in the margin band.

Output in DIR: sweep.csv (one row per object; with --shard only the first slice writes the
header, so `cat` joins the slices), objects/obj_NNNNN.yaml (each object, to re-run with
`bt-run trees/decide.yaml --object DIR/objects/obj_NNNNN.yaml`), map_mass_friction.png and
map_mass_com.png. The last lines on stdout are the summary; the first of them reads
`agreement K/N outside the margin band`. Existing files are not overwritten unless --force.

Exit codes: 0 done (whatever the agreement), 2 bad input or output that cannot be written.";

/// Decisions on random boxes, judged by statics.
#[derive(Parser, Debug)]
#[command(name = "sweep", version, about, after_help = AFTER_HELP)]
struct Args {
    /// Number of random objects (the whole sweep, before --shard).
    #[arg(long, default_value_t = 20)]
    count: usize,
    /// Seed of the draw (and of each object's sensor noise).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Parallel simulations (default: every core).
    #[arg(long)]
    jobs: Option<usize>,
    /// Run only the K-th of M contiguous slices of the objects (1 <= K <= M).
    #[arg(long, value_name = "K/M")]
    shard: Option<String>,
    /// Output folder (created if missing).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Run the whole carry (trees/carry.yaml) instead of the decision (trees/decide.yaml).
    #[arg(long)]
    execute: bool,
    /// HRP-2-class sensor noise and biases (as bt-run --noise), seeded per object.
    #[arg(long)]
    noise: bool,
    /// Where the IK stands the feet until a strategy's `feet:` says otherwise (as bt-run
    /// --feet-on-estimate): `off` (default) on the walk plan, `on` on the base estimate.
    #[arg(long, value_name = "on|off", value_parser = haul::cli::parse_on_off)]
    feet_on_estimate: Option<bool>,
    /// Grid mode instead of random draws: MASSESxFRICTIONS points, mass 1-40 kg by friction
    /// 0.02-0.9, at one shape (0.45 x 0.35 x 0.9 m, grasp at 0.75 m).
    #[arg(long, value_name = "NxM")]
    grid: Option<String>,
    /// Simulation-time cap per object, s.
    #[arg(long, default_value_t = 120.0)]
    max_time: f64,
    /// With --execute: carry each object to a goal M metres straight ahead of its start (as
    /// `bt-run --goal`), walking as the strategies say; the CSV's goal_error_m and steps say
    /// how it went. Give --max-time room for it (a pivot takes about 200 s per metre).
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    goal_ahead: Option<f64>,
    /// Replace an existing sweep.csv and maps in DIR.
    #[arg(long)]
    force: bool,
}

fn bad(msg: impl std::fmt::Display) -> ExitCode {
    eprintln!("sweep: {msg}");
    ExitCode::from(2)
}

fn parse_pair(s: &str, sep: char, what: &str) -> Result<(usize, usize), String> {
    let (a, b) = s
        .split_once(sep)
        .ok_or_else(|| format!("{what} `{s}`: expected two numbers separated by `{sep}`"))?;
    let p = |x: &str| {
        x.trim()
            .parse::<usize>()
            .map_err(|_| format!("{what} `{s}`: `{x}` is not a whole number"))
    };
    Ok((p(a)?, p(b)?))
}

fn main() -> ExitCode {
    let args = match Args::try_parse() {
        Ok(a) => a,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let root = PathBuf::from(".");
    if !root.join("robots/hrp2/hrp2.urdf").is_file() {
        return bad("run sweep from the haul repository root (no robots/hrp2/hrp2.urdf here)");
    }
    if !(args.max_time.is_finite() && args.max_time > 0.0) {
        return bad(format!(
            "--max-time must be a positive number of seconds, got {}",
            args.max_time
        ));
    }
    if let Some(m) = args.goal_ahead {
        if !args.execute {
            return bad("--goal-ahead needs --execute (a goal is for the carry, not the decision)");
        }
        if !(m.is_finite() && m > 0.0) {
            return bad(format!(
                "--goal-ahead must be a positive distance in metres, got {m}"
            ));
        }
    }
    let mut objects = match &args.grid {
        Some(g) => match parse_pair(g, 'x', "--grid") {
            Ok((nm, nf)) if nm >= 1 && nf >= 1 => {
                let masses: Vec<f64> = linspace(0.0, 40f64.ln(), nm)
                    .iter()
                    .map(|l| l.exp())
                    .collect();
                grid(&masses, &linspace(0.02, 0.9, nf))
            }
            Ok(_) => return bad("--grid needs at least 1x1"),
            Err(e) => return bad(e),
        },
        None => {
            let r = DrawRanges::default();
            (0..args.count)
                .map(|i| draw_random(args.seed, i, &r))
                .collect()
        }
    };
    let mut first_slice = true;
    if let Some(s) = &args.shard {
        let (k, m) = match parse_pair(s, '/', "--shard") {
            Ok(p) => p,
            Err(e) => return bad(e),
        };
        if m == 0 || k == 0 || k > m {
            return bad(format!("--shard {s}: need 1 <= K <= M"));
        }
        let n = objects.len();
        objects = objects[n * (k - 1) / m..n * k / m].to_vec();
        first_slice = k == 1;
    }
    let objects_dir = args.out.join("objects");
    if let Err(e) = std::fs::create_dir_all(&objects_dir) {
        return bad(format!("cannot create {}: {e}", objects_dir.display()));
    }
    let csv_path = args.out.join("sweep.csv");
    for p in std::iter::once(csv_path.clone()).chain(MAP_FILES.iter().map(|f| args.out.join(f))) {
        if p.exists() {
            if !args.force {
                return bad(format!(
                    "`{}` exists; pass --force to replace it",
                    p.display()
                ));
            }
            if let Err(e) = std::fs::remove_file(&p) {
                return bad(format!("cannot replace `{}`: {e}", p.display()));
            }
        }
    }
    let mission = MissionConfig::default();
    let spec = RunSpec {
        root: root.clone(),
        tree: root.join(if args.execute {
            "trees/carry.yaml"
        } else {
            "trees/decide.yaml"
        }),
        objects_dir,
        noise: args.noise,
        feet_on_estimate: args.feet_on_estimate,
        seed: args.seed,
        max_time_s: args.max_time,
        goal_ahead_m: args.goal_ahead,
        limits: Limits {
            f_z_th_n: mission.force_cap_n,
            push_cap_n: mission.push_cap_n,
        },
    };
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, std::num::NonZero::get));
    let pool = match rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
    {
        Ok(p) => p,
        Err(e) => return bad(format!("cannot start {jobs} workers: {e}")),
    };
    let bar = ProgressBar::new(objects.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} objects, {elapsed} elapsed, ETA {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let wall = std::time::Instant::now();
    let rows: Vec<_> = pool.install(|| {
        objects
            .par_iter()
            .map(|o| {
                let r = run_object(&spec, o);
                bar.inc(1);
                r
            })
            .collect()
    });
    bar.finish_and_clear();
    let minutes = wall.elapsed().as_secs_f64() / 60.0;
    let mut text = String::new();
    if first_slice {
        text.push_str(CSV_HEADER);
        text.push('\n');
    }
    for r in &rows {
        text.push_str(&csv_line(r));
        text.push('\n');
    }
    if let Err(e) = std::fs::write(&csv_path, text) {
        return bad(format!("cannot write {}: {e}", csv_path.display()));
    }
    let maps = match write_maps(&args.out, &rows, &spec.limits) {
        Ok(m) => m,
        Err(e) => return bad(e),
    };
    let mut out = std::io::stdout().lock();
    let _ = writeln!(out, "csv: {}", csv_path.display());
    for m in maps {
        let _ = writeln!(out, "map: {}", m.display());
    }
    let _ = writeln!(
        out,
        "{} objects in {:.1} min with {jobs} jobs: {:.1} objects per minute",
        rows.len(),
        minutes,
        rows.len() as f64 / minutes.max(1e-9)
    );
    for line in summary(&rows) {
        let _ = writeln!(out, "{line}");
    }
    ExitCode::SUCCESS
}
