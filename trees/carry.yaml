# Paper Fig. 8: decide by probing, then execute. Priority lift > push > pivot (Sec. III-D 1):
# the leaving-floor SPO runs first; if the object stays, the tilt/slide SPO decides between
# push (slide) and pivot (tilt). The strategy names come from the strategies' YAML key motions
# (trees/strategies/*.yaml), so `strategy_for_verdict` maps a verdict to its strategy.
# Run with a MissionContext (behaviors::leaves); the runner reports {strategy}.
include: [lib/probe.yaml]   # the Probe subtree (decide.yaml runs it alone)
main_tree: Carry
blackboard:
  # Where the object's frame origin should end, "X,Y" in the world (m); empty: no goal, the
  # strategies work at arm's reach. `bt-run ... --goal X,Y` sets it.
  goal: ""
trees:
  Carry:
    sequence:
      name: carry
      children:
        - subtree: {tree: Probe, ports: {strategy: "{strategy}", probe_grasp: "{probe_grasp}"}}
        - subtree: {tree: Execute, ports: {strategy: "{strategy}", probe_grasp: "{probe_grasp}", goal: "{goal}"}}
        - release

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
                  - execute_strategy: {strategy: "{strategy}", grasp: "{grasp}", failure: "{exec_failure}", goal: "{goal}"}
                  - sequence:
                      name: regrasp_after_motion_error
                      children:
                        - check: {key: "{exec_failure}", value: motion_error}
                        - release
                        - reach: {grasp: "{grasp}"}
                        - grasp
                        - set: {key: "{exec_failure}", value: regrasped}
                        # fail, so that `retry` runs execute_strategy again from the re-grasp
                        - always_failure
                  # Only a completed re-grasp retries. Any other failure (hand separation,
                  # refused, a re-grasp that missed) ends the retries: succeed here so `retry`
                  # stops, and the check below fails the mission with it. (A plain
                  # always_success here also ended the retries after a good re-grasp.)
                  - inverter:
                      child: {check: {key: "{exec_failure}", value: regrasped}}
        - check: {key: "{exec_failure}", value: none}
