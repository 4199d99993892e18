loop_double: {queue: "1.5", if_empty: maybe, value: "{v}", child: always_success}
