# The decision part of paper Fig. 8 as a library: the `Probe` subtree, included by
# trees/decide.yaml (the decision only) and trees/carry.yaml (decide, then execute), so there is
# one copy. It lives in its own file because an included file may not set `main_tree`
# (docs/tree-authoring.md, Files).
#
# Ports: {strategy} (out: lift, push or pivot, from the strategies' key motions via
# `strategy_for_verdict`) and {probe_grasp} (out: the grasp candidate the probes used; the
# object stays grasped, and after `lifted` the hands carry its weight).
#
# Grasp where lifting would (nearest the shape's centre, Sec. III-D 2), then probe in priority
# order lift > push > pivot (Sec. III-D 1). Both probes use that grasp: the catalog's statics
# give every grasp pair the same first motion (objects/generate_catalog.py), and a pull near the
# top of a tall object rocks it, which dips the reaction force the leaving-floor test watches
# (measured: the speaker cabinet gripped at 0.85 m of its 0.90 m read as "lifted" at 4 N).
trees:
  Probe:
    sequence:
      name: probe
      children:
        - select_grasp_point: {strategy: lift, grasp: "{probe_grasp}"}
        # The probing stance: the object's near face 0.28 m ahead of the feet's middle, facing
        # it (the knees' and hands' clearance). Every catalog object stands 1.0 m beyond it from
        # a robot at the origin (six steps); an object already there needs no step.
        - walk_to: {name: approach, frame: near_face, x_m: -0.28}
        - reach: {grasp: "{probe_grasp}"}
        - grasp
        - fallback:
            name: decide
            children:
              - sequence:
                  name: leaving_floor
                  children:
                    - leaving_floor_spo: {verdict: "{lf_verdict}", saturation_n: "{saturation_n}"}
                    - strategy_for_verdict: {probe: leaving_floor, verdict: "{lf_verdict}", strategy: "{strategy}"}
              - sequence:
                  name: tilt_slide
                  children:
                    - tilt_slide_spo: {verdict: "{ts_verdict}", x_h_m: "{x_h_m}", theta_h_rad: "{theta_h_rad}"}
                    - strategy_for_verdict: {probe: tilt_slide, verdict: "{ts_verdict}", strategy: "{strategy}"}
              - mission_failure:
                  reason: "still everywhere: the object neither left the floor up to f_z,th nor tilted or slid up to the push limit"
