# The left of an assignment is a key.
script: {code: "x := 1; 3 = x"}
