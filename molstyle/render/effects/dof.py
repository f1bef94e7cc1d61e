"""The passes of `dofPost` (declared in molstyle/shading/dof.py): layered depth of
field over the molecule's normalised depth (DESIGN.md §3).

Depth t is linear depth normalised over the molecule's own extent (0 its front, 1
its back; the background lies beyond 1), so a stylesheet means the same for
every molecule and zoom. With `layers` = [TR0, TR1, TR2, TR3] a pixel is
  near for t <= TR0, lerp(near, focus) to TR1, focus to TR2, lerp(focus, far) to
  TR3, far beyond.
One pass splits the image into its two layers at half resolution
(post/dof_split.frag: per layer its pixels' colour premultiplied by their
membership and their coverage, the depth read once per pixel; and per layer
each pixel's own membership, 8-bit, four pixels a texel, so the composition
reads no depth, normal or radius); a separable
Gaussian blurs both layers together, x then y, two taps a bilinear fetch
(post/dof_blur.frag, its taps from `blur_kernel`); the composition upsamples
them bilinearly (premultiplied: by coverage) and mixes them with the sharp
full-resolution image (post/dof_compose.frag). Half resolution costs a quarter
of the fill and the blur hides it. A layer no pixel can fall in this frame (C60
focused on its front has no near layer) is left out of the shaders and gets
no render target (`layer_defines`, post/dof_targets.glsl).

The plain method blurs the whole image and picks per pixel by its own depth, so
near atoms keep a sharp outline (the pixels around them are focus pixels) and
in-focus atoms glow into the blurred far layer around them. With `soft_edges`
(the default) each layer is blurred only from its own pixels, weighted by their
layer membership and normalised (no focus colour leaks into the far layer: no
glow), and the near layer's coverage is blurred with it. The near layer is laid
over the rest opaque where a near atom is (the pixel's own membership) and where
its blurred coverage is a half or more (its silhouette), fading out a blur radius
beyond: a blurred near atom hides what lies behind it (the hidden pixels are
unknown after the scene pass, so a see-through edge could only show a guess) and
no sharp rim of an in-focus atom shows at its edge.

Without `focus`, `autofocus` (the default) focuses on the subject: the front of
the atoms at the image centre (render/effects/autofocus.py) sits a third of the
way into the focus layer [TR1, TR2], and depth counts in units of the molecule's
diameter from there, the same in every view, so a flat molecule seen face on is
sharp all over and a ball's front is sharp where its back is soft.

A pixel's layer is that of its atom's centre (its depth plus the atom's radius
times its normal's z), not of its own surface point, so an atom across a layer
border is blurred as a whole, not half sharp and half soft. The radius is read
from the G-buffer (how the normal turns across the screen, post/dof_layers.glsl)
once per 2x2 pixels, unless every atom has the same one. The blur radius is in
pixels of a 768-pixel-high image and scales with the target.

With `focus` (a selection, docs/rules.md) the depth is normalised so that the
selected atoms sit in the middle of the focus layer [TR1, TR2] (and follow it as
the molecule turns): the layers keep the molecule's depth as their unit and
count from there; where the selection is deeper than the focus layer the unit
grows until it fits, so every selected atom stays sharp.
"""
from typing import Sequence, Tuple

import numpy as np

from molstyle.render.effects import EffectPass, register_pass
from molstyle.render.effects.autofocus import SubjectCache
from molstyle.render.targets import half_size

REFERENCE_HEIGHT = 768.0   # blur_size is in pixels of an image this high
SUBJECT_IN_BAND = 1.0 / 3.0   # where the subject's front sits in [TR1, TR2]
MAX_TAPS = 64                 # fetches of one blur direction at most (a compile-time count each)


def blur_radius(properties, size) -> float:
    """blur_size in pixels of the target: scaled from a 768-pixel-high image."""
    return float(properties["blur_size"]) * size[1] / REFERENCE_HEIGHT


