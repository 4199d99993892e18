trees:
  Main: always_success
---
trees:
  Other: always_success
