# Errors inside a state's child are found like anywhere else.
state_machine:
  initial: a
  states:
    a:
      child: {probe: {lable: x}}
      on: {success: success, failure: failure}
