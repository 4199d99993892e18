# `else` is a status: failure, success, running or skipped.
precondition: {if: "true", else: maybe, child: always_success}
