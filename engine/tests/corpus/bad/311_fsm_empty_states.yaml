state_machine:
  initial: a
  states: {}
