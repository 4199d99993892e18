trees:
  Main:
    timeout: {seconds: -1, child: always_success}
