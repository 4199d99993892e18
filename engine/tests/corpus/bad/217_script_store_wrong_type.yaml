# A float key cannot hold a string.
blackboard: {speed: 1.5}
trees:
  Main:
    script: {code: "speed = 'fast'"}
