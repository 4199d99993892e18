//! The tick path is allocation-free (with tracing off): a counting global allocator sees no
//! allocation while trees of every built-in kind tick, including blackboard writes (`set`
//! copies reference-counted values) and halts.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use haul_engine::{Loader, Registry};

struct Counting;

thread_local! {
    // Per thread: the test harness runs other tests (which load trees) on other threads at the
    // same time, and their allocations are not the tick path's. A `const` initialiser, so the
    // counter itself never allocates.
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

/// Allocations made so far on this thread.
fn allocs() -> usize {
    ALLOCS.with(Cell::get)
}

// SAFETY: forwards to the system allocator unchanged; only counts calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // `try_with`: a thread being torn down has no counter left; its allocations are not ours.
        let _ = ALLOCS.try_with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

const TREE: &str = r#"
blackboard: {mode: lift, n: 0, name: box}
trees:
  Main:
    parallel:
      success_count: -1
      children:
        - repeat:
            cycles: -1
            child:
              reactive_sequence:
                - check: {key: "{n}", op: ">=", value: 0}
                - set: {key: "{label}", value: "{name}"}
                - set: {key: "{pose}", value: {xyz: [1, 2, 3], rpy: [0, 0, 0]}}
                - fallback: [always_failure, {inverter: {child: always_failure}}]
                - timeout: {seconds: 0.5, child: {wait: {seconds: 0.03}}}
        - switch:
            variable: "{mode}"
            cases: [lift, push]
            children:
              - retry: {attempts: -1, child: {scripted: {statuses: [running, failure]}}}
              - always_success
              - always_failure
        - keep_running_until_failure:
            child:
              sequence_with_memory:
                - delay: {seconds: 0.02, child: always_success}
                - run_once: {child: always_success}
                - if_then_else: [always_success, {wait: {seconds: 0.01}}, always_failure]
                - while_do_else: [always_failure, always_success, always_success]
"#;

/// Scripts (issue 16): assignments of numbers and bools, comparisons, ternaries and every
/// attribute evaluate without allocating (only `..` / string `+` build new strings).
const SCRIPTS: &str = r#"
blackboard: {n: 0, x: 0.5, go: true, name: box}
trees:
  Main:
    parallel:
      success_count: -1
      children:
        - repeat:
            cycles: -1
            child:
              sequence:
                _onSuccess: "n += 1"
                _post: "x = x * 0.5 + 1"
                children:
                  - script: {code: "k := n > 3 ? n * 2 : -n; go = !go || k >= 0"}
                  - script_condition: {code: "name == 'box' && 0 <= x < 10"}
                  - precondition: {if: "(n & 1) == 0 || true", child: {always_success: {_skipIf: "n < 0", _failureIf: "x > 100"}}}
        - keep_running_until_failure:
            child: {wait: {seconds: 0.02, _while: "n >= 0", _onHalted: "n = n", _successIf: "false"}}
"#;

#[test]
fn ticking_and_halting_allocate_nothing() {
    let reg: Registry<()> = Registry::new();
    for yaml in [
        TREE,
        SCRIPTS,
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../trees/examples/bench_100.yaml"
        ))
        .expect("bench tree"),
    ] {
        let mut tree = Loader::new(&reg).load_str(yaml, "t.yaml").expect("loads");
        // One warm-up tick: nothing is lazily allocated later either, but keep the count clean.
        tree.tick(0.0, &mut ());
        let before = allocs();
        for k in 1..2000 {
            tree.tick(k as f64 * 0.01, &mut ());
        }
        tree.halt(&mut ());
        let after = allocs();
        assert_eq!(
            after - before,
            0,
            "the tick path allocated {} times",
            after - before
        );
    }
}
