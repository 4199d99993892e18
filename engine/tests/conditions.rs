//! Script nodes and pre/post-condition attributes, tick by tick, against BehaviorTree.CPP v4:
//! `src/tree_node.cpp` (`executeTick`, `checkPreConditions`, `checkPostConditions`,
//! `haltNode`), `include/behaviortree_cpp/actions/script_node.h`, `script_condition.h`,
//! `decorators/script_precondition.h`, and its `tests/gtest_preconditions.cpp`.

mod common;

use common::{Log, load, registry};
use haul_engine::{Loader, Registry, Status, Tree, Value};

/// Ticks `tree` `n` times (t = 0, 0.01, ...) and returns each root status with the calls.
fn ticks(tree: &mut Tree<Log>, n: usize) -> Vec<(Status, String)> {
    let mut out = Vec::new();
    for k in 0..n {
        let mut log = Log::new();
        let s = tree.tick(k as f64 * 0.01, &mut log);
        out.push((s, log.join(",")));
    }
    out
}

fn tree(yaml: &str) -> Tree<Log> {
    load(&registry(), yaml)
}

fn get(t: &Tree<Log>, key: &str) -> Option<Value> {
    t.blackboard().get_by_name(key).cloned()
}

fn s(x: &str) -> Value {
    Value::Str(x.into())
}

/// `ScriptNode::tick`: runs the code, returns SUCCESS; writes are traced.
#[test]
fn script_runs_its_statements_and_succeeds() {
    let mut t = tree("script: {code: \"a := 1; b := a + 2; msg := 'hi'\"}");
    t.set_tracing(true);
    assert_eq!(ticks(&mut t, 1)[0].0, Status::Success);
    assert_eq!(get(&t, "b"), Some(Value::Int(3)));
    assert_eq!(get(&t, "msg"), Some(s("hi")));
    let writes = t
        .take_events()
        .iter()
        .filter(|e| matches!(e, haul_engine::TraceEvent::Write { .. }))
        .count();
    assert_eq!(writes, 3);
}

/// BehaviorTree.CPP throws when a script fails to evaluate; here the node fails (with a
/// warning) and the tree goes on.
#[test]
fn script_that_fails_to_evaluate_fails() {
    let mut t = tree("blackboard: {d: 0}\ntrees:\n  Main:\n    script: {code: 'x := 1 / d'}\n");
    assert_eq!(ticks(&mut t, 1)[0].0, Status::Failure);
    assert_eq!(get(&t, "x"), None);
}

/// `ScriptCondition::tick`: SUCCESS if the script is true, FAILURE otherwise.
#[test]
fn script_condition_succeeds_when_true() {
    let yaml = "blackboard: {a: 5, name: bob}\ntrees:\n  Main:\n    sequence:\n      - script_condition: {code: 'a > 3 && name == \"bob\"'}\n";
    // (`"bob"` is not a script string: strings are single-quoted, so this one fails to load.)
    assert!(Loader::new(&registry()).load_str(yaml, "t.yaml").is_err());
    let mut t = tree(
        "blackboard: {a: 5, name: bob}\ntrees:\n  Main:\n    sequence:\n      - script_condition: {code: \"a > 3 && name == 'bob'\"}\n",
    );
    assert_eq!(ticks(&mut t, 1)[0].0, Status::Success);
    let mut t =
        tree("blackboard: {a: 2}\ntrees:\n  Main:\n    script_condition: {code: 'a > 3'}\n");
    assert_eq!(ticks(&mut t, 1)[0].0, Status::Failure);
}

