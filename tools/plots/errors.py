"""The error of a missing or malformed input, and the exit code plot.py gives for it."""

EXIT_BAD_INPUT = 2


class InputError(Exception):
    """A missing or malformed input file; the message names the file."""
