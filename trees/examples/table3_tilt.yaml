# Paper Table III: tilt the object 7 degrees over its front bottom edge and hold it, with the
# target-force estimator of eq. (29) on. trees/examples/table3_tilt_no_estimator.yaml is the same
# with it off. Run: bt-run trees/examples/table3_tilt.yaml --object cupboard --json
# (object_tilt_deg in the summary is the achieved angle, from the simulator's ground truth).
main_tree: Tilt
blackboard:
  strategy: tilt7
trees:
  Tilt:
    sequence:
      name: table3_tilt
      children:
        - select_grasp_point: {strategy: "{strategy}", grasp: "{grasp}"}
        - walk_to: {name: approach, frame: near_face, x_m: -0.28}   # the probing stance
        - reach: {grasp: "{grasp}"}
        - grasp
        - execute_strategy: {strategy: "{strategy}", grasp: "{grasp}", failure: "{exec_failure}", estimator: true}
