# Paper Fig. 8: decide by probing, then execute. Priority lift > push > pivot (Sec. III-D 1):
# the leaving-floor SPO runs first; if the object stays, the tilt/slide SPO decides between
# push (slide) and pivot (tilt). The strategy names come from the strategies' YAML key motions
# (trees/strategies/*.yaml), so `strategy_for_verdict` maps a verdict to its strategy.
# Run with a MissionContext (behaviors::leaves); the runner reports {strategy}.
main_tree: Carry
trees:
  Carry:
    sequence:
      name: carry
      children:
        - subtree: {tree: Probe, ports: {strategy: "{strategy}", probe_grasp: "{probe_grasp}"}}
        - subtree: {tree: Execute, ports: {strategy: "{strategy}", probe_grasp: "{probe_grasp}"}}
        - release

  # Grasp where lifting would (nearest the shape's centre, Sec. III-D 2), then probe in priority
  # order. Both probes use that grasp: the catalog's statics give every grasp pair the same
  # first motion (objects/generate_catalog.py), and a pull near the top of a tall object rocks
  # it, which dips the reaction force the leaving-floor test watches (measured: the speaker
  # cabinet gripped at 0.85 m of its 0.90 m read as "lifted" at 4 N).
  Probe:
    sequence:
      name: probe
      children:
        - select_grasp_point: {strategy: lift, grasp: "{probe_grasp}"}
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

  # Grasp where the strategy wants (Sec. III-D 2), then execute; a motion error re-grasps and
  # resumes from where the object is believed to be (at most 3 attempts). A hand separation
  # or a refused motion ends the mission.
  Execute:
    sequence:
      name: execute
      children:
        - select_grasp_point: {strategy: "{strategy}", grasp: "{grasp}"}
        - fallback:
            name: regrasp_if_needed
            children:
              - strings_equal: {a: "{grasp}", b: "{probe_grasp}"}
              - sequence: [release, {reach: {grasp: "{grasp}"}}, grasp]
        - retry:
            attempts: 3
            child:
              fallback:
                name: execute_or_regrasp
                children:
                  - execute_strategy: {strategy: "{strategy}", grasp: "{grasp}", failure: "{exec_failure}"}
                  - sequence:
                      name: regrasp_after_motion_error
                      children:
                        - check: {key: "{exec_failure}", value: motion_error}
                        - release
                        - reach: {grasp: "{grasp}"}
                        - grasp
                        - always_failure
                  - always_success
        - check: {key: "{exec_failure}", value: none}
