sequence:
  - was_entry_updated: {entry: goal}
  - wait_value_update: {entry: "{never_written}", child: always_success}