/// `PreconditionNode`: if true the child is ticked; if false `else` (FAILURE by default).
#[test]
fn precondition_ticks_child_or_returns_else() {
    let mut t = tree(
        "blackboard: {a: 1}\ntrees:\n  Main:\n    precondition: {if: 'a == 1', child: {probe: {label: c}}}\n",
    );
    assert_eq!(ticks(&mut t, 1)[0], (Status::Success, "c.on_start".into()));
    let mut t = tree(
        "blackboard: {a: 2}\ntrees:\n  Main:\n    precondition: {if: 'a == 1', child: {probe: {label: c}}}\n",
    );
    assert_eq!(ticks(&mut t, 1)[0], (Status::Failure, "".into()));
    let mut t = tree(
        "blackboard: {a: 2}\ntrees:\n  Main:\n    precondition: {if: 'a == 1', else: running, child: {probe: {label: c}}}\n",
    );
    assert_eq!(
        ticks(&mut t, 2),
        vec![(Status::Running, "".into()), (Status::Running, "".into())]
    );
}

/// `ChecksConditionOnce`: once the child runs, the condition is not re-evaluated until the
/// child completes. A side branch flips `a` at t = 0.02; the child keeps running.
#[test]
fn precondition_checks_its_condition_only_until_the_child_starts() {
    let mut t = tree(
        r#"
blackboard: {a: 1}
trees:
  Main:
    parallel:
      success_count: 1
      children:
        - precondition:
            if: 'a == 1'
            child: {probe: {label: c, statuses: [running, running, running, running, success]}}
        - sequence:
            - wait: {seconds: 0.015}
            - script: {code: 'a = 2'}
            - probe: {label: side, statuses: [running]}
"#,
    );
    let r = ticks(&mut t, 5);
    assert_eq!(r[3].1, "c.on_running,side.on_running");
    assert_eq!(r[4].0, Status::Success);
    assert_eq!(get(&t, "a"), Some(Value::Int(2)));
}

/// `Preconditions.SkippedSequence` / `checkPreConditions`: a true `_skipIf` returns SKIPPED
/// without ticking the node; a sequence moves past it; all children skipped = SKIPPED.
#[test]
fn skip_if_skips_the_node_and_the_sequence_moves_on() {
    let mut t = tree(
        "blackboard: {a: 1}\ntrees:\n  Main:\n    sequence:\n      - probe: {label: x, _skipIf: 'a == 1'}\n      - probe: {label: y}\n",
    );
    assert_eq!(ticks(&mut t, 1)[0], (Status::Success, "y.on_start".into()));
    let mut t = tree(
        "blackboard: {a: 1}\ntrees:\n  Main:\n    sequence:\n      - probe: {label: x, _skipIf: 'a == 1'}\n      - always_success: {_skipIf: 'true'}\n",
    );
    assert_eq!(ticks(&mut t, 1)[0], (Status::Skipped, "".into()));
    let mut t =
        tree("blackboard: {a: 0}\ntrees:\n  Main:\n    probe: {label: x, _skipIf: 'a == 1'}\n");
    assert_eq!(ticks(&mut t, 1)[0], (Status::Success, "x.on_start".into()));
}

/// `checkPreConditions` order: `_failureIf`, `_successIf`, `_skipIf`; the node is not ticked.
#[test]
fn failure_if_then_success_if_then_skip_if() {
    let mut t = tree("probe: {label: x, _failureIf: 'true', _successIf: 'true', _skipIf: 'true'}");
    assert_eq!(ticks(&mut t, 1)[0], (Status::Failure, "".into()));
    let mut t = tree("probe: {label: x, _skipIf: 'true', _successIf: 'true'}");
    assert_eq!(ticks(&mut t, 1)[0], (Status::Success, "".into()));
    let mut t = tree("probe: {label: x, _failureIf: 'false', _skipIf: '1'}");
    assert_eq!(ticks(&mut t, 1)[0], (Status::Skipped, "".into()));
}

