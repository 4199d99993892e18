trees:
  Main:
    check: {key: "{2fast}", value: 1}
