trees:
  Main:
    retry: {attempts: 99999999999999999999999, child: always_failure}
