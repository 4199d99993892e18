main_tree: Main
trees:
  Main:
    subtree: {tree: Sub, ports: {"9lives": "{=}"}}
  Sub:
    always_success
