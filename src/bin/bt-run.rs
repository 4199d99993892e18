//! `bt-run`: runs a haul mission tree. See `bt-run --help`.

use std::process::ExitCode;

use clap::Parser;
use haul::data::find_data_root;

fn main() -> ExitCode {
    // Tracing events (RUST_LOG=haul_engine=trace) go to stderr; stdout ends with the summary.
    let _ = tracing_subscriber::fmt()
        .with_env_filter(tracing_subscriber::EnvFilter::from_default_env())
        .with_writer(std::io::stderr)
        .try_init();
    let args = match haul::cli::Args::try_parse() {
        Ok(a) => a,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    // Robot trees run against the simulator; a tree of built-in nodes needs no simulator (and
    // no --object), and a robot tree without --object runs in an empty world (the robot
    // alone, issue 13). --check, --dot, --to-xml and the lists only load, but know the robot
    // leaves.
    let robot = args.object.is_some()
        || args.list_nodes
        || args.list_objects
        || args.list_strategies
        || args.check
        || args.dot
        || args.to_xml.is_some()
        || haul::cli::needs_robot(&args);
    if !robot {
        return haul::cli::run_args(haul::NoWorld, &args);
    }
    let cwd = std::env::current_dir().unwrap_or_default();
    let env = std::env::var_os("HAUL_ROOT");
    let root = match find_data_root(
        args.root.as_deref(),
        env.as_deref(),
        args.tree.as_deref(),
        &cwd,
    ) {
        Ok(Some(r)) => r,
        // Loading, drawing or checking a tree of built-in nodes needs no data: without a data
        // root those run without the robot leaves (a robot leaf is then an unknown node, with
        // a hint). Only a run or a list needs the data.
        Ok(None) if args.object.is_none() && !args.list_objects && !args.list_strategies => {
            return haul::cli::run_args(haul::NoWorld, &args);
        }
        Ok(None) => {
            eprintln!(
                "bt-run: cannot find haul's data (a folder with robots/ and objects/): none at or \
                 above the tree file or the current folder, HAUL_ROOT is unset and no --root was \
                 given; pass --root DIR (the haul repository)"
            );
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("bt-run: {e}");
            return ExitCode::from(2);
        }
    };
    let mut hook = haul::sim_world::SimHook::for_data_root(&root)
        .with_noise(args.noise)
        .with_walking(args.zmp_feedback, args.plan_ahead)
        .with_feet_on_estimate(args.feet_on_estimate);
    if let Some(dir) = &args.strategies {
        if !dir.is_dir() {
            eprintln!("bt-run: --strategies `{}` is not a folder", dir.display());
            return ExitCode::from(2);
        }
        hook = hook.with_strategies_dir(dir);
    }
    if args.object.is_some() {
        eprintln!(
            "bt-run: data from {} ({})",
            root.dir.display(),
            root.source.describe()
        );
    }
    haul::cli::run_args(hook, &args)
}
