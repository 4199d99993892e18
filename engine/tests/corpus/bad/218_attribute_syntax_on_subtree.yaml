# A syntax error in an attribute of a subtree node.
main_tree: Main
trees:
  Main:
    subtree: {tree: Inner, _skipIf: "a >"}
  Inner:
    always_success
