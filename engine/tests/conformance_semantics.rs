//! Conformance with BehaviorTree.CPP 4.10 on the rules where this engine used to diverge: the
//! wake-up rule of the controls, synchronous leaves run on every tick, subtrees and the root
//! reset when they finish, `if_then_else` with two children, and skipped nodes staying idle.
//! Each test ticks a tree and compares, tick by tick, the root's result and the leaves'
//! lifecycle calls (`common::ticks`) with what the cited BehaviorTree.CPP source does.

mod common;

use common::{load, registry, ticks, ticks_of};
use haul_engine::Status;

fn lines(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// `src/controls/sequence_with_memory_node.cpp`: after a child that succeeded straight from
/// idle, `requiresWakeUp()` (true in every factory-built tree) makes it return RUNNING; the
/// next child is ticked on the next tick.
#[test]
fn sequence_with_memory_yields_after_a_child_that_succeeded_from_idle() {
    let out = ticks(
        "sequence_with_memory: [{probe: {label: a}}, {probe: {label: b}}, {probe: {label: c}}]",
        4,
    );
    assert_eq!(
        out,
        lines(&[
            "running: a.on_start",
            "running: b.on_start",
            "success: c.on_start",
            // The root was reset (tickRoot): a new run starts from the first child.
            "running: a.on_start",
        ])
    );
}

/// `src/controls/sequence_with_memory_node.cpp`: the wake-up rule needs the child's previous
/// status to be IDLE; a child that was running and then succeeds lets the sequence go on in
/// the same tick.
#[test]
fn sequence_with_memory_goes_on_after_a_child_that_was_running() {
    let out = ticks(
        "sequence_with_memory: [{probe: {label: a, statuses: [running, success]}}, {probe: {label: b}}]",
        2,
    );
    assert_eq!(
        out,
        lines(&["running: a.on_start", "success: a.on_running, b.on_start"])
    );
}

/// `src/controls/sequence_node.cpp` and `src/controls/fallback_node.cpp`: the wake-up rule
/// applies only when `asynch_` is set, so `sequence` and `fallback` tick every synchronous
/// child in one tick.
#[test]
fn sequence_and_fallback_do_not_yield_between_synchronous_children() {
    let seq = ticks(
        "sequence: [{probe: {label: a}}, {probe: {label: b}}, {probe: {label: c}}]",
        1,
    );
    assert_eq!(seq, lines(&["success: a.on_start, b.on_start, c.on_start"]));
    let fb = ticks(
        "fallback: [{probe: {label: a, statuses: [failure]}}, {probe: {label: b, statuses: [failure]}}, {probe: {label: c}}]",
        1,
    );
    assert_eq!(fb, lines(&["success: a.on_start, b.on_start, c.on_start"]));
}

/// `src/actions/test_node.cpp`'s base, `SyncActionNode` / `ConditionNode` (`src/action_node.cpp`,
/// `src/condition_node.cpp`): a synchronous node's `tick()` runs every time it is ticked; under
/// `WhileDoElse` (`src/controls/while_do_else_node.cpp`) the condition is re-checked each tick,
/// and when it flips the do-branch is halted and the else-branch started.
#[test]
fn sync_leaf_runs_on_every_tick_and_while_do_else_switches_branch_when_it_flips() {
    let out = ticks(
        r#"
while_do_else:
  - sync_probe: {label: cond, statuses: [success, success, failure]}
  - probe: {label: do, statuses: [running]}
  - probe: {label: else, statuses: [running]}
"#,
        3,
    );
    assert_eq!(
        out,
        lines(&[
            "running: cond.tick, do.on_start",
            "running: cond.tick, do.on_running",
            "running: cond.tick, do.on_halted, else.on_start",
        ])
    );
}

/// `src/action_node.cpp` (`StatefulActionNode::tick`): a stateful leaf that finished and was
/// not reset returns its status again without running; a synchronous one runs again. Here the
/// condition of a two-child `if_then_else` (`src/controls/if_then_else_node.cpp`) keeps its
/// failure (the node does not reset its children then) and is ticked again on the next run.
#[test]
fn if_then_else_with_two_children_keeps_the_failed_condition_status() {
    let reg = registry();
    let mut tree = load(
        &reg,
        "if_then_else: [{probe: {label: cond, statuses: [failure, success]}}, {probe: {label: then}}]",
    );
    let out = ticks_of(&mut tree, 2);
    // Tick 2: the condition is still FAILURE, so StatefulActionNode::tick returns it unrun.
    assert_eq!(out, lines(&["failure: cond.on_start", "failure: "]));
    assert_eq!(
        tree.statuses(),
        vec![Status::Idle, Status::Failure, Status::Idle]
    );
    let sync = ticks(
        "if_then_else: [{sync_probe: {label: cond, statuses: [failure, success]}}, {probe: {label: then}}]",
        2,
    );
    assert_eq!(
        sync,
        lines(&["failure: cond.tick", "success: cond.tick, then.on_start"])
    );
}

/// `src/decorators/subtree_node.cpp`: a subtree whose child completed resets it, so `repeat`
/// (`src/decorators/repeat_node.cpp`) over a subtree whose root is a leaf restarts the leaf on
/// every cycle.
#[test]
fn subtree_resets_its_child_when_it_finishes_so_repeat_restarts_a_leaf_root() {
    let out = ticks(
        r#"
main_tree: Main
trees:
  Main:
    repeat: {cycles: 3, child: {subtree: {tree: Step}}}
  Step:
    probe: {label: step}
"#,
        3,
    );
    assert_eq!(
        out,
        lines(&[
            "running: step.on_start",
            "running: step.on_start",
            "success: step.on_start",
        ])
    );
}

/// `src/bt_factory.cpp` (`Tree::tickRoot`): a root that completed is reset (`resetStatus`), so
/// a root leaf is started again on the next tick instead of replaying its old status.
#[test]
fn tick_root_resets_a_finished_root_before_the_next_tick() {
    let reg = registry();
    let mut tree = load(&reg, "probe: {label: root, statuses: [success]}");
    let out = ticks_of(&mut tree, 3);
    assert_eq!(
        out,
        lines(&[
            "success: root.on_start",
            "success: root.on_start",
            "success: root.on_start",
        ])
    );
    assert_eq!(tree.statuses(), vec![Status::Idle]);
    assert_eq!(tree.root_status(), Status::Success);
}

/// `src/tree_node.cpp` (`TreeNode::executeTick`): "preserve the IDLE state if skipped, but
/// communicate SKIPPED to parent". A `run_once` that skips (`src/decorators/run_once_node.cpp`)
/// stays idle while its parent sees `skipped`.
#[test]
fn a_skipped_node_keeps_its_idle_status() {
    let reg = registry();
    let mut tree = load(
        &reg,
        "sequence: [{run_once: {child: {probe: {label: once}}}}, {probe: {label: each, statuses: [running]}}]",
    );
    let first = ticks_of(&mut tree, 1);
    assert_eq!(first, lines(&["running: once.on_start, each.on_start"]));
    // The sequence is still running: run_once finished (success) and is not ticked again.
    tree.halt(&mut common::Log::new());
    let second = ticks_of(&mut tree, 1);
    assert_eq!(second, lines(&["running: each.on_start"]));
    let s = tree.statuses();
    // [sequence, run_once, once, each]: run_once returned skipped but is idle.
    assert_eq!(s[1], Status::Idle);
    assert!(tree.ascii_tick().contains("[~] run_once"));
}
