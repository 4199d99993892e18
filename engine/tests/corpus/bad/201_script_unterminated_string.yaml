# A string literal without its closing quote.
script: {code: "msg := 'hello"}
