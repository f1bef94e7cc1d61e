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

    # Uniforms computed from the properties once per draw (derive()), not per fragment:
    # llvmpipe repeats uniform-only arithmetic for every fragment it shades.
    derived_uniforms: frozenset = frozenset()

    @classmethod
    def derive(cls, values: Mapping[str, object]) -> Dict[str, object]:
        """derived_uniforms' values from the properties' (all of them, defaults filled in)."""
        return {}

    @classmethod
    def uniforms(cls, values: Mapping[str, object]) -> Dict[str, object]:
        """Uniform name -> GL value for every property that is a uniform, and the derived ones."""
        found = {prop.uniform_name: prop.to_uniform(values[name])
                 for name, prop in cls.properties().items() if prop.uniform}
        if cls.derived_uniforms:
            found.update(cls.derive(values))
        return found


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
    """An image-space effect, declared: its properties and the G-buffer inputs it
    reads (`needs`). Its GL passes live in the renderer (molstyle/render/effects/),
    registered there for the same name; nothing here knows of OpenGL."""

    kind = POST
    needs: frozenset = frozenset()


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
