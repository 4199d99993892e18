# An int key compared with a string (BehaviorTree.CPP would convert; this engine refuses).
blackboard: {a: 1}
trees:
  Main:
    script_condition: {code: "a == 'one'"}
