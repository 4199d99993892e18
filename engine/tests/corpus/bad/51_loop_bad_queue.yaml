sequence:
  - loop_int: {queue: "1;two;3", value: "{v}", child: always_success}
  - loop_bool: {queue: [true, 2], value: "{b}", child: always_success}
