blackboard:
  target: {xyz: [1, 0], rpy: [0, 0, 0]}
trees:
  Main: always_success
