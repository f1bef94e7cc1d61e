"""How far the plain frame is from the rasteriser's floor: the same frame, and the
same frame with its work taken away step by step, interleaved in one run.

    python bench/frame_floor.py [molecules/water.xyz] [--style default] [--size 1024x768] [--frames 40]

Variants, one Renderer each, frames alternating (the view turning 2 degrees a
frame; a frame is render_frame() + ctx.finish() on the wall clock):
  frame       as the renderer draws it
  prepass     the impostors' depth pre-pass forced on (the renderer's choice may differ)
  single      the impostors in one pass, pre-pass forced off
  flat        the same draws, the object shader's shade() returning the base colour
              (no lights, no rim, no sRGB encoding): what the ray cast and the
              G-buffer writes cost alone
  solid       flat, and the ray cast replaced by a disc test: every covered pixel
              writes a constant (the cost of touching the pixels at all)
  clear       nothing drawn: the clears, the Python side and finish() alone
What separates `flat`/`solid` from `frame` is shading the pixels the molecule
covers; what separates `clear` from 0 is the fixed cost of a frame.
"""
import argparse
import shutil
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.bench.report import variant_lines  # noqa: E402
from molstyle.bench.sampler import timed_rounds  # noqa: E402
from molstyle.cli.options import parse_size  # noqa: E402
from molstyle.molecule import read_molecule  # noqa: E402
from molstyle.render import programs as programs_module  # noqa: E402
from molstyle.render import renderer as renderer_module  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.resources import shaders_dir  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402

VARIANTS = ("frame", "prepass", "single", "flat", "solid", "clear")
FLAT_SHADE = "vec3 shade(Surface s) { return s.base; }\n"
SOLID_RAYCAST = (
    "#include \"geometry/impostor_raycast_real.glsl\"\n"
    "#define cast_ray(far) solid_ray()\n"
    "Hit solid_ray() { Hit h; h.found = dot(v_offset.xy, v_offset.xy) <= v_axis_radius.w * v_axis_radius.w"
    " || v_axis_radius.x != 0.0; h.position = v_position; h.normal = vec3(0.0, 0.0, 1.0);"
    " h.to_eye = vec3(0.0, 0.0, 1.0); return h; }\n")


def shader_tree(root: Path, solid: bool) -> Path:
    """A copy of shaders/ whose object shaders all shade flat (and, `solid`, whose
    ray cast is a disc test)."""
    shutil.copytree(shaders_dir(), root, dirs_exist_ok=True)
    for path in (root / "shading").glob("*.glsl"):
        text = path.read_text()
        head = "\n".join(line for line in text.splitlines() if line.startswith("uniform"))
        path.write_text(head + "\n" + FLAT_SHADE)
    (root / "common" / "rim.glsl").write_text(
        "uniform vec3 u_rim_color;\nuniform float u_rim_width;\n"
        "vec3 add_rim(Surface s, vec3 color) { return color; }\n")
    (root / "common" / "color.glsl").write_text(
        "vec3 srgb_to_linear(vec3 c) { return c; }\nvec3 linear_to_srgb(vec3 c) { return c; }\n")
    if solid:
        raycast = root / "geometry" / "impostor_raycast.glsl"
        raycast.rename(root / "geometry" / "impostor_raycast_real.glsl")
        raycast.write_text(SOLID_RAYCAST)
    return root


class TreeCache(programs_module.ProgramCache):
    """A program cache that compiles from another shader tree."""

    def __init__(self, ctx, root: Path):
        super().__init__(ctx)
        self.root = root

    def _build(self, vertex, fragment, defines):
        original = programs_module.shaders_dir
        programs_module.shaders_dir = lambda: self.root
        try:
            return super()._build(vertex, fragment, defines)
        finally:
            programs_module.shaders_dir = original


def make(ctx, molecule, style, size, variant: str, trees) -> Renderer:
    if variant in trees:
        original = renderer_module.ProgramCache
        renderer_module.ProgramCache = lambda c: TreeCache(c, trees[variant])
        try:
            renderer = type("TreeRenderer", (Renderer,), {"share_programs": False})(ctx, molecule, style, size=size)
        finally:
            renderer_module.ProgramCache = original
    else:
        renderer = Renderer(ctx, molecule, style, size=size)
    drawables = renderer._drawables
    if variant == "prepass":
        drawables.use_prepass = True
    elif variant in ("single", "flat", "solid") and hasattr(drawables, "use_prepass"):
        drawables.use_prepass = False
    elif variant == "clear":
        drawables.draw_scene = lambda *args, **kwargs: None
    return renderer


def interleaved(ctx, molecule, style, size, frames: int, warmup: int = 3):
    with tempfile.TemporaryDirectory() as tmp:
        trees = {name: shader_tree(Path(tmp) / name, name == "solid") for name in ("flat", "solid")}
        renderers = {name: make(ctx, molecule, style, size, name, trees) for name in VARIANTS}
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
    print("\n".join(variant_lines(times, width=8)))


if __name__ == "__main__":
    main()
