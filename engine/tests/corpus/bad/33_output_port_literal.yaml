trees:
  Main:
    set: {key: strategy, value: lift}
