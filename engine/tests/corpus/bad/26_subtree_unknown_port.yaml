main_tree: Main
trees:
  Main:
    subtree: {tree: Lift, ports: {gaol: "{target}"}}
  Lift:
    check: {key: "{goal}", value: 1}
