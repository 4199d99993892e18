main_tree: Main
trees:
  Main:
    subtree: {tree: Sub, autoremap: true}
  Sub:
    always_success
