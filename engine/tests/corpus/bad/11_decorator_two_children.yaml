trees:
  Main:
    inverter:
      children: [always_success, always_failure]
