//! Criterion benchmarks of issue 2: tick overhead per node of the 100-node tree, and load +
//! validate of the same tree from its YAML file (`trees/examples/bench_100.yaml`).

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use haul_engine::{Loader, Registry, Status};

fn tree_file() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../trees/examples/bench_100.yaml")
}

fn bench(c: &mut Criterion) {
    let reg: Registry<()> = Registry::new();
    let path = tree_file();
    let mut tree = Loader::new(&reg)
        .load_file(&path)
        .expect("bench tree loads");
    assert_eq!(tree.node_count(), 100);
    let mut t = 0.0;
    assert_eq!(tree.tick(t, &mut ()), Status::Success);
    // One iteration = one tick of the root = 100 node ticks (every node is ticked once).
    c.bench_function("tick_100_nodes", |b| {
        b.iter(|| {
            t += 0.01;
            black_box(tree.tick(black_box(t), &mut ()))
        })
    });
    c.bench_function("load_validate_100_nodes", |b| {
        b.iter(|| {
            black_box(
                Loader::new(&reg)
                    .load_file(black_box(&path))
                    .map(|t| t.node_count()),
            )
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
