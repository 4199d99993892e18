# Malformed conditions on two nodes of a sequence.
blackboard: {n: 0}
trees:
  Main:
    sequence:
      - always_success: {_successIf: "n >= 1 &&"}
      - always_success: {_failureIf: "'n' ? 1 : 2", _post: "n := n + 0.5"}
