"""`dofPost`: layered depth of field over the molecule's normalised depth (DESIGN.md §3).

The declaration; the GL passes and the method are in molstyle/render/effects/dof.py.
Depth t is linear depth normalised over the molecule's own extent (0 its front,
1 its back), so a stylesheet means the same for every molecule and zoom; by
default (`autofocus`) it counts from the subject at the image centre instead. With
`layers` = [TR0, TR1, TR2, TR3] a pixel is near for t <= TR0, lerp(near, focus)
to TR1, focus to TR2, lerp(focus, far) to TR3, far beyond.
"""
from molstyle.shading.properties import Bool, Float, FloatList, Selection
from molstyle.shading.registry import PostEffect, register_post


@register_post("dofPost")
class DOFPost(PostEffect):
    summary = "layered depth of field: near and far layers blurred, the focus layer sharp"
    needs = frozenset({"depth", "normal"})

    layers = FloatList((0.1, 0.2, 0.37, 0.43), length=4, min=0.0, max=1.0, ascending=True,
                       help="[TR0, TR1, TR2, TR3]: focus starts at TR0, near ends at TR1, far starts at TR2, focus ends at TR3 (0 front, 1 back)")
    blur_size = Float(6.0, min=0.0, max=32.0, uniform=False, help=(
        "Gaussian blur radius of the near and far layers, in pixels of a 768-pixel-high image "
        "(it scales with the image, so a still looks the same at any size)"))
    soft_edges = Bool(True, help="blur each layer from its own pixels and the near layer's coverage with it: soft near edges, no glow (false: the plain method)")
    autofocus = Bool(True, uniform=False, help=(
        "without `focus`: the focus follows the subject, the front of the atoms at the image centre, "
        "and `layers` count in units of the molecule's diameter from there, so a flat molecule is sharp "
        "all over (false: `layers` span the molecule's own depth, 0 front to 1 back)"))
    focus = Selection(help="atoms to keep sharp: the focus layer is centred on their depth range and `layers` count from there (none: the molecule's own depth)")
