//! `state_machine`, tick by tick: transitions in the same tick, named outcomes from a key, the
//! once-per-tick entry rule for cycles, halting the active state, nesting with subtrees, trace
//! paths and the DOT drawing. Every snapshot was read and checked against its test's name.

mod common;

use common::{load, registry, run};
use haul_engine::{Loader, Status, TraceEvent};
use insta::assert_snapshot;

const TWO_STATES: &str = r#"
state_machine:
  name: m
  initial: a
  states:
    a:
      child: {probe: {label: a}}
      on: {success: b, failure: failure}
    b:
      child: {probe: {label: b, statuses: [running, success]}}
      on: {success: success, failure: a}
"#;

#[test]
fn a_finished_state_enters_the_next_state_in_the_same_tick() {
    let out = run(TWO_STATES, 2);
    // Tick 1: a succeeds and b starts in the same tick; tick 2: b succeeds, the machine too.
    assert!(out.contains("calls: a.on_start, b.on_start"), "{out}");
    assert!(out.contains("tick 2 @ 0.010 s: success"), "{out}");
    assert_snapshot!("fsm_same_tick_transition", out);
}

#[test]
fn failure_transition_back_to_a_state_run_this_tick_waits_for_the_next_tick() {
    // a -> b (fails at once) -> a: a already ran in tick 1, so it is entered in tick 2.
    let yaml = r#"
state_machine:
  initial: a
  states:
    a:
      child: {probe: {label: a}}
      on: {success: b, failure: failure}
    b:
      child: {probe: {label: b, statuses: [failure]}}
      on: {success: success, failure: a}
"#;
    let out = run(yaml, 3);
    assert!(out.contains("tick 1 @ 0.000 s: running"), "{out}");
    assert_eq!(out.matches("a.on_start").count(), 3, "{out}");
    assert_eq!(out.matches("b.on_start").count(), 3, "{out}");
    assert_snapshot!("fsm_cycle_yields", out);
}

#[test]
fn named_outcome_from_the_key_picks_the_transition() {
    let yaml = r#"
blackboard: {verdict: none}
trees:
  Main:
    state_machine:
      initial: decide
      states:
        decide:
          child: {set: {key: "{verdict}", value: tilt}}
          outcome: "{verdict}"
          on: {lift: lift, tilt: pivot, success: failure, failure: failure}
        lift:
          child: {probe: {label: lift}}
          on: {success: success, failure: failure}
        pivot:
          child: {probe: {label: pivot}}
          on: {success: success, failure: failure}
"#;
    let out = run(yaml, 1);
    assert!(out.contains("calls: pivot.on_start"), "{out}");
    assert!(!out.contains("lift."), "{out}");
    assert!(out.contains("tick 1 @ 0.000 s: success"), "{out}");
    assert_snapshot!("fsm_named_outcome", out);
}

#[test]
fn an_unmapped_outcome_value_falls_back_to_the_status_transition() {
    let yaml = r#"
blackboard: {v: other}
trees:
  Main:
    state_machine:
      initial: s
      states:
        s:
          child: always_failure
          outcome: "{v}"
          on: {x: success, success: success, failure: failure}
"#;
    let reg = registry();
    let mut t = load(&reg, yaml);
    assert_eq!(t.tick(0.0, &mut Vec::new()), Status::Failure);
}

#[test]
fn halting_the_machine_halts_the_active_state_child_once() {
    let yaml = r#"
timeout:
  seconds: 0.02
  child:
    state_machine:
      initial: a
      states:
        a:
          child: {probe: {label: a}}
          on: {success: slow, failure: failure}
        slow:
          child: {probe: {label: slow, statuses: [running]}}
          on: {success: success, failure: failure}
"#;
    let out = run(yaml, 3);
    assert_eq!(out.matches("slow.on_halted").count(), 1, "{out}");
    assert!(out.contains("tick 3 @ 0.020 s: failure"), "{out}");
    assert_snapshot!("fsm_halt_active_state", out);
}

#[test]
fn a_machine_restarts_at_its_initial_state_after_it_ends() {
    let yaml = r#"
repeat:
  cycles: 2
  child:
    state_machine:
      initial: a
      states:
        a:
          child: {probe: {label: a}}
          on: {success: b, failure: failure}
        b:
          child: {probe: {label: b}}
          on: {success: success, failure: failure}
"#;
    let out = run(yaml, 2);
    assert_eq!(out.matches("a.on_start").count(), 2, "{out}");
    assert!(out.contains("tick 2 @ 0.010 s: success"), "{out}");
}

