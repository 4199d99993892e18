trees:
  Main:
    parallel:
      success_count: 3
      children: [always_success, always_success]
