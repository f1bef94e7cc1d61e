"""`molview schema`: the stylesheet JSON Schema (or, with --view, the view
document's), for editors and other tools.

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
    parser.add_argument("--view", action="store_true",
                        help="the schema of view files (.view.json, docs/views.md) instead")


def run(args) -> int:
    if getattr(args, "view", False):
        from molstyle.views.schema import SCHEMA_FILE as VIEW_SCHEMA_FILE, schema_text as view_schema_text
        if args.path:
            print(VIEW_SCHEMA_FILE)
        else:
            sys.stdout.write(view_schema_text())
        return 0
    if args.path:
        print(SCHEMA_FILE)
        return 0
    sys.stdout.write(schema_text())
    return 0
