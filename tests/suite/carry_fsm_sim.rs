//! `trees/examples/carry_fsm.yaml`, paper Fig. 8 as a state machine, decides and carries as
//! `trees/carry.yaml` does: on the drawer (push) and the garbage box (lift) it reaches the same
//! strategy and status at the same sim time (the machine enters each next state in the tick its
//! predecessor finished, so its ticks line up with the sequence's).

use crate::common;
use serde_json::Value;

fn summary(tree: &str, object: &str) -> Value {
    common::bt_run_summary(&[tree, "--object", object, "--json"])
}

fn same_as_carry(object: &str, strategy: &str) {
    let fsm = summary("trees/examples/carry_fsm.yaml", object);
    assert_eq!(fsm["strategy"], strategy, "{object}: {fsm}");
    assert_eq!(fsm["status"], "success", "{object}: {fsm}");
    assert_eq!(fsm["fell"], false, "{object}: {fsm}");
    let seq = summary("trees/carry.yaml", object);
    assert_eq!(fsm["strategy"], seq["strategy"], "{object}");
    assert_eq!(fsm["sim_time_s"], seq["sim_time_s"], "{object}");
}

#[test]
fn the_state_machine_pushes_the_drawer_as_carry_yaml_does() {
    same_as_carry("drawer", "push");
}

#[test]
fn the_state_machine_lifts_the_garbage_box_as_carry_yaml_does() {
    same_as_carry("garbage_box", "lift");
}
