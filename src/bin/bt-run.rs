//! `bt-run`: runs a haul mission tree. See `bt-run --help`.

use std::process::ExitCode;

use clap::Parser;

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
    // Robot trees run against the simulator, built from the checkout bt-run is started in;
    // a tree of built-in nodes needs no simulator (and no --object); a robot tree without
    // --object runs in an empty world (the robot alone). --check and --to-xml only load, but
    // know the robot leaves.
    if args.object.is_some()
        || args.list_nodes
        || args.check
        || args.to_xml.is_some()
        || haul::cli::needs_robot(&args)
    {
        haul::cli::run_args(
            haul::sim_world::SimHook::new(".").with_noise(args.noise),
            &args,
        )
    } else {
        haul::cli::run_args(haul::NoWorld, &args)
    }
}
