blackboard: {goal: 1}
trees:
  Main:
    check: {key: "{=}", value: 1}
