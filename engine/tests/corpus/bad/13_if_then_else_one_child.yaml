trees:
  Main:
    if_then_else: [always_success]
