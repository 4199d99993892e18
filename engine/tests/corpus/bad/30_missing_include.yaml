include: [does_not_exist.yaml]
trees:
  Main: always_success
