state_machine:
  initial: a
  states:
    a:
      child: always_success
      on: {success: success, failure: failure}
    a:
      child: always_failure
      on: {success: success, failure: failure}
