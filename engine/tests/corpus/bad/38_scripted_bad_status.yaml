trees:
  Main:
    scripted: {statuses: [running, done]}
