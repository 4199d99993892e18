# Tumbling (issue 4): rotate the object 90 degrees over its front bottom edge. It uses
# trees/strategies/tumble.yaml only; no Rust knows about tumbling. No probe proves it: the tree
# chooses it explicitly.
main_tree: Tumble
blackboard:
  strategy: tumble
trees:
  Tumble:
    sequence:
      name: tumble
      children:
        - select_grasp_point: {strategy: "{strategy}", grasp: "{grasp}"}
        - reach: {grasp: "{grasp}"}
        - grasp
        - execute_strategy: {strategy: "{strategy}", grasp: "{grasp}", failure: "{exec_failure}"}
        - release
