"""`outlinePost`: object-ID outlines, the clean per-object lines of Mol*'s
illustrative style, without the noise of depth and normal edges.

The declaration; the pass is molstyle/render/effects/outline_post.py. Because it
needs "id", the scene pass writes each fragment's object ID (its atom, and the
shader instance drawing it) into an extra G-buffer target for this style only.
"""
from molstyle.shading.properties import Bool, Color, Float, Option
from molstyle.shading.registry import PostEffect, register_post


@register_post("outlinePost")
class OutlinePost(PostEffect):
    summary = "lines where the object ID changes: between atoms, or between the stylesheet's selections"
    needs = frozenset({"id", "depth"})

    line_color = Color((0, 0, 0), help="colour of the lines")
    width = Float(1.5, min=0.5, max=8.0, uniform=False, help=(
        "line width in pixels (times the screen's pixel ratio), anti-aliased; "
        "drawn on the farther object's side, so nearer objects keep their shape"))
    level = Option("atom", ("atom", "selection"), help=(
        "which objects get lines between them: every atom (a half-bond belongs to its atom), "
        "or only the groups different shader instances draw (the rules' selections, e.g. chains or a ligand)"))
    background = Bool(True, help="also outline objects against the background (their silhouettes)")
