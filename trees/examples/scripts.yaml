# Scripts and pre/post conditions (BehaviorTree.CPP v4 scripting), built-in nodes only: runs
# without the simulator.
#   cargo run --release --bin bt-run -- trees/examples/scripts.yaml --trace /tmp/scripts.jsonl
# The retry loop counts tries until the condition holds (3 tries); the precondition lets the
# wait run because the speed chosen from the battery is fast; the battery check is skipped; the
# mission's `_onSuccess` writes `status` = "done after 3 tries".
blackboard:
  battery: 0.9
  tries: 0
trees:
  Main:
    sequence:
      name: mission
      _onSuccess: "status := 'done after ' .. tries .. ' tries'"
      children:
        - script: {code: "target_m := 1.5; speed := battery > 0.5 ? 0.4 : 0.2"}
        - retry:
            attempts: 5
            child:
              sequence:
                name: attempt
                children:
                  - script: {code: "tries += 1"}
                  - script_condition: {code: "tries >= 3"}
        - precondition:
            if: "speed > 0.3 && target_m < 2"
            else: failure
            child: {wait: {seconds: 0.02, _post: "battery -= 0.1"}}
        - always_failure: {name: low_battery, _skipIf: "battery > 0.5"}
        - wait: {seconds: 0.01, _while: "tries < 10", _onHalted: "halted := true"}