@register_pass("dofPost")
class DOFPass(EffectPass):
    glsl = ("post/dof_split.frag", "post/dof_blur.frag", "post/dof_compose.frag")
    glsl_variants = tuple((fragment, defines) for fragment in glsl for defines in (
        {"DOF_NO_NEAR": True}, {"DOF_NO_FAR": True}, {"DOF_ONE_RADIUS": True},
        {"DOF_NO_NEAR": True, "DOF_ONE_RADIUS": True}, {"DOF_NO_FAR": True, "DOF_ONE_RADIUS": True},
        {"DOF_TAPS": 9}))   # layer_defines, blur_kernel
    internal_uniforms = frozenset({"u_direction", "u_kernel", "u_atom_radius"})

    def __init__(self):
        self.subject = SubjectCache()

    def reach(self, post, properties):
        # the blur spreads a layer by its radius; half-resolution texels and the
        # bilinear upsample add a few pixels
        return blur_radius(properties, post.size) + 6

    def run(self, post, properties) -> None:
        radius = blur_radius(properties, post.size)
        layers = self._layer_uniforms(post, properties, self.subject) if radius > 0.0 else None
        defines = layer_defines(post, layers) if layers else {}
        if radius <= 0.0 or {"DOF_NO_NEAR", "DOF_NO_FAR"} <= set(defines):
            # nothing to blur, or every pixel in focus: the image as it is
            post.ctx.copy_framebuffer(post.output, post.gbuffer.target_for(post.color))
            return
        compose = post.program("post/dof_compose.frag", defines)
        post.draw(compose, post.output, {"color": post.color, **self._blurred(post, layers, radius, defines)},
                  layers)

    def _blurred(self, post, layers: dict, radius: float, defines: dict) -> dict:
        """{"near", "far": the layers at half resolution, blurred, premultiplied by
        their coverage; "near_weights", "far_weights": each pixel's membership}
        (post/dof_split.frag), without what the defines leave out
        (post/dof_targets.glsl)."""
        size = half_size(post.size)
        names = kept_targets(defines)
        layers_only = [n for n in names if not n.endswith("_weights")]
        split, split_fbo = post.scratch.get_many("dof-layers", size, len(names))
        across, across_fbo = post.scratch.get_many("dof-across", size, len(layers_only))
        blurred, blurred_fbo = post.scratch.get_many("dof-blurred", size, len(layers_only))
        # inside the output's region, each pass covers what the next one reads:
        # the y blur reads the x blur +-radius, which reads the split +-radius
        post.draw(post.program("post/dof_split.frag", defines), split_fbo,
                  {"color": post.color, "depth": post.depth, "normal": post.normal}, layers,
                  grow=2 * radius + 8)
        kernel = blur_kernel(radius * size[1] / post.size[1])
        blur = post.program("post/dof_blur.frag", {**defines, "DOF_TAPS": len(kernel["u_kernel"])})
        for direction, source, target, grow in (((1.0, 0.0), split, across_fbo, radius + 6),
                                                ((0.0, 1.0), across, blurred_fbo, 4)):
            post.draw(blur, target, dict(zip(layers_only, source)),
                      {"u_direction": direction, **kernel}, grow=grow)
        return {**dict(zip(names, split)), **dict(zip(layers_only, blurred))}

    @staticmethod
    def _layer_uniforms(post, properties, subject=None):
        return {"u_layers": tuple(float(v) for v in properties["layers"]),
                "u_soft_edges": bool(properties["soft_edges"]),
                "u_depth_range": layer_depth_range(post, properties, subject),
                "u_atom_radius": post.frame.selections.median_visible_radius}


def blur_kernel(radius: float) -> dict:
    """The taps of one direction of the Gaussian of `radius` texels (sigma half of
    it, cut at the radius), as u_kernel (offset in texels, weight; the weights sum
    to 1; post/dof_blur.frag compiles for its length). Two neighbouring taps on a
    side are one bilinear fetch between them, placed by their weights. Past
    MAX_TAPS taps they spread out evenly over the radius."""
    taps = min(int(np.ceil(radius)), MAX_TAPS - 1)
    stride = radius / taps if taps else 0.0
    offsets = np.arange(1, taps + 1) * stride
    sigma = max(radius * 0.5, 0.5)
    weights = np.exp(-offsets ** 2 / (2.0 * sigma * sigma))
    pairs = [(0.0, 1.0)]
    for i in range(0, taps, 2):
        o, w = offsets[i:i + 2], weights[i:i + 2]
        at = float((o * w).sum() / w.sum())
        pairs += [(at, float(w.sum())), (-at, float(w.sum()))]
    kernel = np.array(pairs, np.float32)
    kernel[:, 1] /= kernel[:, 1].sum()
    return {"u_kernel": [(float(o), float(w)) for o, w in kernel]}


