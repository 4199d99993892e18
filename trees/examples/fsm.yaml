# A state machine of built-in nodes (docs/tree-authoring.md, State machines): runs without the
# simulator.
#   cargo run --release --bin bt-run -- trees/examples/fsm.yaml --trace /tmp/fsm.jsonl
# `look` writes what it sees into {seen}, its outcome key: `closed` goes to `open_door`, which
# opens the door in 0.02 s and goes back to `look`; `open` goes to `walk_through`, whose
# success ends the machine with success. The trace names each state's node
# `Main/door/<state>` and the node it runs `Main/door/<state>/<node>`.
main_tree: Main
blackboard:
  door: closed
trees:
  Main:
    state_machine:
      name: door
      initial: look
      states:
        look:
          child:
            fallback:
              - sequence:
                  - check: {key: "{door}", value: open}
                  - set: {key: "{seen}", value: open}
              - set: {key: "{seen}", value: closed}
          outcome: "{seen}"
          on: {open: walk_through, closed: open_door, success: failure, failure: failure}
        open_door:
          child:
            sequence:
              - wait: {seconds: 0.02}
              - set: {key: "{door}", value: open}
          on: {success: look, failure: failure}
        walk_through:
          child: {wait: {seconds: 0.03}}
          on: {success: success, failure: failure}
