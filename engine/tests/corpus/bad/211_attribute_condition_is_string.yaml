# A pre-condition must be a bool (or a number), not a string.
always_success: {_skipIf: "'yes'"}
