# Arithmetic on a string key.
blackboard: {name: bob}
trees:
  Main:
    script: {code: "n := name - 1"}
