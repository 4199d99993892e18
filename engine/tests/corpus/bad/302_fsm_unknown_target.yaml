state_machine:
  initial: probe
  states:
    probe:
      child: always_success
      on: {success: exectue, failure: failure}
    execute:
      child: always_success
      on: {success: success, failure: failure}