def kept_targets(defines: dict) -> list:
    """The split pass's render targets, in order (post/dof_targets.glsl): the
    layers some pixel can fall in, then their per-pixel memberships."""
    names = [n for n in ("near", "far") if f"DOF_NO_{n.upper()}" not in defines]
    return names + [f"{n}_weights" for n in names]


def layer_defines(post, layers: dict) -> dict:
    """The shaders' variant: DOF_ONE_RADIUS where every visible atom has the same
    radius (the median is each one's: none is measured, post/dof_layers.glsl), and
    while the view moves (Frame.interacting: the radius measured from the normals
    is most of the split pass; with the median an atom whose radius is far from it
    may sit a little off its layer for the moment the view moves, the blur is the same);
    DOF_NO_NEAR, DOF_NO_FAR where no pixel of the molecule can fall in that layer
    (the background, far, blurs to itself): its half of the work is left out."""
    radii = post.frame.selections.radii[post.frame.selections.visible]
    one = post.frame.interacting or len(radii) == 0 or float(radii.max() - radii.min()) <= 1e-4 * float(radii.max())
    low, high = pixel_depth_range(post, layers, 0.0 if one else 4.0 * layers["u_atom_radius"])
    tr = layers["u_layers"]
    defines = {"DOF_ONE_RADIUS": one, "DOF_NO_NEAR": low >= tr[1], "DOF_NO_FAR": high < tr[2]}
    return {name: True for name, on in defines.items() if on}


def pixel_depth_range(post, layers: dict, error: float) -> Tuple[float, float]:
    """Bounds of the normalised depth a pixel of the molecule can have: its
    surfaces lie between the molecule's front and back, and an atom's pixel counts
    at its centre, behind its surface by at most its radius (the largest) plus the
    `error` of a measured radius; the background (2) is far and blurs to itself."""
    start, end = layers["u_depth_range"]
    extent = max(end - start, 1e-4)
    front, back = (float(v) for v in post.frame.depth_range)
    radii = post.frame.selections.radii[post.frame.selections.visible]
    reach = float(radii.max()) if len(radii) else 0.0
    low, high = (front - start) / extent, (back + reach + error - start) / extent
    return min(max(low, 0.0), 0.99999), min(max(high, 0.0), 0.99999)   # as post/dof_layers.glsl clamps


def layer_depth_range(post, properties, subject=None) -> Tuple[float, float]:
    """The view distances that normalised depth 0 and 1 stand for: around the
    `focus` selection's part in view; else (or where it picks nothing) around the
    subject (`autofocus`); else the molecule's own front and back."""
    molecule = tuple(float(v) for v in post.frame.depth_range)
    focus = properties.get("focus")
    if focus is not None:
        selected = subject.focus_range(post.frame, focus) if subject is not None \
            else post.frame.selection_depth_range(focus)
        if selected is not None:
            return focus_depth_range(molecule, selected, properties["layers"])
    if not properties.get("autofocus", False) or subject is None:
        return molecule
    front = subject.front(post.frame)
    if front is None:
        return molecule
    return subject_depth_range(front, 2.0 * float(post.frame.bounds.radius), properties["layers"])


def subject_depth_range(front: float, unit: float, layers: Sequence[float]) -> Tuple[float, float]:
    """Depth 0 and 1 a `unit` apart, with the subject's `front` a third into [TR1, TR2]."""
    at = float(layers[1]) + SUBJECT_IN_BAND * (float(layers[2]) - float(layers[1]))
    start = front - at * unit
    return start, start + unit


def focus_depth_range(molecule: Tuple[float, float], selected: Tuple[float, float],
                      layers: Sequence[float]) -> Tuple[float, float]:
    """A depth range of at least the molecule's extent that puts `selected` in the
    middle of the focus layer [TR1, TR2], wholly inside it."""
    extent = max(molecule[1] - molecule[0], 1e-4)
    band = max(float(layers[2]) - float(layers[1]), 1e-3)
    extent = max(extent, (selected[1] - selected[0]) / band)
    front = (selected[0] + selected[1]) / 2.0 - (float(layers[1]) + float(layers[2])) / 2.0 * extent
    return front, front + extent
