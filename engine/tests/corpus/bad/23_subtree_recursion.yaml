main_tree: A
trees:
  A:
    sequence: [always_success, {subtree: {tree: B}}]
  B:
    fallback: [{subtree: {tree: A}}]
