try_catch: [always_success]
