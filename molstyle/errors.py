"""The one error type the library raises for bad input.

Its message is a single line that names the file (and the place in it where
there is one), ready to print as it is; the command line turns it into exit 2.
"""


class MolstyleError(Exception):
    """Bad input: a molecule file, a stylesheet, an argument. One-line message."""

    def __init__(self, message: str):
        super().__init__(" ".join(str(message).split("\n")))
