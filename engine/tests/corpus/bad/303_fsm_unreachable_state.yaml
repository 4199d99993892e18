state_machine:
  initial: a
  states:
    a:
      child: always_success
      on: {success: success, failure: failure}
    orphan:
      child: always_success
      on: {success: a, failure: failure}
