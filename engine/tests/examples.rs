//! The example trees that use only built-in nodes load and run to success.

use std::path::Path;

use haul_engine::{Loader, Registry, Status, Value};

/// `trees/examples/loops.yaml` (the tour of `docs/tree-authoring.md`, "More BehaviorTree.CPP
/// nodes") succeeds and reports strategy "loops".
#[test]
fn loops_example_runs_to_success() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../trees/examples/loops.yaml");
    let reg: Registry<()> = Registry::new();
    let mut tree = match Loader::new(&reg).load_file(&path) {
        Ok(t) => t,
        Err(e) => panic!("loops.yaml did not load:\n{e}"),
    };
    let mut status = Status::Running;
    let mut ticks = 0;
    while status == Status::Running && ticks < 100 {
        status = tree.tick(ticks as f64 * 0.01, &mut ());
        ticks += 1;
    }
    assert_eq!(status, Status::Success, "after {ticks} ticks");
    let bb = tree.blackboard();
    assert_eq!(
        bb.get_by_name("strategy"),
        Some(&Value::Str("loops".into()))
    );
    assert_eq!(bb.get_by_name("last"), Some(&Value::Float(0.3)));
    assert_eq!(bb.get_by_name("recovered"), None);
    // Ticks 1-4: the loop (one waypoint per tick, then empty); 4-6: parallel_all (the int
    // loop pops 1, then 2, then is empty); 6-8: async_sequence, one child per tick.
    assert_eq!(ticks, 8);
}
