# `+=` on a key nothing creates.
sequence:
  - script: {code: "total += 2"}
  - script_condition: {code: "total > 1"}
