# A tree that fails after two ticks (bt-run exits 1).
trees:
  Main:
    sequence:
      - scripted: {statuses: [running, failure]}
      - always_success
