"""The one error type the library raises for bad input.

Its message is a single line that names the file (and the place in it where
there is one), ready to print as it is; the command line turns it into exit 2.
"""


def printable(text: str) -> str:
    """Text that any UTF-8 output takes: lone surrogates (a "\\ud800" in JSON, the
    undecodable bytes of a file name) written as backslash escapes."""
    return str(text).encode("utf-8", "backslashreplace").decode("utf-8")


class MolstyleError(Exception):
    """Bad input: a molecule file, a stylesheet, an argument. One-line message."""

    def __init__(self, message: str):
        super().__init__(printable(" ".join(str(message).split("\n"))))
