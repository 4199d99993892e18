trees:
  Main:
    state_machine:
      _skipIff: "done"
      _onSuccess: "count +"
      initial: a
      states:
        a:
          child: {always_success: {_while: "missing_key"}}
          on: {success: success, failure: failure}
