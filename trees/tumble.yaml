# Tumbling (issue 4; paper Sec. II-A 2, ref. [7]), the authoring example: a strategy added
# without any Rust change. trees/strategies/tumble.yaml tips the object over its front bottom
# edge past its balance angle; this tree then lets go, and gravity turns the object the rest of
# the way to 90 degrees, onto its former front face. No probe proves tumbling, so the tree
# chooses it explicitly. Run: `bt-run trees/tumble.yaml --object panel --json`; the summary's
# object_tilt_deg is then about 90.
main_tree: Tumble
blackboard:
  strategy: tumble
trees:
  Tumble:
    sequence:
      name: tumble
      children:
        - select_grasp_point: {strategy: "{strategy}", grasp: "{grasp}"}
        - walk_to: {name: approach, frame: near_face, x_m: -0.28}   # the probing stance
        - reach: {grasp: "{grasp}"}
        - grasp
        - execute_strategy: {strategy: "{strategy}", grasp: "{grasp}", failure: "{exec_failure}"}
        - release
        # Falling from 0.12-0.16 rad about its edge, the 1.10 m panel lands about 1 s after
        # the hands let go (measured: 1.35 s from the end of `release` to 90 degrees); 2.5 s
        # also lets it settle.
        - wait: {seconds: 2.5}
