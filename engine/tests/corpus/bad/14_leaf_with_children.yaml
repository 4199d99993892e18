trees:
  Main:
    always_success: [always_failure]
