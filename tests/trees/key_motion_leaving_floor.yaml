# The generic key-motion SPO as a leaving-floor probe (issue 4: LeavingFloor as an instance of
# the key-motion SPO): each hand pulls the object up with 20 N (scaled to eq. (25), capped by
# MissionConfig::force_cap_n, Sec. III-C), and the hands' z rate and rotation rates are
# matched against lift.yaml's Table II key motion (*, *, z_dot > 0.01, 0, 0, 0).
# Run: bt-run tests/trees/key_motion_leaving_floor.yaml --object garbage_box --json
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
            probe: leaving_floor
            push_n: [0, 0, 20]          # per hand, on the object: upward
            observe: [z, alpha, beta, gamma]
            verdict: "{verdict}"
            strategy: "{strategy}"
