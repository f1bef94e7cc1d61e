"""The floor under a large molecule's frame: as many bare quads as the renderer draws.

    python bench/quad_floor.py [--atoms 1000000] [--style ball-and-stick] [--frames 3]

In one run, alternating: the renderer's frame of 1CRN tiled to --atoms (impostors:
one quad per bond; atoms as the renderer chooses, point sprites where spheres are
tiny, and again forced to quads; render_frame() + ctx.finish()), and the same
number of quads, each a few pixels big, drawn instanced by a program that only
places them and writes a constant (no ray cast, no shading, no G-buffer), and
that floor with the atoms' quads as bare points. What the bare draws cost is
llvmpipe's vertex and primitive work: no renderer drawing that many primitives
can be faster on this machine.
"""
import argparse
import statistics
import sys
import time
from pathlib import Path

import moderngl
import numpy as np

REPO = Path(__file__).resolve().parent.parent
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

from molstyle.bench import cases  # noqa: E402
from molstyle.bench.sampler import framed  # noqa: E402
from molstyle.bench.tiling import copies_for, tiled  # noqa: E402
from molstyle.providers.camera import View, rotation_matrix  # noqa: E402
from molstyle.render.context import headless_context, renderer_name  # noqa: E402
from molstyle.render.renderer import Renderer  # noqa: E402
from molstyle.style.loader import load_style  # noqa: E402

BARE_VERTEX = """#version 330
in vec2 a_corner;
in vec3 a_center;
in float a_radius;
void main() { gl_Position = vec4(a_center.xy + a_corner * a_radius, a_center.z, 1.0); }
"""
BARE_FRAGMENT = "#version 330\nout vec4 o_color;\nvoid main() { o_color = vec4(1.0); }\n"
BARE_POINT_VERTEX = """#version 330
in vec3 a_center;
in float a_radius;
void main() { gl_Position = vec4(a_center, 1.0); gl_PointSize = a_radius * 768.0; }
"""


class BareQuads:
    """`count` instanced quads of about 2 pixels, spread over a 1024x768 target."""

    def __init__(self, ctx, count: int, size=(1024, 768), points: int = 0):
        self.ctx = ctx
        self.fbo = ctx.simple_framebuffer(size)
        self.program = ctx.program(vertex_shader=BARE_VERTEX, fragment_shader=BARE_FRAGMENT)
        rng = np.random.default_rng(1)
        rows = np.column_stack([rng.uniform(-1, 1, (count, 2)), rng.uniform(0, 1, count),
                                np.full(count, 2.0 / size[1])]).astype("f4")
        self.buffers = [ctx.buffer(np.array([(-1, -1), (1, -1), (-1, 1), (1, 1)], "f4").tobytes()),
                        ctx.buffer(np.array([0, 1, 2, 2, 1, 3], "i4").tobytes()), ctx.buffer(rows.tobytes())]
        corners, indices, instances = self.buffers
        self.vao = ctx.vertex_array(self.program, [(corners, "2f", "a_corner"),
                                                   (instances, "3f 1f/i", "a_center", "a_radius")],
                                    index_buffer=indices, index_element_size=4)
        self.count = count
        # the first `points` rows again as one vertex each (gl_PointSize: the quad's side)
        self.points = points
        self.point_program = ctx.program(vertex_shader=BARE_POINT_VERTEX, fragment_shader=BARE_FRAGMENT)
        self.point_vao = ctx.vertex_array(self.point_program, [(instances, "3f 1f", "a_center", "a_radius")])

    def frame(self) -> None:
        self.fbo.use()
        self.fbo.clear()
        self.vao.render(moderngl.TRIANGLES, instances=self.count)

    def point_frame(self) -> None:
        """`points` rows as points, as many rows as remain as quads (rows are random:
        which ones does not matter)."""
        self.fbo.use()
        self.fbo.clear()
        self.ctx.enable(moderngl.PROGRAM_POINT_SIZE)
        self.point_vao.render(moderngl.POINTS, vertices=self.points)
        self.ctx.disable(moderngl.PROGRAM_POINT_SIZE)
        self.vao.render(moderngl.TRIANGLES, instances=self.count - self.points)

    def release(self) -> None:
        for obj in (self.vao, self.point_vao, self.program, self.point_program, self.fbo, *self.buffers):
            obj.release()


def timed(ctx, draw) -> float:
    ctx.finish()
    start = time.perf_counter()
    draw()
    ctx.finish()
    return (time.perf_counter() - start) * 1000.0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--atoms", type=int, default=1_000_000)
    parser.add_argument("--style", default="ball-and-stick")
    parser.add_argument("--frames", type=int, default=3)
    args = parser.parse_args(argv)
    ctx = headless_context()
    base = cases.read_molecule(cases.find_molecule("1crn.pdb").path)
    molecule = tiled(base, copies_for(args.atoms, base))
    renderer = Renderer(ctx, molecule, cases.load_case_style(args.style, load_style), geometry="impostor")
    drawables = renderer._drawables
    quads = sum(group.count for group in drawables.groups)
    atoms = sum(group.count for group in drawables.groups if not group.connector)
    bare = BareQuads(ctx, quads, points=atoms)
    times = {"renderer": [], "renderer, quads": [], "bare quads": [], "bare points": []}
    points = []

    def forced(value):
        def frame():
            drawables.use_points = value
            renderer.render_frame()
            points.append(drawables.points)
        return frame

    draws = {"renderer": forced(None), "renderer, quads": forced(False),
             "bare quads": bare.frame, "bare points": bare.point_frame}
    try:
        for i in range(args.frames + 1):
            renderer.set_view(framed(renderer, View(rotation=rotation_matrix(0, 2.0 * i, 0))))
            for name, draw in draws.items():
                took = timed(ctx, draw)
                if i:
                    times[name].append(took)
    finally:
        bare.release()
        renderer.release()
    print(f"renderer: {renderer_name(ctx)}; {molecule.n_atoms} atoms, {args.style}, {quads} quads "
          f"({atoms} atoms: points chosen {points[0]}), 1024x768")
    for name, values in times.items():
        median = statistics.median(values)
        print(f"  {name:15s} {median:8.0f} ms/frame  {1000.0 / median:5.2f} FPS")
    for ours, floor in (("renderer", "bare points"), ("renderer, quads", "bare quads"),
                        ("renderer", "renderer, quads")):
        ratio = statistics.median([a / b for a, b in zip(times[ours], times[floor])])
        print(f"  {ours} / {floor}, same rounds: {ratio:.2f}")


if __name__ == "__main__":
    main()
