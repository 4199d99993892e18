trees:
  Loop:
    sequence: [{subtree: {tree: Loop}}]
