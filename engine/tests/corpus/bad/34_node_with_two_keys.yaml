trees:
  Main:
    sequence: [always_success]
    name: root
