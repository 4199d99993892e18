parallel_all:
  max_failures: 3
  children: [always_success, always_failure]
