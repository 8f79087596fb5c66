"""What a command's stderr says besides its progress and messages.

Progress lines (``[package.module] ...``, ``still working: ...``), notes and debug lines come
before a command's end; a bad input or a failed run ends with one line of its own. The tests of
that one line look at the lines that are not progress or messages.
"""

MESSAGE_PREFIXES = ("[", "still working", "evtorque: note: ", "evtorque: debug: ")


def error_lines(stderr: str) -> list[str]:
    """The lines of `stderr` that are neither progress nor messages (errors and warnings)."""
    return [line for line in stderr.strip().splitlines() if line.strip() and not line.startswith(MESSAGE_PREFIXES)]
