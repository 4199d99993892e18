# An attribute is a script, not a list.
always_success: {_while: [1, 2]}
