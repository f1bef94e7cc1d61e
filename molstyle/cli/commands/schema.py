"""`molview schema`: the stylesheet JSON Schema (or, with --view, the view
document's), for editors and other tools."""
import sys

from molstyle.style.schema import schema_text

NAME = "schema"
HELP = "print the JSON Schema (draft 2020-12) that stylesheets follow"


def add_arguments(parser):
    parser.add_argument("--view", action="store_true",
                        help="the schema of view files (.view.json, docs/views.md) instead")


def run(args) -> int:
    if getattr(args, "view", False):
        from molstyle.views.schema import schema_text as view_schema_text
        sys.stdout.write(view_schema_text())
        return 0
    sys.stdout.write(schema_text())
    return 0
