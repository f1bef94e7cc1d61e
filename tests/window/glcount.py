"""Counting the GL objects a context holds: moderngl keeps no count, so wrap its factories.

Every object made through a wrapped factory is remembered; the live ones are
those not yet released (moderngl swaps a released object's handle for
InvalidObject).
"""
from collections import Counter

import moderngl

FACTORIES = ("buffer", "texture", "depth_texture", "texture_array", "texture3d", "texture_cube",
             "framebuffer", "simple_framebuffer", "renderbuffer", "depth_renderbuffer",
             "program", "vertex_array", "simple_vertex_array", "query", "sampler", "scope")


class GLObjectCounter:
    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self.made = []
        self.total = Counter()   # every object made while counting, by kind

    def __enter__(self) -> "GLObjectCounter":
        for name in FACTORIES:
            original = getattr(self.ctx, name, None)
            if original is not None:
                setattr(self.ctx, name, self._wrap(name, original))
        return self

    def __exit__(self, *exc) -> None:
        for name in FACTORIES:
            self.ctx.__dict__.pop(name, None)   # back to the class's methods

    def _wrap(self, kind, original):
        def make(*args, **kwargs):
            obj = original(*args, **kwargs)
            self.made.append((kind, obj))
            self.total[kind] += 1
            if len(self.made) % 256 == 0:
                self._forget_released()   # so that counting holds no memory of its own
            return obj
        return make

    def _forget_released(self) -> None:
        self.made = [(kind, obj) for kind, obj in self.made if _alive(obj)]

    def live(self) -> Counter:
        """Objects made while counting and not released, by kind."""
        self._forget_released()
        return Counter(kind for kind, _ in self.made)


def _alive(obj) -> bool:
    return not isinstance(getattr(obj, "mglo", None), moderngl.InvalidObject)
