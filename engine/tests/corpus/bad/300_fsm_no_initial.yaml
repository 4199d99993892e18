state_machine:
  states:
    a:
      child: always_success
      on: {success: success, failure: failure}
