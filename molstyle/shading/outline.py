"""The hull outline, available to every object shader: declared once here, drawn by
the hull pass (molstyle/render/hull.py) for any group whose `hull_size` is above 0.
"""
from molstyle.shading.properties import Color, Float, Int


class HullOutline:
    """Mixin for ObjectShader classes: `class Basic(HullOutline, ObjectShader)`."""

    outline_color = Color((0, 0, 0), help="colour of the hull outline")
    hull_size = Float(0.0, min=0.0, max=0.2, uniform=False, help=(
        "hull outline width, in clip-space units (1 = half the image height; 0.02 is a thin line), "
        "the same at every zoom but never more than 0.3 of an atom's radius on screen at 0.02 (the cap grows as the square root of hull_size, to one radius at most); "
        "0 disables the hull pass. Bonds get one hull from atom to atom"))
    hull_gap = Float(0.25, min=0.0, max=2.0, uniform=False, help=(
        "how far behind an atom's or bond's centre, in its own radii, something must lie for its "
        "outline to be drawn over it: a line wherever the object passes in front of another, "
        "whatever their colours, and none where two merely intersect at nearly the same depth "
        "(larger: only clearly separated layers get a line)"))
    hull_depth_taper = Float(0.0, min=0.0, max=1.0, uniform=False, help=(
        "the share by which the line narrows from the molecule's front to its back (0: the same "
        "width at every depth; 0.5: half as wide at the back), so the lines of the front layers "
        "of a crystal do not cut the atoms of the back layers into pieces"))
    hull_bridge = Int(0, min=0, max=2, uniform=False, help=(
        "background between two outlines at most this many pixels wide is inked, so the back "
        "layers of a crystal show no white threads between nearly touching lines; a wider gap "
        "is left as it is (0: no bridging). Only between objects two atom radii apart in depth, "
        "and only for the impostor back-end's atoms and bonds: two more draws of their hull, about "
        "a fifth of a crystal's frame on llvmpipe, so off unless a style asks (education-hull: 2)"))

    @classmethod
    def unseen(cls, values):
        if values["hull_size"] <= 0:
            quiet = "this instance draws no outline (its hull_size is 0)"
            return {"outline_color": quiet, "hull_gap": quiet, "hull_bridge": quiet,
                    "hull_depth_taper": quiet}
        return {}
