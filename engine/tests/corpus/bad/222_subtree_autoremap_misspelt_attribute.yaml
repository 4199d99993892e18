# `_autoremap` misspelt on a subtree: reported as a subtree field, not as an unknown attribute.
main_tree: Main
trees:
  Main:
    subtree: {tree: Sub, _autoremp: true}
  Sub:
    always_success
