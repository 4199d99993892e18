main_tree: Main
trees:
  Main:
    subtree: {tree: Lfit}
  Lift: always_success
