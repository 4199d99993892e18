trees:
  Main:
    wait: {}