/// `Issue615_NoSkipWhenRunning`: `_skipIf` / `_successIf` / `_failureIf` are evaluated only
/// when the node is idle, not while it runs.
#[test]
fn pre_conditions_other_than_while_are_not_checked_while_running() {
    let mut t = tree(
        r#"
blackboard: {a: 0}
trees:
  Main:
    parallel:
      success_count: 1
      children:
        - probe: {label: x, statuses: [running, running, running, running, success], _skipIf: 'a == 1', _failureIf: 'a == 1'}
        - sequence:
            - wait: {seconds: 0.015}
            - script: {code: 'a = 1'}
            - probe: {label: side, statuses: [running]}
"#,
    );
    let r = ticks(&mut t, 5);
    assert_eq!(r[3].1, "x.on_running,side.on_running");
    assert_eq!(r[4].0, Status::Success);
}

/// `_while` false when idle = SKIPPED; false while running = the node is halted
/// (`WhileCallsOnHalt`: `_onHalted` runs) and returns SKIPPED.
#[test]
fn while_skips_and_halts_a_running_node_when_false() {
    let mut t =
        tree("blackboard: {go: false}\ntrees:\n  Main:\n    probe: {label: x, _while: go}\n");
    assert_eq!(ticks(&mut t, 1)[0], (Status::Skipped, "".into()));
    let mut t = tree(
        r#"
blackboard: {go: true, halted: 0}
trees:
  Main:
    parallel:
      success_count: 1
      children:
        - probe: {label: x, statuses: [running], _while: go, _onHalted: 'halted += 1'}
        - sequence:
            - wait: {seconds: 0.015}
            - script: {code: 'go = false'}
            - probe: {label: side, statuses: [running]}
"#,
    );
    let r = ticks(&mut t, 4);
    assert_eq!(r[2].1, "x.on_running,side.on_start");
    assert_eq!(r[3].1, "x.on_halted,side.on_running");
    assert_eq!(get(&t, "halted"), Some(Value::Int(1)));
}

/// `checkPostConditions`: `_onSuccess` or `_onFailure`, then `_post`, when the node
/// completes; nothing while it runs.
#[test]
fn post_conditions_run_on_completion_in_order() {
    let mut t = tree(
        "blackboard: {log: ''}\ntrees:\n  Main:\n    probe: {label: x, statuses: [running, success], _onSuccess: \"log = log .. 'S'\", _onFailure: \"log = log .. 'F'\", _post: \"log = log .. 'P'\"}\n",
    );
    let r = ticks(&mut t, 1);
    assert_eq!(r[0].0, Status::Running);
    assert_eq!(get(&t, "log"), Some(s("")));
    ticks(&mut t, 1);
    assert_eq!(get(&t, "log"), Some(s("SP")));
    let mut t = tree(
        "blackboard: {log: ''}\ntrees:\n  Main:\n    always_failure: {_onSuccess: \"log = log .. 'S'\", _onFailure: \"log = log .. 'F'\", _post: \"log = log .. 'P'\"}\n",
    );
    ticks(&mut t, 1);
    assert_eq!(get(&t, "log"), Some(s("FP")));
}

/// `executeTick`: post-conditions run on a status set by a pre-condition too (not on SKIPPED).
#[test]
fn post_conditions_follow_a_pre_condition_result() {
    let mut t = tree("always_failure: {_successIf: 'true', _onSuccess: 'done := true'}");
    assert_eq!(ticks(&mut t, 1)[0].0, Status::Success);
    assert_eq!(get(&t, "done"), Some(Value::Bool(true)));
    let mut t = tree(
        "blackboard: {done: false}\ntrees:\n  Main:\n    always_success: {_skipIf: 'true', _post: 'done = true'}\n",
    );
    assert_eq!(ticks(&mut t, 1)[0].0, Status::Skipped);
    assert_eq!(get(&t, "done"), Some(Value::Bool(false)));
}

/// Attributes work on controls and on subtrees (any node, as `TreeNode`).
#[test]
fn attributes_on_controls_and_subtrees() {
    let mut t = tree(
        r#"
main_tree: Main
blackboard: {n: 0}
trees:
  Main:
    sequence:
      _onSuccess: 'n += 10'
      children:
        - subtree: {tree: Inner, _skipIf: 'n > 100', _post: 'n += 1'}
  Inner:
    probe: {label: inner}
"#,
    );
    assert_eq!(
        ticks(&mut t, 1)[0],
        (Status::Success, "inner.on_start".into())
    );
    assert_eq!(get(&t, "n"), Some(Value::Int(11)));
}

