blackboard: {mode: lift}
trees:
  Main:
    switch:
      variable: "{mode}"
      cases: [lift, push, pivot]
      children: [always_success, always_success]
