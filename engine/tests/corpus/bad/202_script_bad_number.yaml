# A number that runs into a name (BehaviorTree.CPP: `3foo` is invalid).
blackboard: {a: 1}
trees:
  Main:
    script_condition: {code: "a > 3foo"}
