state_machine:
  initial: strat
  states:
    start:
      child: always_success
      on: {success: success, failure: failure}
