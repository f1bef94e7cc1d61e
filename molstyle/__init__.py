"""molstyle: molecules rendered in a style that a JSON stylesheet describes.

The Python API (docs/api.md) is loaded on first use, so `import molstyle` is
light and imports no GL:

    import molstyle
    mol = molstyle.read("caffeine.xyz")
    molstyle.save_png(molstyle.render(mol, style="education"), "caffeine.png")
    molstyle.render_batch(["library.sdf"], "thumbs", styles=["education"])
"""

import types as _types

from molstyle import render as _render_package   # the subpackage: empty __init__, no GL

__version__ = "0.1.0"

_API = ("read", "render", "save_png", "load_style", "render_batch", "Scene", "View", "Image", "Molecule")
__all__ = [*_API, "MolstyleError", "__version__"]


def __getattr__(name):
    if name in _API:
        from molstyle import api
        return getattr(api, name)
    if name == "MolstyleError":
        from molstyle.errors import MolstyleError
        return MolstyleError
    raise AttributeError(f"module 'molstyle' has no attribute {name!r}")


class _RenderPackage(_types.ModuleType):
    """`molstyle.render` is both the renderer's subpackage and the API's render():
    calling the package renders (docs/api.md); its modules import as before."""

    def __call__(self, *args, **kwargs):
        from molstyle.api import render
        return render(*args, **kwargs)


_render_package.__class__ = _RenderPackage


def __dir__():
    return sorted(set(globals()) | set(__all__))
