"""`molview schema`: the stylesheet JSON Schema, for editors and other tools.

Its `$id` is what stylesheets name in `"$schema"`; `--path` prints where the
installed package keeps the file, to map that ID to it in an editor's settings.
"""
import sys

from molstyle.style.schema import SCHEMA_FILE, schema_text

NAME = "schema"
HELP = "print the JSON Schema (draft 2020-12) that stylesheets follow"


def add_arguments(parser):
    parser.add_argument("--path", action="store_true",
                        help="print the path of the schema file shipped with molstyle instead")


def run(args) -> int:
    if args.path:
        print(SCHEMA_FILE)
        return 0
    sys.stdout.write(schema_text())
    return 0
