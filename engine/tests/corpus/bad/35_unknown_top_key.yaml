tress:
  Main: always_success
main_tree: Main
