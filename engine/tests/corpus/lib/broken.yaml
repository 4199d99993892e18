trees:
  Broken:
    sequence:
      - wiat: {seconds: 1}
