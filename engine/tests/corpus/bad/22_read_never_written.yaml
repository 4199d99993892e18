trees:
  Main:
    sequence:
      - check: {key: "{strategy}", value: lift}
      - wait: {seconds: "{pause_s}"}