/// Scripts in subtrees read and write through the subtree's remapped ports; `@key` is the
/// main tree's key.
#[test]
fn scripts_use_subtree_scopes() {
    let mut t = tree(
        r#"
main_tree: Main
blackboard: {outer: 1, g: 5}
trees:
  Main:
    subtree: {tree: Inner, ports: {v: "{outer}"}}
  Inner:
    script: {code: 'v = v + @g'}
"#,
    );
    assert_eq!(ticks(&mut t, 1)[0].0, Status::Success);
    assert_eq!(get(&t, "outer"), Some(Value::Int(6)));
}

/// `registerScriptingEnum`: registered names are ints in scripts.
#[test]
fn registered_enums_are_ints_in_scripts() {
    let mut reg: Registry<Log> = registry();
    reg.register_script_enums(&[("RED", 1), ("BLUE", 3)])
        .unwrap();
    assert!(reg.register_script_enum("RED", 2).is_err());
    assert!(reg.register_script_enum("not valid", 2).is_err());
    let mut t = Loader::new(&reg)
        .load_str(
            "script: {code: 'color := BLUE; is_blue := color == 3'}",
            "t.yaml",
        )
        .unwrap();
    assert_eq!(t.tick(0.0, &mut Log::new()), Status::Success);
    assert_eq!(
        t.blackboard().get_by_name("is_blue"),
        Some(&Value::Bool(true))
    );
}

/// A value written by `set` or an output port can be updated with `=`; `check` still works.
#[test]
fn scripts_interoperate_with_set_and_check() {
    let mut t = tree(
        "sequence:\n  - set: {key: '{k}', value: 2}\n  - script: {code: 'k = k * 21'}\n  - check: {key: '{k}', value: 42}\n",
    );
    assert_eq!(ticks(&mut t, 1)[0].0, Status::Success);
}

/// `trees/examples/scripts.yaml` (the documented example) runs to success without a simulator.
#[test]
fn the_scripts_example_runs() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../trees/examples/scripts.yaml");
    let reg = registry();
    let mut t = Loader::new(&reg)
        .load_file(&path)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut log = Log::new();
    let mut last = Status::Running;
    for k in 0..20 {
        last = t.tick(k as f64 * 0.01, &mut log);
        if last != Status::Running {
            break;
        }
    }
    assert_eq!(last, Status::Success);
    assert_eq!(get(&t, "tries"), Some(Value::Int(3)));
    assert_eq!(get(&t, "status"), Some(s("done after 3 tries")));
    match get(&t, "battery") {
        Some(Value::Float(b)) => assert!((b - 0.8).abs() < 1e-9),
        other => panic!("battery is {other:?}"),
    }
    assert_eq!(get(&t, "halted"), None);
}

