# A multi-line (block) script: the error points at the scalar.
script:
  code: |
    a := 1;
    b := a +
