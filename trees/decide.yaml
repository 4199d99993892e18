# The decision of paper Fig. 8 only: probe (trees/lib/probe.yaml, the same `Probe` subtree
# trees/carry.yaml runs), then let go. `bt-run trees/decide.yaml --object NAME --json` reports
# the {strategy} the probes chose and, from the simulator's ground truth, each verdict's latency
# after the physical event (`spo`, see docs/trace-format.md). A lifted object is set back down
# by the release (the hands stop carrying it).
include: [lib/probe.yaml]
main_tree: Decide
trees:
  Decide:
    sequence:
      name: decide_only
      children:
        - subtree: {tree: Probe, ports: {strategy: "{strategy}", probe_grasp: "{probe_grasp}"}}
        - release
