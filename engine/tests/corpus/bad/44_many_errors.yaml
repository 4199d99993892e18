trees:
  Main:
    sequence:
      - always_sucess
      - inverter: [always_success, always_failure]
      - wait: {seconds: soon}
      - check: {key: "{nobody}", value: 1}
