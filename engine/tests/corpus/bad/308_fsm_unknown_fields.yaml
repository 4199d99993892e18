state_machine:
  initial: a
  transitions: {}
  states:
    a:
      child: always_success
      next: b
      on: {success: success, failure: failure}
