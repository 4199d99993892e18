trees:
  Main:
    sequence:
      - set: {key: "{mass}", value: 12.5}
      - set: {key: "{mass}", value: heavy}
      - check: {key: "{mass}", op: ">", value: 10}
