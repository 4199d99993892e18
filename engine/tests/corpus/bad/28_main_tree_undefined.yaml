main_tree: Mian
trees:
  Main: always_success
