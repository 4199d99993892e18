# A built-in-only tour of the BehaviorTree.CPP v4 nodes added for parity (docs/tree-authoring.md,
# "More BehaviorTree.CPP nodes"). Runs without the simulator:
#   cargo run --release --bin bt-run -- trees/examples/loops.yaml --trace /tmp/loops.jsonl
# The loop visits three waypoints (one per tick) through an auto-remapped subtree, the
# try_catch recovers from a failure, and parallel_all tolerates one failing child, so the
# summary reports strategy "loops".
main_tree: Main
blackboard:
  waypoints: [0.1, 0.2, 0.3]
trees:
  Main:
    sequence:
      name: tour
      children:
        - loop_double:
            name: waypoints
            queue: "{waypoints}"          # a blackboard list (or a literal "0.1;0.2;0.3")
            value: "{wp}"                 # each value, before the child runs
            child:
              subtree: {tree: Visit, _autoremap: true}   # Visit's {wp} and {last} are ours
        - check: {key: "{last}", value: 0.3}
        - fallback:
            - try_catch:
                - always_success
                - always_failure          # fails: the catch child runs, then try_catch fails
                - set: {key: "{recovered}", value: true}
            - check: {key: "{recovered}", value: true}
        - parallel_all:
            max_failures: 2               # one failure is tolerated
            children:
              - wait_value_update:        # running until the loop below writes {i}
                  entry: "{i}"
                  child: {set: {key: "{saw_i}", value: true}}
              - always_failure
              - loop_int: {queue: "1;2", value: "{i}", child: always_success}
        - async_sequence:                 # one child per tick
            - check: {key: "{saw_i}", value: true}
            - unset_blackboard: {key: "{recovered}"}
            - subtree: {tree: Report, ports: {strategy: "{=}"}}
  Visit:
    set: {key: "{last}", value: "{wp}"}
  Report:
    set: {key: "{strategy}", value: loops}
