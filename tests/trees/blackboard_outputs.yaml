# bt-run --json's `blackboard` (issue 17): a tree whose final blackboard is known.
#   - `attempts` and `home` are initial values; `label`, `ratio`, `done` are written by `set`;
#   - the subtree `Count` writes its private `scratch` (must not appear) and its `result`,
#     remapped to the main tree's `counted` (must appear as `counted`, never as `result`);
#   - `never` is an output of a branch that is never ticked (must be absent).
main_tree: Main
blackboard:
  attempts: 3
  home: {xyz: [0.5, -0.25, 0.0], rpy: [0.0, 0.0, 1.5]}
trees:
  Main:
    sequence:
      - set: {key: "{label}", value: carried}
      - set: {key: "{ratio}", value: 0.25}
      - subtree: {tree: Count, ports: {result: "{counted}"}}
      - fallback:
          - always_success
          - set: {key: "{never}", value: 1}
      - set: {key: "{done}", value: true}
  Count:
    sequence:
      - set: {key: "{scratch}", value: 99}
      - set: {key: "{result}", value: 7}
