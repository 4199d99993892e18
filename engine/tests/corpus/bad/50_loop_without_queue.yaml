loop_int: {value: "{v}", child: always_success}
