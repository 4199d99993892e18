# A key motion of your own, proved and executed (docs/tree-authoring.md, "A new probe in
# YAML"): grasp low, run the new `forward_slide` probe with key_motion_spo, and if it proves
# `shove` (trees/examples/key_motion/strategies/shove.yaml), execute it and let go.
# Run (the drawer, on casters, slides at a few newtons):
#   bt-run trees/examples/key_motion_shove.yaml --object drawer \
#     --strategies trees/examples/key_motion/strategies
# Measured: verdict `slid`, strategy shove, the drawer moves about 5 cm (tests/suite/cli_summary_sim.rs).
main_tree: Shove
trees:
  Shove:
    sequence:
      name: shove
      children:
        - select_grasp_point: {strategy: shove, grasp: "{grasp}"}
        - walk_to: {name: approach, frame: near_face, x_m: -0.28}   # to the probing stance (trees/lib/probe.yaml)
        - reach: {grasp: "{grasp}"}
        - grasp
        - key_motion_spo:
            probe: forward_slide
            push_n: [20, 0, 0]        # N per hand on the object, world frame
            verdict: "{verdict}"      # `slid`, or `still`
            strategy: "{strategy}"    # `shove`, or empty when still
            motion: "{motion}"
        - check: {key: "{verdict}", value: slid}
        - execute_strategy: {strategy: "{strategy}", grasp: "{grasp}", failure: "{exec_failure}"}
        - release
