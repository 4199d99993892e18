# The control of grasp_from_afar.yaml: the same reach 16 mm out, and a grasp without its
# guarded approach (`approach_m: 0`), which must miss (the gripper catches within 1 cm).
# Run: bt-run tests/trees/grasp_from_afar_no_approach.yaml --object cupboard --json
main_tree: NoApproach
trees:
  NoApproach:
    sequence:
      name: no_approach
      children:
        - walk_to: {name: approach, frame: near_face, x_m: -0.28}   # to the probing stance (trees/lib/probe.yaml)
        - reach: {grasp: high, standoff_m: 0.016}
        - grasp: {approach_m: 0.0}
