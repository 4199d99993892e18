# A script with an unclosed parenthesis: located at the end of the script.
script: {code: "x := (1 + 2"}
