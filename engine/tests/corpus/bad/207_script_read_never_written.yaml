# A condition reads keys that no node writes.
sequence:
  - script_condition: {code: "ready && battery > 0.2"}
