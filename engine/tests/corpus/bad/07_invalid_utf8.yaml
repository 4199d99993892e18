trees:
  Main: always_success
  # bad byte: ÿþ
