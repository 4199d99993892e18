# `=` assigns an existing key; nothing creates `counter` (use `:=`).
script: {code: "counter = 1"}
