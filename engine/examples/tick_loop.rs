//! Ticks the 100-node benchmark tree N times (default 1e6) and prints the wall time per node
//! tick. Run under `perf stat -e task-clock,cycles,instructions` to get CPU time and cycles per
//! node tick on a loaded machine, where criterion's wall-clock figures include waiting for a
//! core: `cargo run --release -p haul-engine --example tick_loop -- 1000000`.

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use haul_engine::{Loader, Registry};

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../trees/examples/bench_100.yaml");
    let reg: Registry<()> = Registry::new();
    let mut tree = match Loader::new(&reg).load_file(&path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    let nodes = tree.node_count() as f64;
    let start = Instant::now();
    for k in 0..n {
        black_box(tree.tick(black_box(k as f64 * 0.01), &mut ()));
    }
    let s = start.elapsed().as_secs_f64();
    println!(
        "{n} ticks x {nodes} nodes: {:.2} ns per node tick (wall)",
        s * 1e9 / (n as f64 * nodes)
    );
}
