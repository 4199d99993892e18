# An empty script.
script: {code: "   "}
