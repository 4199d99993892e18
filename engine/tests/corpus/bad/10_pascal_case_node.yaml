trees:
  Main:
    ReactiveSequence:
      - AlwaysSuccess
