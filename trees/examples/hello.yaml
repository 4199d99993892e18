# A built-in-only dry run of strategy selection: runs without the simulator.
#   cargo run --release --bin bt-run -- trees/examples/hello.yaml --trace /tmp/hello.jsonl
# The lift attempt (a scripted stand-in) fails twice, the push attempt succeeds, so the
# summary reports strategy "push".
include: [dry_strategies.yaml]
main_tree: Main
blackboard:
  attempts: 2
  target: {xyz: [0.6, 0.0, 0.8], rpy: [0, 0, 0]}
trees:
  Main:
    sequence:
      name: mission
      children:
        - wait: {seconds: 0.03}
        - fallback:
            name: choose_strategy
            children:
              - subtree: {tree: DryLift, ports: {tries: "{attempts}"}}
              - subtree: {tree: DryPush}
        - check: {key: "{strategy}", value: push}
