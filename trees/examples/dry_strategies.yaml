# Scripted stand-ins for the strategy subtrees, included by hello.yaml. `{@strategy}` is the
# main tree's key, so the runner's summary can report it.
trees:
  DryLift:
    retry:
      attempts: "{tries}"
      child:
        sequence:
          - scripted: {statuses: [running, failure]}
          - set: {key: "{@strategy}", value: lift}
  DryPush:
    sequence:
      - scripted: {statuses: [running, running, success]}
      - set: {key: "{@strategy}", value: push}
