trees:
  Main:
    sequence:
      - retry: {attempts: three, child: always_failure}
      - repeat: {cycles: 2.5, child: always_success}
      - run_once: {then_skip: maybe, child: always_success}
