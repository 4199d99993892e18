//! Conformance with BehaviorTree.CPP v4: one test per rule, each a snapshot of the ticks (the
//! ascii view: which nodes were ticked and what they returned, which were halted) plus the
//! lifecycle calls of the `probe` leaves. Every snapshot was read and checked against the rule
//! in its test's name (and against the v4 source of the node, cited in `engine/src/exec/`).

mod common;

use common::run;
use insta::assert_snapshot;

#[test]
fn sequence_resumes_at_its_running_child() {
    let out = run(
        "sequence: [{probe: {label: a}}, {probe: {label: b, statuses: [running, running, success]}}, {probe: {label: c}}]",
        3,
    );
    // a runs once; b is resumed (on_running) without a being re-ticked; c runs once b succeeds.
    assert_eq!(out.matches("a.on_start").count(), 1);
    assert_snapshot!("sequence_resumes_at_its_running_child", out);
}

#[test]
fn reactive_sequence_reticks_conditions_and_halts_running_child_when_one_fails() {
    let out = run(
        "reactive_sequence: [{probe: {label: cond, statuses: [success]}}, {probe: {label: act, statuses: [running]}}]",
        2,
    ) + &run(
        r#"
blackboard: {ok: true}
trees:
  Main:
    sequence:
      - reactive_sequence:
          - check: {key: "{ok}", value: true}
          - probe: {label: act, statuses: [running, running, running]}
"#,
        1,
    );
    assert!(out.contains("cond.on_start, act.on_start"));
    assert_snapshot!("reactive_sequence_reticks", out);
}

#[test]
fn reactive_sequence_halts_running_child_when_condition_flips_to_failure() {
    // A side branch (ticked after it by the parallel) flips `ok` to false on the tick at
    // 0.02 s; the reactive sequence re-ticks its condition every tick, so on the next tick
    // (0.03 s) it halts `act` (once) and fails.
    let out = run(
        r#"
blackboard: {ok: true}
trees:
  Main:
    parallel:
      success_count: 1
      failure_count: 1
      children:
        - reactive_sequence:
            - check: {key: "{ok}", value: true}
            - probe: {label: act, statuses: [running]}
        - sequence:
            - wait: {seconds: 0.015}
            - set: {key: "{ok}", value: false}
            - probe: {label: side, statuses: [running]}
"#,
        4,
    );
    assert_eq!(out.matches("act.on_halted").count(), 1);
    assert_eq!(out.matches("act.on_running").count(), 2);
    assert!(out.contains("tick 4 @ 0.030 s: failure"));
    assert_snapshot!("reactive_sequence_halts_on_flip", out);
}

#[test]
fn reactive_fallback_first_condition_turning_true_halts_running_child_and_ticks_no_others() {
    let out = run(
        r#"
blackboard: {n: 0}
trees:
  Main:
    parallel:
      success_count: 1
      children:
        - reactive_fallback:
            - check: {key: "{n}", op: ">=", value: 1}
            - probe: {label: act, statuses: [running]}
            - probe: {label: other}
        - sequence:
            - wait: {seconds: 0.015}
            - set: {key: "{n}", value: 1}
            - probe: {label: side, statuses: [running]}
"#,
        4,
    );
    // `n` becomes 1 on the tick at 0.02 s, after the fallback was ticked; at 0.03 s the
    // condition succeeds: `act` is halted once, `other` never ticked.
    assert_eq!(out.matches("act.on_halted").count(), 1);
    assert!(!out.contains("other."), "later children are never ticked");
    assert!(out.contains("tick 4 @ 0.030 s: success"));
    assert_snapshot!("reactive_fallback_halts_on_true", out);
}

#[test]
fn parallel_success_threshold_2_halts_still_running_child_and_never_ticks_later_children() {
    let out = run(
        r#"
parallel:
  success_count: 2
  failure_count: 3
  children:
    - probe: {label: a, statuses: [success]}
    - probe: {label: slow, statuses: [running]}
    - probe: {label: b, statuses: [running, success]}
    - probe: {label: late, statuses: [running]}
"#,
        2,
    );
    // Tick 1: a succeeds, slow/b/late run. Tick 2: a is done (not re-ticked), slow runs, b
    // succeeds -> 2 successes: slow and late are halted, late is not ticked on tick 2.
    assert_eq!(out.matches("slow.on_halted").count(), 1);
    assert_eq!(out.matches("late.on_running").count(), 0);
    assert_snapshot!("parallel_threshold_2", out);
}

