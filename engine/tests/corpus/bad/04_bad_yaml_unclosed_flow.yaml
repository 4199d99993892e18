trees:
  Main: {sequence: [always_success, always_failure
