main_tree: Main
trees:
  Main:
    subtree: {tree: Sub, _autoremap: sometimes}
  Sub:
    always_success
