trees:
  Main:
    sequence:
      - always_sucess
      - fallbak: [always_success]
