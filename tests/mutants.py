"""Mutation check: do the tests notice when a shader or a reader is subtly wrong?

    python tests/mutants.py [NAME ...] [--list] [--keep]

Copies the repository to a temporary folder, then for each mutant in MUTANTS
applies one textual replacement to one file (GLSL, effect pass or molecule
reader), runs the tests that should notice it (pytest -x, golden images not
among them: each effect's own tests must kill its mutants) and restores the
file. Prints one line per mutant, killed or SURVIVED, and exits 1 if any
survived. A baseline run without a mutant must pass first.

The mutants are the ones issue #16 names (the SSAO, toon, DoF and edge changes
that once went unnoticed) plus reader mutants. Add one as a Mutant(...) line.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Tuple

REPO = Path(__file__).resolve().parent.parent

SSAO_TESTS = ("tests/shading/test_ssao.py", "tests/shading/test_ssao_properties.py",
              "tests/shading/test_ssao_tile.py")
TOON_TESTS = ("tests/shading/test_toon.py", "tests/shading/test_toon_properties.py")
DOF_TESTS = ("tests/shading/test_dof.py", "tests/shading/test_dof_focus.py",
             "tests/shading/test_dof_transitions.py")
EDGE_TESTS = ("tests/shading/test_edge.py", "tests/shading/test_edge_properties.py",
              "tests/shading/test_edge_strides.py")
READER_TESTS = ("tests/molecule",)


@dataclass(frozen=True)
class Mutant:
    name: str
    path: str          # relative to the repository
    old: str           # must occur exactly once in the file
    new: str
    tests: Tuple[str, ...]


SSAO = "shaders/post/ssao.frag"
BLUR = "shaders/post/blur_bilateral.frag"
BLEND = "shaders/post/ssao_blend.frag"
TOON = "shaders/shading/toon.glsl"
DOF = "shaders/post/dof_layers.glsl"
EDGE = "shaders/post/edge.frag"
EDGE_SEED = "shaders/post/edge_seed.frag"
EDGE_SPREAD = "shaders/post/edge_spread.frag"

MUTANTS = (
    # -- SSAO ---------------------------------------------------------------------------
    Mutant("ssao: no random-normal reflection", SSAO,
           "reflect(u_kernel[i], random_normal).xy", "u_kernel[i].xy", SSAO_TESTS),
    Mutant("ssao: no 1/(1+depth) offset scaling", SSAO,
           "u_radius / (1.0 + depth);", "u_radius;", SSAO_TESTS),
    Mutant("ssao: offset scaling inverted, x(1+depth)", SSAO,
           "u_radius / (1.0 + depth);", "u_radius * (1.0 + depth);", SSAO_TESTS),
    Mutant("ssao: no aspect correction", SSAO,
           "vec2(size.y / size.x, 1.0) * reach", "vec2(1.0, 1.0) * reach", SSAO_TESTS),
    Mutant("ssao: offsets doubled", SSAO,
           "random_normal).xy * to_uv", "random_normal).xy * to_uv * 2.0", SSAO_TESTS),
    Mutant("ssao: offsets x0.25", SSAO,
           "random_normal).xy * to_uv", "random_normal).xy * to_uv * 0.25", SSAO_TESTS),
    Mutant("ssao: all kernel samples on the rim", "molstyle/render/effects/ssao.py",
           "lengths = np.sqrt((np.arange(count) + rng.uniform(0.2, 0.8, count)) / count)",
           "lengths = np.ones(count)", SSAO_TESTS),
    Mutant("ssao: intensity ignored", SSAO,
           "u_intensity * ao / float(u_samples)", "ao / float(u_samples)", SSAO_TESTS),
    Mutant("ssao: exponent k ignored", BLEND,
           "darkened(c.rgb, clamp(ao, 0.0, 1.0), u_ssao_factor)",
           "darkened(c.rgb, clamp(ao, 0.0, 1.0), 1.0)", SSAO_TESTS),
    Mutant("ssao: bilateral blur disabled", BLUR,
           "o_ao = vec4(weights > 0.0 ? sum / weights : centre.x, centre.yzw);", "o_ao = centre;",
           SSAO_TESTS),
    Mutant("ssao: blur not bilateral (no depth or normal test)", BLUR,
           "other.y != 0.0 && abs(other.y - centre.y) <= tolerance\n"
           "                    && dot(unpacked_normal(other.zw), n) >= NORMAL_TOLERANCE;",
           "other.y != 0.0;", SSAO_TESTS),
    Mutant("ssao: blur does not cancel the noise tile (no box, Gaussian alone)",
           "molstyle/render/effects/ssao.py",
           "box_weight = np.where(np.abs(box) == half, 0.5, 1.0)", "box_weight = (box == 0) * 1.0",
           SSAO_TESTS),
    # -- toon ---------------------------------------------------------------------------
    Mutant("toon: no gamma in (a+b)^g", "molstyle/shading/toon.py",   # derived once per draw
           'max(float(values["scale"]) + float(values["bias"]), 1e-6) ** float(values["exponent"])',
           'max(float(values["scale"]) + float(values["bias"]), 1e-6)', TOON_TESTS),
    Mutant("toon: no gamma on the term", TOON,
           "pow(max(u_scale * nl + u_bias, 0.0), u_exponent)", "max(u_scale * nl + u_bias, 0.0)",
           TOON_TESTS),
    Mutant("toon: light colour ignored", TOON,
           "u_light_color[i] * s.base * band", "s.base * band", TOON_TESTS),
    Mutant("toon: floor -> round in the band", TOON,
           "floor(steps * term / u_toon_top)", "round(steps * term / u_toon_top)", TOON_TESTS),
    # -- depth of field -------------------------------------------------------------------
    Mutant("dof: near transition swapped (TR1, TR0)", DOF,
           "ramp(u_layers.x, u_layers.y, t)", "ramp(u_layers.y, u_layers.x, t)", DOF_TESTS),
    Mutant("dof: far transition swapped (TR3, TR2)", DOF,
           "ramp(u_layers.z, u_layers.w, t)", "ramp(u_layers.w, u_layers.z, t)", DOF_TESTS),
    # -- edge lines (seed, spread) -------------------------------------------------------
    Mutant("edge: depth gradient along x only", EDGE_SEED,
           "gradient = max(gradient, r);", "gradient = max(gradient, k < 2 ? r : 0.0);", EDGE_TESTS),
    Mutant("edge: normal gradient along x only", EDGE_SEED,
           "turn = max(turn, j);", "turn = max(turn, k < 2 ? j : 0.0);", EDGE_TESTS),
    Mutant("edge: no depth edges over a normal jump", EDGE_SEED,
           "(turn > u_normal_threshold && gradient > 0.25 * u_depth_threshold)", "false", EDGE_TESTS),
    Mutant("edge: silhouette ink on the near side too", EDGE,
           "step(spread.g, depth)", "1.0", EDGE_TESTS),
    Mutant("edge: spread ignores the distance along the row", EDGE_SPREAD,
           "float square = float(dx * dx);", "float square = 0.0;", EDGE_TESTS),
    # -- molecule readers -----------------------------------------------------------------
    Mutant("xyz: x and z columns swapped", "molstyle/molecule/readers/xyz.py",
           "_floats([row[pos:pos + 3] for row in rows]", "_floats([row[pos:pos + 3][::-1] for row in rows]",
           READER_TESTS),
    Mutant("xyz: only the first frame read", "molstyle/molecule/readers/xyz.py",
           'if frame_policy == "first":', "if True:", READER_TESTS),
    Mutant("pdb: later alternate locations kept", "molstyle/molecule/readers/pdb.py",
           "keep[alternate] = letters == letters[first][group.reshape(-1)]", "keep[alternate] = True",
           READER_TESTS),
    Mutant("pdb: atoms with alternates vanish", "molstyle/molecule/readers/pdb.py",
           "keep[alternate] = letters == letters[first][group.reshape(-1)]", "keep[alternate] = False",
           READER_TESTS),
    Mutant("pdb: HETATM flag lost", "molstyle/molecule/readers/pdb.py",
           'hetero=flat.het_flags[first] == ord("H")', 'hetero=flat.het_flags[first] == ord("A")',
           READER_TESTS),
    Mutant("bonds: no tolerance on covalent radii", "molstyle/molecule/bonds.py",
           "tolerance: float = 0.45", "tolerance: float = 0.0", READER_TESTS),
)

IGNORED = shutil.ignore_patterns(".git", ".venv", "__pycache__", "_failures", ".hypothesis",
                                 ".pytest_cache", "out", "*.egg-info", "build", "dist")


def make_copy(folder: Path) -> Path:
    copy = folder / "repo"
    shutil.copytree(REPO, copy, ignore=IGNORED, symlinks=True)
    # the installed (editable) package maps molstyle.shaders etc. to the original
    # folders; links inside the copy's package make it find its own first
    for data in ("shaders", "stylesheets", "molecules"):
        link = copy / "molstyle" / data
        if not link.exists():
            link.symlink_to(Path("..") / data)
    return copy


def environment(copy: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(copy), PYTHONDONTWRITEBYTECODE="1")
    env.pop("PYTEST_ADDOPTS", None)
    return env


def check_copy_is_used(copy: Path) -> None:
    probe = ("import molstyle, molstyle.resources as r; "
             "print(molstyle.__file__); print(r.shaders_dir().resolve())")
    out = subprocess.run([sys.executable, "-c", probe], cwd=copy, env=environment(copy),
                         capture_output=True, text=True, check=True).stdout.split()
    if not all(Path(p).resolve().is_relative_to(copy.resolve()) for p in out):
        raise SystemExit(f"mutants: the copy's package is not the one imported: {out}")


def run_tests(copy: Path, tests) -> Tuple[bool, float, str]:
    """(passed, seconds, the first failing test's name or "")."""
    start = time.perf_counter()
    result = subprocess.run([sys.executable, "-m", "pytest", "-x", "-q", "-rf", "-p", "no:cacheprovider",
                             *tests], cwd=copy, env=environment(copy), capture_output=True, text=True)
    failed = [line.split()[1] for line in result.stdout.splitlines() if line.startswith(("FAILED", "ERROR"))]
    return result.returncode == 0, time.perf_counter() - start, failed[0].split(" ")[0] if failed else ""


def apply(copy: Path, mutant: Mutant) -> str:
    path = copy / mutant.path
    text = path.read_text()
    found = text.count(mutant.old)
    if found != 1:
        raise SystemExit(f"mutants: {mutant.name}: the text to replace occurs {found} times in {mutant.path}")
    path.write_text(text.replace(mutant.old, mutant.new))
    return text


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="run only mutants whose name contains one of these")
    parser.add_argument("--list", action="store_true", help="list the mutants and exit")
    parser.add_argument("--keep", action="store_true", help="keep the temporary copy")
    args = parser.parse_args(argv)
    mutants = [m for m in MUTANTS if not args.names or any(n in m.name for n in args.names)]
    if args.list:
        for mutant in mutants:
            print(f"{mutant.name:55s} {mutant.path}")
        return 0
    folder = Path(tempfile.mkdtemp(prefix="molstyle-mutants-"))
    try:
        copy = make_copy(folder)
        check_copy_is_used(copy)
        baseline = sorted({t for m in mutants for t in m.tests})
        passed, seconds, _ = run_tests(copy, baseline)
        if not passed:
            print(f"mutants: the tests fail without a mutant ({' '.join(baseline)})", file=sys.stderr)
            return 2
        print(f"baseline: {len(baseline)} test paths pass ({seconds:.0f} s)")
        survivors = []
        for mutant in mutants:
            original = apply(copy, mutant)
            try:
                passed, seconds, killer = run_tests(copy, mutant.tests)
            finally:
                (copy / mutant.path).write_text(original)
            print(f"{'SURVIVED' if passed else 'killed':8s}  {mutant.name:52s} {seconds:4.0f} s  {killer}",
                  flush=True)
            if passed:
                survivors.append(mutant.name)
        print(f"{len(mutants) - len(survivors)} of {len(mutants)} mutants killed, "
              f"{len(survivors)} survived" + (": " + "; ".join(survivors) if survivors else ""))
        return 1 if survivors else 0
    finally:
        if args.keep:
            print(f"copy kept in {folder}")
        else:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