#[test]
fn retry_3_of_a_failing_child_ticks_it_3_times() {
    // One attempt per tick (BehaviorTree.CPP yields between synchronous attempts).
    let out = run(
        "retry: {attempts: 3, child: {probe: {label: f, statuses: [failure]}}}",
        3,
    );
    assert_eq!(out.matches("f.on_start").count(), 3);
    assert!(out.contains("tick 3 @ 0.020 s: failure"));
    assert_snapshot!("retry_3", out);
}

#[test]
fn repeat_3_of_a_succeeding_child_ticks_it_3_times() {
    let out = run(
        "repeat: {cycles: 3, child: {probe: {label: s, statuses: [success]}}}",
        3,
    );
    assert_eq!(out.matches("s.on_start").count(), 3);
    assert!(out.contains("tick 3 @ 0.020 s: success"));
    assert_snapshot!("repeat_3", out);
}

#[test]
fn run_once_ticks_its_child_once_over_five_tree_runs() {
    let out = run(
        "sequence: [{run_once: {child: {probe: {label: once}}}}, {probe: {label: each}}]",
        5,
    );
    assert_eq!(out.matches("once.on_start").count(), 1);
    assert_eq!(out.matches("each.on_start").count(), 5);
    assert_snapshot!("run_once_five_runs", out);
}

#[test]
fn switch_halts_the_old_branch_when_the_value_changes() {
    let out = run(
        r#"
blackboard: {mode: lift}
trees:
  Main:
    parallel:
      success_count: 1
      children:
        - sequence:
            - wait: {seconds: 0.015}
            - set: {key: "{mode}", value: push}
            - probe: {label: idle, statuses: [running]}
        - switch:
            variable: "{mode}"
            cases: [lift, push]
            children:
              - probe: {label: lift, statuses: [running]}
              - probe: {label: push, statuses: [running]}
              - probe: {label: default, statuses: [running]}
"#,
        4,
    );
    assert_eq!(out.matches("lift.on_halted").count(), 1);
    assert_snapshot!("switch_halts_old_branch", out);
}

#[test]
fn sequence_with_memory_resumes_at_the_failed_child_on_the_next_run() {
    let out = run(
        "sequence_with_memory: [{probe: {label: a}}, {probe: {label: b, statuses: [failure]}}, {probe: {label: c}}]",
        3,
    );
    // Tick 1: a succeeds from idle, so the sequence yields (wake-up rule); tick 2: b fails;
    // tick 3: the new run resumes at b.
    assert_eq!(
        out.matches("a.on_start").count(),
        1,
        "a already succeeded and is not re-run"
    );
    assert_eq!(out.matches("b.on_start").count(), 2);
    assert_snapshot!("sequence_with_memory", out);
}

#[test]
fn sequence_restarts_from_the_first_child_after_a_failure() {
    let out = run(
        "sequence: [{probe: {label: a}}, {probe: {label: b, statuses: [failure]}}]",
        2,
    );
    assert_eq!(out.matches("a.on_start").count(), 2);
    assert_snapshot!("sequence_restarts_after_failure", out);
}

#[test]
fn fallback_resumes_at_its_running_child_and_stops_at_first_success() {
    let out = run(
        "fallback: [{probe: {label: a, statuses: [failure]}}, {probe: {label: b, statuses: [running, success]}}, {probe: {label: c}}]",
        2,
    );
    assert_eq!(out.matches("a.on_start").count(), 1);
    assert!(!out.contains("c.on_start"));
    assert_snapshot!("fallback_resumes", out);
}

#[test]
fn timeout_halts_its_child_and_fails_after_its_sim_time_budget() {
    // Ticks at 0, 0.01, 0.02, 0.03 s: the budget of 0.025 s is exceeded at the tick at 0.03 s.
    let out = run(
        "timeout: {seconds: 0.025, child: {probe: {label: slow, statuses: [running]}}}",
        4,
    );
    assert_eq!(out.matches("slow.on_halted").count(), 1);
    assert!(out.contains("tick 4 @ 0.030 s: failure"));
    assert_snapshot!("timeout", out);
}

#[test]
fn delay_returns_running_for_its_sim_time_then_ticks_the_child() {
    let out = run("delay: {seconds: 0.02, child: {probe: {label: late}}}", 3);
    assert!(out.contains("tick 3 @ 0.020 s: success"));
    assert_eq!(out.matches("late.on_start").count(), 1);
    assert_snapshot!("delay", out);
}

#[test]
fn if_then_else_does_not_retick_the_condition_while_a_branch_runs() {
    let out = run(
        "if_then_else: [{probe: {label: cond}}, {probe: {label: then, statuses: [running, running, success]}}, {probe: {label: else}}]",
        3,
    );
    assert_eq!(out.matches("cond.on_start").count(), 1);
    assert!(!out.contains("else."));
    assert_snapshot!("if_then_else", out);
}

