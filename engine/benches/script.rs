//! Criterion benchmarks of the script language (issue 16): a compiled comparison `a > 3`
//! (target <= 50 ns), a small arithmetic script, and a `script_condition` leaf ticked in a tree.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use haul_engine::{Blackboard, Loader, PortType, Registry, Status, Value, script};

fn bench(c: &mut Criterion) {
    let mut bb = Blackboard::default();
    bb.define("a", PortType::Int, Some(Value::Int(5)));
    bb.define("x", PortType::Float, Some(Value::Float(1.5)));
    let cmp = script::compile("a > 3", &mut bb, &[]).expect("compiles");
    assert_eq!(cmp.eval_bool(&mut bb), Ok(true));
    c.bench_function("script_eval_a_gt_3", |b| {
        b.iter(|| black_box(black_box(&cmp).eval_bool(black_box(&mut bb))))
    });
    let arith = script::compile("(a * 2 + 1 > 7) && x <= 2.0", &mut bb, &[]).expect("compiles");
    assert_eq!(arith.eval_bool(&mut bb), Ok(true));
    c.bench_function("script_eval_arith_logic", |b| {
        b.iter(|| black_box(black_box(&arith).eval_bool(black_box(&mut bb))))
    });

    let reg: Registry<()> = Registry::new();
    let yaml = "blackboard: {a: 5}\ntrees:\n  Main:\n    script_condition: {code: 'a > 3'}\n";
    let mut tree = Loader::new(&reg)
        .load_str(yaml, "bench.yaml")
        .expect("loads");
    assert_eq!(tree.tick(0.0, &mut ()), Status::Success);
    let mut t = 0.0;
    c.bench_function("script_condition_tick", |b| {
        b.iter(|| {
            t += 0.01;
            black_box(tree.tick(black_box(t), &mut ()))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
