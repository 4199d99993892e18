# The generic key-motion SPO as the tilt/slide probe (issue 4): grasp high, then
# `key_motion_spo` with probe `tilt_slide`. Its verdict and strategy come from the key motions
# of trees/strategies/{push,pivot}.yaml; no tilt/slide Rust is involved.
# Run: bt-run tests/trees/key_motion_tilt_slide.yaml --object speaker_cabinet --json
main_tree: Probe
trees:
  Probe:
    sequence:
      name: probe
      children:
        - select_grasp_point: {strategy: pivot, grasp: "{grasp}"}
        - walk_to: {name: approach, frame: near_face, x_m: -0.28}   # to the probing stance (trees/lib/probe.yaml)
        - reach: {grasp: "{grasp}"}
        - grasp
        - key_motion_spo:
            probe: tilt_slide
            push_n: [30, 0, 0]       # per hand, on the object; scaled to eq. (25), capped
            verdict: "{verdict}"
            strategy: "{strategy}"
            motion: "{motion}"
