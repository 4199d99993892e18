include: ../lib/strategies.yaml
main_tree: Main
trees:
  Main: always_success
  Lift: always_failure
