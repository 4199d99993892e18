state_machine:
  initial: a
  states:
    a:
      on: {success: success, failure: failure}