/// `FallbackNode` / `ReactiveSequence` / `ParallelNode` with a child skipped by `_skipIf`:
/// fallback and reactive sequence move past it and return SKIPPED when every child was
/// skipped (`skipped_count == children_count`); a parallel counts skipped children apart: with
/// `success_count: -1` they count towards success (so all skipped = SUCCESS, the threshold
/// being checked first in `ParallelNode::tick`), with a positive count all skipped = SKIPPED.
#[test]
fn controls_treat_attribute_skips_as_bt_cpp() {
    let cases = [
        (
            "fallback: {children: [{always_failure: {_skipIf: 'true'}}, {probe: {label: y, statuses: [failure]}}]}",
            Status::Failure,
            "y.on_start",
        ),
        (
            "fallback: {children: [{always_failure: {_skipIf: 'true'}}, {always_success: {_skipIf: 'true'}}]}",
            Status::Skipped,
            "",
        ),
        (
            "reactive_sequence: {children: [{always_failure: {_skipIf: 'true'}}, {probe: {label: y}}]}",
            Status::Success,
            "y.on_start",
        ),
        (
            "reactive_sequence: {children: [{always_failure: {_skipIf: 'true'}}]}",
            Status::Skipped,
            "",
        ),
        (
            "parallel: {children: [{always_failure: {_skipIf: 'true'}}, {probe: {label: y}}]}",
            Status::Success,
            "y.on_start",
        ),
        (
            "parallel: {children: [{always_failure: {_skipIf: 'true'}}, {always_failure: {_while: 'false'}}]}",
            Status::Success,
            "",
        ),
        (
            "parallel: {success_count: 1, children: [{always_failure: {_skipIf: 'true'}}, {always_failure: {_while: 'false'}}]}",
            Status::Skipped,
            "",
        ),
        (
            "inverter: {child: {always_failure: {_skipIf: 'true'}}}",
            Status::Skipped,
            "",
        ),
    ];
    for (yaml, status, calls) in cases {
        let mut t = tree(yaml);
        assert_eq!(ticks(&mut t, 1)[0], (status, calls.to_string()), "{yaml}");
    }
}

/// A key written only by a script takes the type the script stores, so its readers are
/// type-checked at load (`k := n * 2` makes `k` an int: comparing it with a string is refused).
#[test]
fn keys_written_only_by_scripts_are_typed() {
    let reg = registry();
    let bad = "blackboard: {n: 1}\ntrees:\n  Main:\n    sequence:\n      - script: {code: 'k := n * 2; j := k + 1'}\n      - script_condition: {code: \"j == 'x'\"}\n";
    let e = Loader::new(&reg)
        .load_str(bad, "t.yaml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("t.yaml:6:37: error: `code` of `script_condition`: `==` cannot compare an int with a string"), "{e}");
    let mut t = tree(
        "blackboard: {n: 1}\ntrees:\n  Main:\n    sequence:\n      - script: {code: 'k := n * 2; j := k + 1'}\n      - script_condition: {code: 'j == 3'}\n",
    );
    assert_eq!(ticks(&mut t, 1)[0].0, Status::Success);
    assert_eq!(
        t.blackboard()
            .slot_type(t.blackboard().slot_by_name("j").unwrap()),
        haul_engine::PortType::Int
    );
}

/// Attributes on the BehaviorTree.CPP-parity nodes: a true `_skipIf` skips a whole
/// `async_sequence` (and is not re-checked once it runs); `_while` reads the value a
/// `loop_int` writes and halts the running loop once false (`_onHalted` runs once).
#[test]
fn attributes_on_async_sequence_and_loop_int() {
    let seq = |a: i64| {
        tree(&format!(
            "blackboard: {{a: {a}}}\ntrees:\n  Main:\n    sequence:\n      - async_sequence: {{_skipIf: 'a == 1', children: [{{probe: {{label: x}}}}, {{probe: {{label: y}}}}]}}\n      - probe: {{label: z}}\n"
        ))
    };
    assert_eq!(
        ticks(&mut seq(1), 1)[0],
        (Status::Success, "z.on_start".into())
    );
    assert_eq!(
        ticks(&mut seq(0), 2),
        vec![
            (Status::Running, "x.on_start".into()),
            (Status::Success, "y.on_start,z.on_start".into())
        ]
    );
    let mut t = tree(
        r#"
blackboard: {v: 0, halted: 0}
trees:
  Main:
    loop_int: {queue: "1;2;3", value: "{v}", _while: 'v < 2', _onHalted: 'halted += 1', child: always_success}
"#,
    );
    let r: Vec<Status> = ticks(&mut t, 4).into_iter().map(|(s, _)| s).collect();
    assert_eq!(
        r,
        vec![
            Status::Running,
            Status::Running,
            Status::Skipped,
            Status::Skipped
        ]
    );
    assert_eq!(get(&t, "v"), Some(Value::Int(2)));
    assert_eq!(get(&t, "halted"), Some(Value::Int(1)));
}
