"""Where a small molecule's frame goes: the frame beside the same frame with parts taken out, interleaved.

    python bench/fixed_cost.py [molecules/water.xyz] [--style default] [--size 1024x768] [--frames 40]

Variants, one Renderer each, frames alternating (the view turning 2 degrees a
frame; a frame is render_frame() + ctx.finish() on the wall clock):
  frame         as the renderer draws it
  all-maps      the scene programs built with every shadow map's code, as
                before they left out the maps the style cannot cast
  all-lights    the scene programs looping over up to MAX_LIGHTS lights of either
                kind, as before the style's lights were compiled in (LIGHT_COUNT,
                DIRECTIONAL_LIGHTS)
  point-code    the scene programs with the point lights' code where every light
                is directional (no DIRECTIONAL_LIGHTS), as before
  rim-code      the scene programs with the rim light's code where its width is 0
                (no NO_RIM), as before
  cartoon-full  the cartoon's programs with the code of every shadow map, up to
                MAX_LIGHTS lights and the rim, as before it compiled in the style's
  before        the scene as before this work: all-lights, rim-code and cartoon-full
  main          before, and the depth pre-pass chosen by the quad count alone (as
                main at d43145f: every molecule with fewer quads than pixels)
  region-clear  the G-buffer cleared only inside the molecule's rectangle (this
                frame's and the last one's), not the screen
  no-prepass    impostors in one pass, no depth pre-pass and no depth copy
  no-scene      nothing drawn: clears, the Python side and finish() alone
Then GL timer queries per pass (molstyle/render/profiler.py) of the plain frame.
"""
import argparse
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from bench.passes import pass_times  # noqa: E402
from molstyle.bench.report import variant_lines  # noqa: E402
from molstyle.bench.sampler import timed_rounds  # noqa: E402
from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.impostors import (CYLINDER_IMPOSTOR_VERTEX, IMPOSTOR_FRAGMENT,  # noqa: E402
                                       SPHERE_IMPOSTOR_VERTEX, TESTED)
from molstyle.render.region import grown  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.render.scene import (CYLINDER_VERTEX, SCENE_FRAGMENT, SPHERE_VERTEX,  # noqa: E402
                                   scene_defines, vertex_array)
from molstyle.style.loader import load_style  # noqa: E402

VARIANTS = ("frame", "all-maps", "all-lights", "point-code", "rim-code", "cartoon-full", "before", "main", "region-clear", "no-prepass", "no-scene")


def region_clear(renderer: Renderer) -> None:
    """Clear colour, normal and depth only where this or the last frame put the molecule."""
    last = {"rect": None}

    def clear(bgcolor):
        gbuffer = renderer.gbuffer
        rect = renderer.screen_region(renderer.camera())
        area = None
        if rect is not None and last["rect"] is not None:
            x0, y0 = min(rect[0], last["rect"][0]), min(rect[1], last["rect"][1])
            x1 = max(rect[0] + rect[2], last["rect"][0] + last["rect"][2])
            y1 = max(rect[1] + rect[3], last["rect"][1] + last["rect"][3])
            area = grown((x0, y0, x1 - x0, y1 - y0), 2, gbuffer.size)
        last["rect"] = rect
        r, g, b = (c / 255.0 for c in bgcolor)
        gbuffer.color_fbo.clear(r, g, b, 0.0, viewport=area)
        gbuffer.normal_fbo.clear(0.5, 0.5, 1.0, 0.0, depth=1.0, viewport=area)
    renderer.gbuffer.clear = clear


def all_shadow_maps(renderer: Renderer) -> None:
    """Rebuild the scene's draws with the code of all four shadow maps (no SHADOW_MAPS)."""
    drawables = renderer._drawables
    impostor = drawables.geometry == "impostor"
    for group in drawables.groups:
        for kind, draw in group.draws.items():
            if kind == "depth":
                continue
            defines = scene_defines(group.shader, group.connector, None, drawables.lights)
            if impostor:
                vertex = CYLINDER_IMPOSTOR_VERTEX if group.connector else SPHERE_IMPOSTOR_VERTEX
                program = renderer.programs.get(vertex, IMPOSTOR_FRAGMENT,
                                                {**defines, **TESTED} if kind == "shade" else defines)
            else:
                program = renderer.programs.get(CYLINDER_VERTEX if group.connector else SPHERE_VERTEX,
                                                SCENE_FRAGMENT, defines)
            draw.vao.release()
            mesh = drawables.cylinder if group.connector else drawables.sphere
            draw.program = program
            draw.vao = vertex_array(renderer.ctx, program, mesh, group.instances, group.connector, draw.colour)


