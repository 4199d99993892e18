# `script` needs its `code`.
sequence:
  - script: {name: init}
