"""`molview schema`: the stylesheet JSON Schema, for editors and other tools."""
import sys

from molstyle.style.schema import schema_text

NAME = "schema"
HELP = "print the JSON Schema (draft 2020-12) that stylesheets follow"


def add_arguments(parser):
    pass


def run(args) -> int:
    sys.stdout.write(schema_text())
    return 0
