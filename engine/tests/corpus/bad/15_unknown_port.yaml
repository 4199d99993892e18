trees:
  Main:
    retry:
      attemps: 3
      child: always_failure
