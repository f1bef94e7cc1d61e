"""The shader registry: stylesheet name -> declared shader class.

Object shaders colour atoms and connectors in the scene pass; post effects run
on the G-buffer after it. Each class declares its properties once as class
attributes (see properties.py); this module knows nothing of OpenGL.
"""
from types import MappingProxyType
from typing import Dict, Mapping, Type

from molstyle.shading.properties import Property

OBJECT = "object"
POST = "post"


class Shader:
    """Base of all registered shaders. Subclasses set `kind`, `summary`, properties."""

    kind = ""
    name = ""          # stylesheet spelling, set by the register decorators
    summary = ""       # one line for the designer's listing

    @classmethod
    def properties(cls) -> Dict[str, Property]:
        found = {}
        for klass in cls.__mro__:  # the class's own first, then mixins' (HullOutline)
            for attr, value in vars(klass).items():
                if isinstance(value, Property):
                    found.setdefault(attr, value)
        return found

    @classmethod
    def defaults(cls) -> Dict[str, object]:
        return {name: prop.default for name, prop in cls.properties().items()}

    @classmethod
    def uniforms(cls, values: Mapping[str, object]) -> Dict[str, object]:
        """Uniform name -> GL value for every property that is a uniform."""
        return {prop.uniform_name: prop.to_uniform(values[name])
                for name, prop in cls.properties().items() if prop.uniform}


class ObjectShader(Shader):
    """Shades atoms and connectors. `glsl` is the shading-function file under shaders/."""

    kind = OBJECT
    glsl = ""

    @classmethod
    def unseen(cls, values: Mapping[str, object]) -> Dict[str, str]:
        """Property -> why it cannot show with these values (all properties, defaults
        filled in): the loader warns when a stylesheet sets one of them."""
        return {}


class PostEffect(Shader):
    """An image-space effect. `needs` names the G-buffer inputs it reads.

    The renderer makes one object per shader instance and calls `run` once a
    frame with a PostFrame (molstyle.render.postchain): the frame gives the input
    colour, the G-buffer, the output target and helpers for passes, so an effect
    never touches the renderer's internals. GL objects an effect makes itself
    (a noise texture, say) are released in `release`.
    """

    kind = POST
    glsl: tuple = ()
    needs: frozenset = frozenset()
    # uniforms the effect's passes set themselves (a blur direction, say), beside
    # its declared properties and the frame's common ones
    internal_uniforms: frozenset = frozenset()

    def run(self, frame, properties) -> None:
        raise NotImplementedError(f"post effect {self.name!r} has no renderer")

    def reach(self, frame, properties):
        """How many pixels beyond the pixels it is given changed (the scene's
        molecule, or the effects' before it) this effect can change, or None
        for anywhere: it then runs on the whole screen (render/region.py)."""
        return None

    def release(self) -> None:
        """Free GL objects this effect created itself (scratch targets are the frame's)."""


_REGISTRY: Dict[str, Type[Shader]] = {}


def _register(name: str, base: type):
    def decorate(cls):
        if not issubclass(cls, base):
            raise TypeError(f"{cls.__name__} must derive from {base.__name__}")
        if name in _REGISTRY:
            raise ValueError(f"shader {name!r} registered twice")
        cls.name = name
        _REGISTRY[name] = cls
        return cls
    return decorate


def register_object(name: str):
    return _register(name, ObjectShader)


def register_post(name: str):
    return _register(name, PostEffect)


def registry() -> Mapping[str, Type[Shader]]:
    """Every registered shader, after importing the built-in ones."""
    import molstyle.shading.builtin  # noqa: F401  (registers on import)
    return MappingProxyType(_REGISTRY)


def get(name: str) -> Type[Shader]:
    return registry()[name]
