"""`depthCuePost`: fog with depth, as PyMOL's depth_cue (and VMD's, ChimeraX's).

The declaration; the GL pass is molstyle/render/effects/depthcue.py. Depth t is
linear view depth normalised over the molecule's own extent (0 its front, 1 its
back) as in `dofPost`, so it means the same in orthographic and perspective views
and at any zoom. The fog is 0 up to `start`, rises linearly to `strength` at `end`,
and mixes each molecule pixel toward the fog colour (the background by default);
the background itself is left as it is.
"""
from molstyle.shading.properties import Bool, Color, Float
from molstyle.shading.registry import PostEffect, register_post


@register_post("depthCuePost")
class DepthCuePost(PostEffect):
    summary = "depth cueing: far parts of the molecule fade into the background (fog)"
    needs = frozenset({"depth"})

    start = Float(0.0, min=0.0, max=1.0, help="where the fog begins: 0 the molecule's front, 1 its back")
    end = Float(1.0, min=0.0, max=2.0, help="where the fog reaches `strength` (past 1: beyond the molecule's back)")
    strength = Float(0.6, min=0.0, max=1.0, help="how much of the fog colour a pixel at `end` takes (1: all of it)")
    use_background = Bool(True, uniform=False, help="true: fog toward the camera's bgcolor; false: toward fog_color")
    fog_color = Color((255, 255, 255), help="fog colour [r, g, b] when use_background is false")
