include: ../lib/broken.yaml
main_tree: Main
trees:
  Main:
    subtree: {tree: Broken}