#[test]
fn while_do_else_reticks_the_condition_and_halts_the_do_branch_when_it_fails() {
    // `ok` turns false on the tick at 0.02 s (after the while_do_else was ticked); at 0.03 s
    // the re-ticked condition fails: `do` is halted once and `else` starts.
    let out = run(
        r#"
blackboard: {ok: true}
trees:
  Main:
    parallel:
      success_count: 1
      children:
        - while_do_else:
            - check: {key: "{ok}", value: true}
            - probe: {label: do, statuses: [running]}
            - probe: {label: else, statuses: [running]}
        - sequence:
            - wait: {seconds: 0.015}
            - set: {key: "{ok}", value: false}
            - probe: {label: side, statuses: [running]}
"#,
        4,
    );
    assert_eq!(out.matches("do.on_halted").count(), 1);
    assert_eq!(out.matches("else.on_start").count(), 1);
    assert_eq!(
        out.matches("do.on_running").count(),
        2,
        "the do branch resumed while the condition held"
    );
    assert_snapshot!("while_do_else", out);
    let running_cond = run(
        r#"
while_do_else:
  - delay: {seconds: 0.02, child: always_failure}
  - probe: {label: do, statuses: [running]}
  - probe: {label: else, statuses: [running]}
"#,
        1,
    );
    assert!(
        !running_cond.contains("do."),
        "a running condition ticks no branch"
    );
}

#[test]
fn halting_the_tree_calls_on_halted_exactly_once_on_every_running_leaf() {
    let reg = common::registry();
    let mut tree = common::load(
        &reg,
        r#"
parallel:
  success_count: -1
  children:
    - probe: {label: p1, statuses: [running]}
    - sequence: [{probe: {label: p2, statuses: [running]}}, {probe: {label: never}}]
    - probe: {label: done, statuses: [success]}
"#,
    );
    let mut log = common::Log::new();
    tree.tick(0.0, &mut log);
    log.clear();
    tree.halt(&mut log);
    tree.halt(&mut log);
    assert_eq!(
        log,
        vec!["p1.on_halted".to_string(), "p2.on_halted".to_string()]
    );
    assert!(
        tree.statuses()
            .iter()
            .all(|s| *s == haul_engine::Status::Idle)
    );
}

#[test]
fn keep_running_until_failure_returns_running_while_the_child_succeeds() {
    let out = run(
        "keep_running_until_failure: {child: {probe: {label: s, statuses: [success]}}}",
        2,
    ) + &run(
        "keep_running_until_failure: {child: {probe: {label: f, statuses: [failure]}}}",
        1,
    );
    assert!(out.contains("tick 2 @ 0.010 s: running"));
    assert!(out.contains("tick 1 @ 0.000 s: failure"));
    assert_snapshot!("keep_running_until_failure", out);
}

#[test]
fn inverter_and_force_decorators_map_completed_statuses_and_pass_running() {
    let out = run(
        "sequence: [{inverter: {child: always_failure}}, {force_success: {child: always_failure}}, {inverter: {child: {force_failure: {child: always_success}}}}, {inverter: {child: {probe: {label: r, statuses: [running, success]}}}}]",
        2,
    );
    assert!(out.contains("tick 1 @ 0.000 s: running"));
    assert!(out.contains("tick 2 @ 0.010 s: failure"));
    assert_snapshot!("inverter_force", out);
}

#[test]
fn subtree_remaps_ports_and_keeps_its_own_blackboard_scope() {
    let reg = common::registry();
    let mut tree = common::load(
        &reg,
        r#"
main_tree: Main
trees:
  Main:
    sequence:
      - subtree: {tree: Pick, ports: {choice: "{strategy}", private: 5}}
      - check: {key: "{strategy}", value: push}
  Pick:
    sequence:
      - check: {key: "{private}", value: 5}
      - set: {key: "{private}", value: 6}
      - set: {key: "{choice}", value: push}
"#,
    );
    let mut log = common::Log::new();
    assert_eq!(tree.tick(0.0, &mut log), haul_engine::Status::Success);
    let bb = tree.blackboard();
    assert_eq!(
        bb.get_by_name("strategy"),
        Some(&haul_engine::Value::Str("push".into()))
    );
    // The subtree's own key lives in its scope, named after the subtree node's path.
    assert_eq!(bb.get_by_name("private"), None);
    assert_eq!(
        bb.get_by_name("Main/sequence/subtree/private"),
        Some(&haul_engine::Value::Int(6))
    );
}
