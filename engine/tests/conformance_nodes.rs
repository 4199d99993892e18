//! Conformance with BehaviorTree.CPP 4.10 of the nodes added for parity: `async_sequence`,
//! `async_fallback`, `parallel_all`, `try_catch`, the loops over a queue, `unset_blackboard`,
//! `was_entry_updated`, `skip_unless_updated` and `wait_value_update`, plus the built-in leaves.
//! Each test compares, tick by tick, the root's result and the leaves' lifecycle calls with
//! what the cited BehaviorTree.CPP source does.

mod common;

use common::{load, registry, ticks, ticks_of};
use haul_engine::{Status, Value};

fn lines(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// `src/controls/sequence_node.cpp` with `asynch_` (registered as `AsyncSequence`): a child
/// that succeeded from idle ends the tick with RUNNING while children remain.
#[test]
fn async_sequence_ticks_one_synchronous_child_per_tick() {
    let out = ticks(
        "async_sequence: [{probe: {label: a}}, {probe: {label: b}}, {probe: {label: c}}]",
        3,
    );
    assert_eq!(
        out,
        lines(&[
            "running: a.on_start",
            "running: b.on_start",
            "success: c.on_start"
        ])
    );
}

/// `src/controls/fallback_node.cpp` with `asynch_` (`AsyncFallback`): a child that failed
/// from idle ends the tick with RUNNING while children remain; a success ends the node.
#[test]
fn async_fallback_ticks_one_failing_child_per_tick() {
    let out = ticks(
        "async_fallback: [{probe: {label: a, statuses: [failure]}}, {probe: {label: b, statuses: [failure]}}, {probe: {label: c}}]",
        3,
    );
    assert_eq!(
        out,
        lines(&[
            "running: a.on_start",
            "running: b.on_start",
            "success: c.on_start"
        ])
    );
}

/// `src/controls/parallel_all_node.cpp`: every unfinished child is ticked until all finished
/// (a finished child is not ticked again); then it fails if `max_failures` children failed.
#[test]
fn parallel_all_waits_for_every_child_then_applies_max_failures() {
    let tree = |mf: i64| {
        format!(
            r#"
parallel_all:
  max_failures: {mf}
  children:
    - probe: {{label: a}}
    - probe: {{label: b, statuses: [running, failure]}}
    - probe: {{label: c, statuses: [running, running, success]}}
"#
        )
    };
    let expect = |last: &str| {
        lines(&[
            "running: a.on_start, b.on_start, c.on_start",
            "running: b.on_running, c.on_running",
            &format!("{last}: c.on_running"),
        ])
    };
    assert_eq!(ticks(&tree(1), 3), expect("failure"));
    assert_eq!(ticks(&tree(2), 3), expect("success"));
    // -1 = all children must fail.
    assert_eq!(ticks(&tree(-1), 3), expect("success"));
}

/// `src/controls/try_catch_node.cpp`: the try children run as a sequence; when one fails they
/// are reset and the catch child is ticked in the same tick; when it finishes the node fails.
#[test]
fn try_catch_runs_the_catch_child_after_a_failure_and_then_fails() {
    let out = ticks(
        r#"
try_catch:
  - probe: {label: a}
  - probe: {label: b, statuses: [failure]}
  - probe: {label: never}
  - probe: {label: catch, statuses: [running, success]}
"#,
        3,
    );
    assert_eq!(
        out,
        lines(&[
            "running: a.on_start, b.on_start, catch.on_start",
            "failure: catch.on_running",
            "running: a.on_start, b.on_start, catch.on_start",
        ])
    );
    let ok = ticks(
        "try_catch: [{probe: {label: a}}, {probe: {label: catch}}]",
        1,
    );
    assert_eq!(ok, lines(&["success: a.on_start"]));
}

/// `src/controls/try_catch_node.cpp` (`halt`): with `catch_on_halt: true`, halting the node
/// while a try child runs halts it and ticks the catch child once (halted if still running).
#[test]
fn try_catch_with_catch_on_halt_ticks_the_catch_child_when_halted() {
    let reg = registry();
    let yaml = |coh: bool| {
        format!(
            "try_catch: {{catch_on_halt: {coh}, children: [{{probe: {{label: t, statuses: [running]}}}}, {{probe: {{label: catch, statuses: [running]}}}}]}}"
        )
    };
    for (coh, expect) in [
        (
            true,
            vec!["t.on_halted", "catch.on_start", "catch.on_halted"],
        ),
        (false, vec!["t.on_halted"]),
    ] {
        let mut tree = load(&reg, &yaml(coh));
        assert_eq!(ticks_of(&mut tree, 1), lines(&["running: t.on_start"]));
        let mut log = common::Log::new();
        tree.halt(&mut log);
        assert_eq!(log, expect, "catch_on_halt: {coh}");
        assert!(tree.statuses().iter().all(|s| *s == Status::Idle));
    }
}

/// Ticks `yaml` and returns, per tick, the root's result and the blackboard value of `key`.
fn values(yaml: &str, key: &str, n: usize) -> Vec<(Status, Option<Value>)> {
    let reg = registry();
    let mut tree = load(&reg, yaml);
    let mut log = common::Log::new();
    (0..n)
        .map(|k| {
            let s = tree.tick(k as f64 * 0.01, &mut log);
            (s, tree.blackboard().get_by_name(key).cloned())
        })
        .collect()
}

/// `include/behaviortree_cpp/decorators/loop_node.h`: each tick pops one value into `value`
/// and ticks the child, returning RUNNING (even after the last value); the next tick finds the
/// queue empty and returns `if_empty`. A literal queue is `;`-separated.
#[test]
fn loop_int_pops_one_value_per_tick_then_returns_if_empty() {
    let out = values(
        "loop_int: {queue: \"1;2;3\", value: \"{v}\", child: always_success}",
        "v",
        5,
    );
    let i = |x| Some(Value::Int(x));
    assert_eq!(
        out,
        vec![
            (Status::Running, i(1)),
            (Status::Running, i(2)),
            (Status::Running, i(3)),
            (Status::Success, i(3)),
            // The root was reset: a new run copies the literal queue again.
            (Status::Running, i(1)),
        ]
    );
}

/// `include/behaviortree_cpp/decorators/loop_node.h`: a queue read from the blackboard as a
/// vector is copied when the loop starts; a failing child fails the loop; an empty queue
/// returns `if_empty` at once.
#[test]
fn loop_double_reads_a_blackboard_list_and_fails_with_its_child() {
    let out = values(
        r#"
blackboard: {q: [1.5, 2]}
trees:
  Main:
    loop_double: {queue: "{q}", value: "{x}", child: always_success}
"#,
        "x",
        3,
    );
    let f = |x| Some(Value::Float(x));
    assert_eq!(
        out,
        vec![
            (Status::Running, f(1.5)),
            (Status::Running, f(2.0)),
            (Status::Success, f(2.0))
        ]
    );
    let fail = ticks(
        "loop_string: {queue: \"a;b\", value: \"{s}\", child: {probe: {label: c, statuses: [failure]}}}",
        1,
    );
    assert_eq!(fail, lines(&["failure: c.on_start"]));
    let empty = ticks(
        "loop_bool: {queue: \"\", if_empty: failure, value: \"{b}\", child: {probe: {label: c}}}",
        1,
    );
    assert_eq!(empty, lines(&["failure: "]));
    let bools = values(
        "loop_bool: {queue: \"true;false\", value: \"{b}\", child: always_success}",
        "b",
        2,
    );
    assert_eq!(bools[1], (Status::Running, Some(Value::Bool(false))));
}

/// `include/behaviortree_cpp/decorators/loop_node.h`: while the child runs no value is
/// popped; the next value is popped only after the child finished.
#[test]
fn loop_string_waits_for_a_running_child_before_popping_the_next_value() {
    let out = values(
        "loop_string: {queue: [a, b], value: \"{s}\", child: {probe: {label: c, statuses: [running, success]}}}",
        "s",
        4,
    );
    let s = |x: &str| Some(Value::Str(x.into()));
    assert_eq!(
        out,
        vec![
            (Status::Running, s("a")),
            (Status::Running, s("a")),
            (Status::Running, s("b")),
            (Status::Running, s("b")),
        ]
    );
}

/// `include/behaviortree_cpp/actions/unset_blackboard_node.h`: the entry is removed and the
/// node succeeds; a later read finds it unset.
#[test]
fn unset_blackboard_removes_the_value_and_succeeds() {
    let reg = registry();
    let mut tree = load(
        &reg,
        r#"
blackboard: {x: 1}
trees:
  Main:
    sequence:
      - check: {key: "{x}", value: 1}
      - unset_blackboard: {key: "{x}"}
      - inverter: {child: {check: {key: "{x}", value: 1}}}
      # src/actions/updated_action.cpp: an entry that does not exist is not updated.
      - inverter: {child: {was_entry_updated: {entry: "{x}"}}}
"#,
    );
    assert_eq!(tree.tick(0.0, &mut common::Log::new()), Status::Success);
    assert_eq!(tree.blackboard().get_by_name("x"), None);
}

/// `src/actions/updated_action.cpp`: success when the entry's sequence id differs from the
/// one seen last (0 at first, so an initial value counts as an update), failure otherwise.
#[test]
fn was_entry_updated_succeeds_once_per_write() {
    // The writer writes `x` only on the tick at 0.02 s, after the check ran.
    let out = ticks(
        r#"
blackboard: {x: 0}
trees:
  Main:
    reactive_sequence:
      - force_success: {child: {sequence: [{was_entry_updated: {entry: "{x}"}}, {sync_probe: {label: seen}}]}}
      - sequence: [{wait: {seconds: 0.015}}, {set: {key: "{x}", value: 1}}]
      - probe: {label: keep, statuses: [running]}
"#,
        5,
    );
    assert_eq!(
        out,
        lines(&[
            "running: seen.tick",
            "running: ",
            "running: keep.on_start",
            "running: seen.tick, keep.on_halted",
            "running: ",
        ])
    );
}

/// `src/decorators/updated_decorator.cpp` (`SkipUnlessUpdated`): the child is ticked only when
/// the entry was updated since the last look, else the node returns SKIPPED.
#[test]
fn skip_unless_updated_skips_until_the_entry_is_written() {
    let out = ticks(
        r#"
blackboard: {x: 0}
trees:
  Main:
    reactive_sequence:
      - skip_unless_updated: {entry: "{x}", child: {sync_probe: {label: seen}}}
      - sequence: [{wait: {seconds: 0.015}}, {set: {key: "{x}", value: 1}}]
      - probe: {label: keep, statuses: [running]}
"#,
        4,
    );
    assert_eq!(
        out,
        lines(&[
            "running: seen.tick",
            "running: ",
            "running: keep.on_start",
            "running: seen.tick, keep.on_halted",
        ])
    );
}

/// `src/decorators/updated_decorator.cpp` (`WaitValueUpdate`): RUNNING until the entry is
/// written (an unset entry is not an update), then the child is ticked.
#[test]
fn wait_value_update_runs_until_the_entry_is_written() {
    let out = ticks(
        r#"
parallel:
  success_count: -1
  children:
    - wait_value_update: {entry: "{x}", child: {sync_probe: {label: seen}}}
    - sequence: [{wait: {seconds: 0.015}}, {set: {key: "{x}", value: 1}}, {probe: {label: keep, statuses: [running]}}]
"#,
        4,
    );
    assert_eq!(
        out,
        lines(&[
            "running: ",
            "running: ",
            "running: keep.on_start",
            "running: seen.tick, keep.on_running",
        ])
    );
}

/// The built-in leaves: `set` and `check` (`SetBlackboard` and a comparison as a
/// `ScriptCondition` would do, both synchronous: run on every tick), `wait` (`Sleep`,
/// `src/actions/sleep_node.cpp`: running until the time passed) and `scripted`.
#[test]
fn builtin_leaves_tick_by_tick() {
    let out = values(
        r#"
sequence:
  - set: {key: "{n}", value: 2}
  - check: {key: "{n}", op: ">=", value: 2}
  - wait: {seconds: 0.01}
  - scripted: {statuses: [running, failure]}
"#,
        "n",
        4,
    );
    let n = Some(Value::Int(2));
    assert_eq!(
        out,
        vec![
            (Status::Running, n.clone()),
            (Status::Running, n.clone()),
            (Status::Failure, n.clone()),
            // New run: set and check run again, wait starts over.
            (Status::Running, n),
        ]
    );
    assert_eq!(
        ticks("sequence: [always_failure]", 2),
        lines(&["failure: ", "failure: "])
    );
}
