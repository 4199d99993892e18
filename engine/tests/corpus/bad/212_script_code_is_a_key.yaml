# `code` is a script written in the tree, not a blackboard key.
blackboard: {x: "a := 1"}
trees:
  Main:
    script: {code: "{x}"}
