state_machine:
  initial: a
  states:
    a:
      child: always_success
      on: {success: success}
