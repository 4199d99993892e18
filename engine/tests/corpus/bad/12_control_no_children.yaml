trees:
  Main:
    sequence: []
