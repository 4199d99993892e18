# Paper Fig. 8 as a state machine (docs/tree-authoring.md, State machines): the flow of
# trees/carry.yaml (with trees/lib/probe.yaml), state by state, making the same decisions.
#   bt-run trees/examples/carry_fsm.yaml --object drawer --json
#   bt-run trees/examples/carry_fsm.yaml --check
#
# Probe in priority order lift > push > pivot (Sec. III-D 1) with the grasp lifting would use;
# a proved strategy goes to its own grasp (Sec. III-D 2), re-grasping if it differs; then the
# strategy runs. A motion error re-grasps and resumes (at most 3 attempts, as carry.yaml's
# `retry: {attempts: 3}`): `execute_strategy` writes why it failed into {exec_failure}, the
# execute states' outcome key, so `motion_error` has its own transition and any other failure
# (hand separation, refused, out of reach) ends the mission. Every state name shows up in the
# trace as `CarryFsm/carry/<state>`.
main_tree: CarryFsm
trees:
  CarryFsm:
    state_machine:
      name: carry
      initial: grasp_for_probe
      states:
        grasp_for_probe:
          child:
            sequence:
              - select_grasp_point: {strategy: lift, grasp: "{probe_grasp}"}
              - walk_to: {name: approach, frame: near_face, x_m: -0.28}
              - reach: {grasp: "{probe_grasp}"}
              - grasp
          on: {success: probe_leaving_floor, failure: failure}
        probe_leaving_floor:
          child:
            sequence:
              - leaving_floor_spo: {verdict: "{lf_verdict}", saturation_n: "{saturation_n}"}
              - strategy_for_verdict: {probe: leaving_floor, verdict: "{lf_verdict}", strategy: "{strategy}"}
          on: {success: select_grasp, failure: probe_tilt_slide}
        probe_tilt_slide:
          child:
            sequence:
              - tilt_slide_spo: {verdict: "{ts_verdict}", x_h_m: "{x_h_m}", theta_h_rad: "{theta_h_rad}"}
              - strategy_for_verdict: {probe: tilt_slide, verdict: "{ts_verdict}", strategy: "{strategy}"}
          on: {success: select_grasp, failure: still_everywhere}
        still_everywhere:
          child:
            mission_failure:
              reason: "still everywhere: the object neither left the floor up to f_z,th nor tilted or slid up to the push limit"
          on: {success: failure, failure: failure}
        select_grasp:
          child: {select_grasp_point: {strategy: "{strategy}", grasp: "{grasp}"}}
          on: {success: same_grasp, failure: failure}
        same_grasp:
          child: {strings_equal: {a: "{grasp}", b: "{probe_grasp}"}}
          on: {success: execute_1, failure: regrasp_for_strategy}
        regrasp_for_strategy:
          child: {sequence: [release, {reach: {grasp: "{grasp}"}}, grasp]}
          on: {success: execute_1, failure: failure}
        execute_1:
          child: {execute_strategy: {strategy: "{strategy}", grasp: "{grasp}", failure: "{exec_failure}"}}
          outcome: "{exec_failure}"
          on: {success: release, motion_error: regrasp_1, failure: failure}
        regrasp_1:
          child: {sequence: [release, {reach: {grasp: "{grasp}"}}, grasp]}
          on: {success: execute_2, failure: failure}
        execute_2:
          child: {execute_strategy: {strategy: "{strategy}", grasp: "{grasp}", failure: "{exec_failure}"}}
          outcome: "{exec_failure}"
          on: {success: release, motion_error: regrasp_2, failure: failure}
        regrasp_2:
          child: {sequence: [release, {reach: {grasp: "{grasp}"}}, grasp]}
          on: {success: execute_3, failure: failure}
        execute_3:
          child: {execute_strategy: {strategy: "{strategy}", grasp: "{grasp}", failure: "{exec_failure}"}}
          outcome: "{exec_failure}"
          # carry.yaml re-grasps after the third motion error too, then gives up.
          on: {success: release, motion_error: regrasp_3, failure: failure}
        regrasp_3:
          child: {sequence: [release, {reach: {grasp: "{grasp}"}}, grasp]}
          on: {success: failure, failure: failure}
        release:
          child: release
          on: {success: success, failure: failure}