SCENE_PARTS = ("scene", "impostors", "cartoon")   # the render modules that build scene programs


def built_without(defines_left_out, parts=SCENE_PARTS):
    """A context manager: renderers built inside it compile the scene programs of
    `parts` (render modules: spheres and bonds, impostors, the cartoon) without the
    given defines (as before those were added). `defines_left_out` may instead map
    each part to its own defines."""
    import contextlib
    import importlib
    if not isinstance(defines_left_out, dict):
        defines_left_out = {part: tuple(defines_left_out) for part in parts}

    @contextlib.contextmanager
    def patched():
        from molstyle.render import scene
        original = scene.scene_defines

        def without(left_out):
            def defines(*args, **kwargs):
                return {k: v for k, v in original(*args, **kwargs).items() if k not in left_out}
            return defines
        modules = {part: importlib.import_module(f"molstyle.render.{part}") for part in defines_left_out}
        for part, module in modules.items():
            module.scene_defines = without(defines_left_out[part])
        try:
            yield
        finally:
            for module in modules.values():
                module.scene_defines = original
    return patched()


# variant -> defines left out, per part (as the code was before them)
LEFT_OUT = {"all-lights": {part: ("LIGHT_COUNT", "DIRECTIONAL_LIGHTS") for part in SCENE_PARTS},
            "rim-code": {part: ("NO_RIM",) for part in SCENE_PARTS},
            "point-code": {part: ("DIRECTIONAL_LIGHTS",) for part in SCENE_PARTS},
            "cartoon-full": {"cartoon": ("LIGHT_COUNT", "DIRECTIONAL_LIGHTS", "SHADOW_MAPS", "NO_RIM")},
            "before": {"scene": ("LIGHT_COUNT", "DIRECTIONAL_LIGHTS", "NO_RIM"),
                       "impostors": ("LIGHT_COUNT", "DIRECTIONAL_LIGHTS", "NO_RIM"),
                       "cartoon": ("LIGHT_COUNT", "DIRECTIONAL_LIGHTS", "SHADOW_MAPS", "NO_RIM")}}


def make(ctx, molecule, style, size, variant: str) -> Renderer:
    with built_without(LEFT_OUT["before" if variant == "main" else variant] if variant in (*LEFT_OUT, "main")
                       else {}):
        renderer = Renderer(ctx, molecule, style, size=size)
    drawables = renderer._drawables
    if variant == "main" and hasattr(drawables, "use_prepass"):
        # that main's rule: the pre-pass wherever there are more pixels than quads
        drawables.use_prepass = size[0] * size[1] >= sum(group.count for group in drawables.groups)
    if variant == "all-maps":
        all_shadow_maps(renderer)
    elif variant == "region-clear":
        region_clear(renderer)
    elif variant == "no-prepass" and hasattr(renderer._drawables, "use_prepass"):
        renderer._drawables.use_prepass = False
    elif variant == "no-scene":
        renderer._drawables.draw_scene = lambda *args, **kwargs: None
    return renderer


def interleaved(ctx, molecule, style, size, frames: int, warmup: int = 3):
    renderers = {name: make(ctx, molecule, style, size, name) for name in VARIANTS}
    try:
        return timed_rounds(ctx, renderers, frames, warmup)
    finally:
        for renderer in renderers.values():
            renderer.release()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("molecule", nargs="?", type=Path, default=REPO / "molecules" / "water.xyz")
    parser.add_argument("--style", default="default")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--frames", type=int, default=40)
    args = parser.parse_args(argv)
    ctx, size = headless_context(), parse_size(args.size)
    molecule, style = read_molecule(args.molecule), load_style(args.style)
    print(f"renderer: {renderer_name(ctx)}; {args.molecule.name} {args.style} {args.size}, {args.frames} frames each")
    times = interleaved(ctx, molecule, style, size, args.frames)
    print("\n".join(variant_lines(times, width=12)))
    passes = pass_times(ctx, molecule, {args.style: style}, size, frames=8)[args.style]
    print("  GPU per pass (frame): " + ", ".join(f"{k} {v:.2f}" for k, v in passes.items()))


if __name__ == "__main__":
    main()
