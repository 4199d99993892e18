state_machine:
  initial: a
  states:
    a:
      child: {set: {key: "{v}", value: x}}
      outcome: "{v}"
      on: {success: success, failure: failure}
