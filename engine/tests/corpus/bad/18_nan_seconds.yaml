trees:
  Main:
    wait: {seconds: .nan}
