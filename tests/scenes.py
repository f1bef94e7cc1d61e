"""Small synthetic molecules and styles for tests that isolate one effect."""
import numpy as np

from molstyle.molecule import elements
from molstyle.molecule.model import Molecule
from molstyle.style.model import (CameraSettings, LightSettings, ShaderInstance, ShaderMapping,
                                  Style)


def molecule(symbols, positions, bonds=()):
    """A one-frame Molecule from element symbols, positions (ångström) and index pairs."""
    symbols = np.array(symbols)
    numbers = np.array([elements.atomic_number(s) for s in symbols], np.int16)
    frames = np.asarray(positions, np.float32).reshape(1, len(symbols), 3)
    pairs = np.asarray(bonds, np.int32).reshape(-1, 2)
    return Molecule(symbols, numbers, frames, pairs, np.ones(len(pairs), np.int8), name="test")


def style(shader="default", properties=None, post=(), lights=(), orthographic=False,
          bgcolor=(255, 255, 255), **representation):
    """A Style with one object shader for atoms and bonds and the given post effects.

    `post` is a sequence of (shader name, properties) pairs.
    """
    from molstyle.style.model import Representation
    shaders = {"obj": ShaderInstance("obj", shader, dict(properties or {}))}
    names = []
    for i, (name, props) in enumerate(post):
        shaders[f"post{i}"] = ShaderInstance(f"post{i}", name, dict(props or {}))
        names.append(f"post{i}")
    return Style(camera=CameraSettings(orthographic=orthographic, bgcolor=tuple(bgcolor)),
                 shaders=shaders, mapping=ShaderMapping("obj", "obj", tuple(names)),
                 lights=tuple(lights), representation=Representation(**representation))


def light(position, movable=True, **settings):
    return LightSettings(type="directional", position=tuple(position), movable=movable, **settings)


def foreground(image, bgcolor=(255, 255, 255)):
    """Boolean mask of the pixels that are not background."""
    return np.any(image != np.array(bgcolor, np.uint8), axis=2)


def dilate(mask, steps):
    """Grow a boolean mask by `steps` pixels (4-neighbourhood)."""
    out = mask.copy()
    for _ in range(steps):
        grown = out.copy()
        grown[1:] |= out[:-1]
        grown[:-1] |= out[1:]
        grown[:, 1:] |= out[:, :-1]
        grown[:, :-1] |= out[:, 1:]
        out = grown
    return out


def erode(mask, steps):
    return ~dilate(~mask, steps)


def sphere_view(mol, sty, aspect, zoom=1.0):
    """A View pinned to the framing before views fitted the outline (issue #17): the
    bounding sphere of every atom, radii included, about its box's middle, filling
    1/camera.margin of the smaller side (in perspective: inside the view cone). For
    tests whose scales in pixels were set by it."""
    import math
    from molstyle.providers.camera import View
    from molstyle.render.instances import style_atoms
    radii = style_atoms(mol, sty.representation, sty.mapping.atom, sty.mapping.connector, sty.rules).radii
    frames = mol.frames
    low = frames.min(axis=(0, 1)) - radii.max(initial=0.0)
    high = frames.max(axis=(0, 1)) + radii.max(initial=0.0)
    center = (low + high) / 2.0
    reach = np.linalg.norm(frames - center, axis=2).max(initial=0.0) + radii.max(initial=0.0)
    extent = float(max(reach, 0.5)) * sty.camera.margin
    if not sty.camera.orthographic:   # the old eye distance: the sphere's tangents in the tighter half-angle
        tan = math.tan(math.radians(sty.camera.fov) / 2.0)
        half_angle = math.atan(min(1.0, aspect) * tan)
        extent *= tan * min(1.0, aspect) / math.sin(half_angle)
    return View(zoom=zoom, center=tuple(float(v) for v in center), extent=extent)


def watch_post_draws(monkeypatch, on_draw) -> None:
    """Every post-effect draw from now on calls on_draw(fragment, uniforms, run): its
    fragment shader's path, its uniforms, and run() drawing it."""
    from molstyle.render.postchain import PostFrame
    names = {}
    program, draw = PostFrame.program, PostFrame.draw

    def named_program(self, fragment, defines=None):
        made = program(self, fragment, defines)
        names[made.glo] = fragment
        return made

    def watched_draw(self, shader, target, textures, uniforms=None, grow=None):
        on_draw(names[shader.glo], uniforms, lambda: draw(self, shader, target, textures, uniforms, grow))
    monkeypatch.setattr(PostFrame, "program", named_program)
    monkeypatch.setattr(PostFrame, "draw", watched_draw)
