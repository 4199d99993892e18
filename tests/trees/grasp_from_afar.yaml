# The grasp's guarded approach (behaviors/src/leaves/grasp_approach.rs): `reach` stops each
# grasp frame 16 mm out from its grasp point, beyond the gripper's 1 cm capture radius, as a
# belief or base estimate 8 mm off along the face normal would. `grasp` then moves each hand
# that has not caught on towards the other, at 1 cm/s, until it catches.
# grasp_from_afar_no_approach.yaml is the control (`approach_m: 0`), which must miss.
# Run: bt-run tests/trees/grasp_from_afar.yaml --object cupboard --json
main_tree: Approach
trees:
  Approach:
    sequence:
      name: approach
      children:
        - walk_to: {name: approach, frame: near_face, x_m: -0.28}   # to the probing stance (trees/lib/probe.yaml)
        - reach: {grasp: high, standoff_m: 0.016}
        - grasp
