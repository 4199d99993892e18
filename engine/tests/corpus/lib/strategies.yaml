# A library of strategy subtrees (included by tests).
trees:
  Lift:
    sequence:
      - set: {key: "{@strategy}", value: lift}
  Push:
    sequence:
      - set: {key: "{@strategy}", value: push}
