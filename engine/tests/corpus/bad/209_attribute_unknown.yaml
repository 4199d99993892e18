# There is no `_onStart` attribute.
always_success: {_onStart: "x := 1"}
