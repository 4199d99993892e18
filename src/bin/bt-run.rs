//! `bt-run`: runs a haul mission tree. See `bt-run --help`.

use std::process::ExitCode;

fn main() -> ExitCode {
    // Tracing events (RUST_LOG=haul_engine=trace) go to stderr; stdout ends with the summary.
    let _ = tracing_subscriber::fmt()
        .with_env_filter(tracing_subscriber::EnvFilter::from_default_env())
        .with_writer(std::io::stderr)
        .try_init();
    haul::cli::main_with(haul::NoWorld)
}
