trees:
  A: always_success
  B: always_failure
