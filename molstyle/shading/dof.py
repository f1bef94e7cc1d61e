"""`dofPost`: layered depth of field over the molecule's normalised depth (DESIGN.md §3)."""
from molstyle.shading.properties import Float, FloatList
from molstyle.shading.registry import PostEffect, register_post


@register_post("dofPost")
class DOFPost(PostEffect):
    summary = "layered depth of field: near and far layers blurred, the focus layer sharp"
    glsl = ("post/dof_blur.frag", "post/dof_compose.frag")
    needs = frozenset({"depth"})

    layers = FloatList((0.1, 0.2, 0.37, 0.43), length=4, min=0.0, max=1.0, ascending=True,
                       help="[TR0, TR1, TR2, TR3]: focus starts at TR0, near ends at TR1, far starts at TR2, focus ends at TR3 (0 front, 1 back)")
    blur_size = Float(6.0, min=0.0, max=32.0, uniform=False, help="Gaussian blur radius of the near and far layers, in pixels")
