"""The rim light, available to every object shader: declared once here, drawn by
the scene shaders (shaders/common/rim.glsl adds it to what shade() returns).
"""
from molstyle.shading.properties import Color, Float


class RimLight:
    """Mixin for ObjectShader classes: `class Gooch(RimLight, HullOutline, ObjectShader)`."""

    rim_color = Color((255, 255, 255), help="colour of the rim light, added toward the silhouette")
    rim_width = Float(0.0, min=0.0, max=1.0, help=(
        "rim light width, a fraction of each atom's (or bond's) radius on screen, growing toward the "
        "silhouette like a Fresnel term; 0 disables"))
