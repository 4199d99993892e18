include: 31_self_include.yaml
trees:
  Main: always_success
