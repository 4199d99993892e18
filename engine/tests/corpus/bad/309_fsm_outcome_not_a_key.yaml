state_machine:
  initial: a
  states:
    a:
      child: always_success
      outcome: verdict
      on: {success: success, failure: failure, tilt: failure}