#[test]
fn states_run_subtrees_and_subtrees_hold_machines_with_state_paths_in_the_trace() {
    let yaml = r#"
main_tree: Main
trees:
  Main:
    state_machine:
      name: outer
      initial: first
      states:
        first:
          child: {subtree: {tree: Inner}}
          on: {success: success, failure: failure}
  Inner:
    state_machine:
      name: inner
      initial: only
      states:
        only:
          child: {probe: {label: deep}}
          on: {success: success, failure: failure}
"#;
    let reg = registry();
    let mut t = load(&reg, yaml);
    t.set_tracing(true);
    let mut log = Vec::new();
    assert_eq!(t.tick(0.0, &mut log), Status::Success);
    let paths: Vec<String> = t
        .take_events()
        .iter()
        .filter_map(|e| match e {
            TraceEvent::Status { node, to, .. } if *to == Status::Success => {
                Some(t.node_path(*node).to_string())
            }
            _ => None,
        })
        .collect();
    assert!(
        paths.contains(&"Main/outer/first/subtree/inner/only/probe".to_string()),
        "{paths:?}"
    );
    assert!(paths.contains(&"Main/outer/first".to_string()), "{paths:?}");
    assert_snapshot!("fsm_nested_outline", t.outline());
}

#[test]
fn dot_draws_states_and_labelled_transitions() {
    let reg = registry();
    let t = load(&reg, TWO_STATES);
    let dot = t.to_dot();
    assert!(dot.contains("shape=component"), "{dot}");
    assert!(dot.contains("label=\"failure\", constraint=false"), "{dot}");
    assert_snapshot!("fsm_dot", dot);
}

#[test]
fn the_fsm_example_opens_the_door_then_walks_through() {
    let reg = registry();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../trees/examples/fsm.yaml");
    let mut t = Loader::new(&reg).load_file(&path).expect("fsm.yaml loads");
    let mut log = Vec::new();
    let mut k = 0;
    let s = loop {
        let s = t.tick(k as f64 * 0.01, &mut log);
        if s != Status::Running || k > 100 {
            break s;
        }
        k += 1;
    };
    assert_eq!(s, Status::Success);
    // look + open (0.02 s) at ticks 0..2, look again + walk (0.03 s) from tick 2: done at 5.
    assert_eq!(k, 5);
}

#[test]
fn a_state_whose_child_is_skipped_takes_the_success_transition() {
    // `_skipIf` on a state's child: the child is not ticked, returns skipped, and the state
    // follows `success` (a skipped child counts as success); the machine's `_onSuccess` runs.
    let yaml = r#"
blackboard: {skip: true, log: "start"}
trees:
  Main:
    state_machine:
      _onSuccess: "log := log .. ' done'"
      initial: a
      states:
        a:
          child: {probe: {label: a, _skipIf: "skip", _onSuccess: "log := 'a ran'"}}
          on: {success: b, failure: failure}
        b:
          child: {script: {code: "log := log .. ' b'"}}
          on: {success: success, failure: failure}
"#;
    let reg = registry();
    let mut t = load(&reg, yaml);
    let mut log = Vec::new();
    assert_eq!(t.tick(0.0, &mut log), Status::Success);
    assert!(log.is_empty(), "{log:?}");
    let v = t.blackboard().get_by_name("log").map(|v| v.to_string());
    assert_eq!(v.as_deref(), Some("start b done"));
}

#[test]
fn a_skipped_machine_is_passed_over_and_a_failing_one_runs_on_failure() {
    let yaml = r#"
blackboard: {n: 0}
trees:
  Main:
    sequence:
      - state_machine:
          _skipIf: "n == 0"
          initial: a
          states:
            a: {child: {probe: {label: never}}, on: {success: success, failure: failure}}
      - force_success:
          child:
            state_machine:
              _onFailure: "n := 7"
              initial: a
              states:
                a: {child: {always_failure: {_post: "n += 1"}}, on: {success: success, failure: failure}}
"#;
    let reg = registry();
    let mut t = load(&reg, yaml);
    let mut log = Vec::new();
    assert_eq!(t.tick(0.0, &mut log), Status::Success);
    assert!(log.is_empty(), "{log:?}");
    let v = t.blackboard().get_by_name("n").map(|v| v.to_string());
    assert_eq!(v.as_deref(), Some("7"));
}
