trees:
  Main:
    timeout: {seconds: 1e400, child: always_success}
