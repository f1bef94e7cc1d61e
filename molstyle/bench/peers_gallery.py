"""The same molecules and views in molstyle, VTK and PyMOL, side by side (docs/styles.md).

One row per molecule at the given size: molstyle's `advertisement` style (FXAA
on, as `molview render` draws it) | VTK's vtkMoleculeMapper with its SSAO pass
(the `peers` extra) | PyMOL's ray tracer (`pymol-open-source`, where it
installs). Every column has the same camera (eye, up, field of view) and the
same atom and bond radii; each is each renderer's own look, not a copy of ours.
A column whose package is missing says so in the image and on stderr.

    python bench/peers_gallery.py --out docs/images
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from molstyle.bench import cases

MOLECULES = ("caffeine.xyz", "c60.xyz", "4hhb.pdb")
STYLE = "advertisement"
# PyMOL, run as a script of its own: load, radii as ours, our rotation, ray trace
PYMOL_SCRIPT = """
import json, sys
import numpy
import pymol
from pymol import cmd
pymol.finish_launching(["pymol", "-cq"])
job = json.loads(sys.argv[1])
cmd.set("retain_order", 1)                # the file's atom order, as ours
cmd.load(job["molecule"], "m")
# our coordinates: PyMOL applies a PDB file's ORIGX matrix (4HHB's moves it 40 Å), we do not
xyz = numpy.load(job["coordinates"])
if len(xyz) == cmd.count_atoms("m"):
    cmd.load_coords(xyz, "m")
cmd.remove("resn HOH")
cmd.hide("everything")
cmd.show("sticks"); cmd.show("spheres")
cmd.set("sphere_scale", job["atom_scale"]); cmd.set("stick_radius", job["bond_radius"])
cmd.set("stick_color", "default"); cmd.color("grey50", "elem C")
cmd.bg_color("0x%02x%02x%02x" % tuple(job["bgcolor"]))
cmd.set("ray_shadows", 1); cmd.set("ambient_occlusion_mode", 1); cmd.set("antialias", 2)
cmd.orient("m")
view = list(cmd.get_view())
r = job["rotation"]                      # ours, row-major, model -> view
view[0:9] = [r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2]]
view[11] = -job["distance"]
view[12:15] = job["center"]
view[15], view[16] = job["near"], job["far"]
view[17] = 0.0                            # perspective
cmd.set("field_of_view", job["fov"])
cmd.set_view(view)
cmd.ray(job["size"][0], job["size"][1])
cmd.png(job["output"])
print(cmd.get_version()[0])
"""


def pymol_available() -> bool:
    try:
        import pymol  # noqa: F401,PLC0415 -- optional
        return True
    except ImportError:
        return False


def vtk_available() -> bool:
    try:
        import vtk  # noqa: F401,PLC0415 -- optional
        return True
    except ImportError:
        return False


def ours(ctx, molecule, style, size):
    from molstyle.render.renderer import Renderer
    renderer = Renderer(ctx, molecule, style, size=size, antialias=True)
    try:
        return renderer.render_image(), renderer.camera()
    finally:
        renderer.release()


def vtk_image(path, style, camera, size, folder):
    from molstyle.bench.peers import VtkWorker
    from molstyle.bench.vtk_scene import camera_fields
    from PIL import Image
    rep = style.representation
    worker = VtkWorker({"molecule": str(path), "size": list(size), "bgcolor": list(style.camera.bgcolor),
                        "representations": {"ball-and-stick": {"atom_scale": rep.atom_scale,
                                                               "bond_radius": rep.bond_radius}},
                        "pairings": [["ball-and-stick", True, 8]]})
    try:
        answer = worker.ask({"images": [camera_fields(camera)], "folder": str(folder)})
    finally:
        worker.close()
    return np.asarray(Image.open(answer["images"][0]).convert("RGB")), worker.hello["vtk"]


def pymol_image(path, molecule, style, camera, size, folder):
    from PIL import Image
    job = pymol_job(path, molecule, style, camera, size, folder)
    done = subprocess.run([sys.executable, "-c", PYMOL_SCRIPT, json.dumps(job)], capture_output=True,
                          text=True, timeout=900)
    output = Path(job["output"])
    if done.returncode != 0 or not output.exists():
        raise RuntimeError(f"PyMOL failed: {done.stderr.strip()[-300:]}")
    version = done.stdout.strip().splitlines()[-1] if done.stdout.strip() else "?"
    return np.asarray(Image.open(output).convert("RGB").resize(tuple(size))), version


def pymol_job(path, molecule, style, camera, size, folder) -> dict:
    """What the PyMOL script needs: our camera, radii and atom positions (saved beside)."""
    output = Path(folder) / f"pymol-{path.stem}.png"
    coordinates = Path(folder) / f"pymol-{path.stem}.npy"
    np.save(coordinates, np.asarray(molecule.positions(0), np.float64))
    rotation = camera.view[:3, :3]
    return {"molecule": str(path), "coordinates": str(coordinates), "atom_scale": style.representation.atom_scale,
           "bond_radius": style.representation.bond_radius, "bgcolor": list(style.camera.bgcolor),
           "rotation": rotation.tolist(), "distance": float(camera.distance),
           # PyMOL turns about the centre in model space: the model point at our view centre
           "center": (rotation.T @ (np.array([0.0, 0.0, -camera.distance]) - camera.view[:3, 3])).tolist(),
           "near": float(camera.near), "far": float(camera.far),
           "fov": float(2.0 * np.degrees(np.arctan(1.0 / camera.projection[1, 1]))),
           "size": list(size), "output": str(output)}


def placeholder(size, text):
    from PIL import Image, ImageDraw
    image = Image.new("RGB", tuple(size), (60, 60, 60))
    ImageDraw.Draw(image).text((20, size[1] // 2), text, fill=(255, 255, 255))
    return np.asarray(image)


def labelled(image, text):
    from PIL import Image, ImageDraw
    picture = Image.fromarray(image)
    ImageDraw.Draw(picture).text((12, 10), text, fill=(235, 235, 235))
    return np.asarray(picture)


def row(ctx, name, size, folder):
    from molstyle.style.loader import load_style
    path = cases.find_molecule(name).path
    molecule = cases.read_molecule(path)
    style = load_style(STYLE)
    mine, camera = ours(ctx, molecule, style, size)
    panels, versions = [labelled(mine, f"molstyle ({STYLE})")], {}
    for label, available, make in (("VTK vtkMoleculeMapper + SSAO", vtk_available, vtk_image),
                                   ("PyMOL ray tracer", pymol_available,
                                    lambda *job: pymol_image(job[0], molecule, *job[1:]))):
        if not available():
            print(f"peers_gallery: {label}: not installed", file=sys.stderr)
            panels.append(placeholder(size, f"{label}: not installed"))
            continue
        image, version = make(path.resolve(), style, camera, size, folder)
        versions[label] = version
        panels.append(labelled(image, f"{label} {version}"))
    return np.concatenate(panels, axis=1), versions


def main(argv=None) -> int:
    from PIL import Image
    from molstyle.cli.options import parse_size
    from molstyle.render.context import headless_context
    parser = argparse.ArgumentParser(prog="bench/peers_gallery.py", description=__doc__.splitlines()[0])
    parser.add_argument("molecules", nargs="*", default=list(MOLECULES))
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--out", type=Path, default=Path("out"),
                        help="folder for peers_<molecule>.png (default out/; docs/images/ when asked)")
    args = parser.parse_args(argv)
    size = parse_size(args.size)
    args.out.mkdir(parents=True, exist_ok=True)
    ctx = headless_context()
    with tempfile.TemporaryDirectory(prefix="peers-gallery-") as folder:
        for name in args.molecules:
            picture, versions = row(ctx, name, size, folder)
            output = args.out / f"peers_{Path(name).name.split('.')[0]}.png"
            Image.fromarray(picture).save(output, optimize=True)
            print(output, json.dumps(versions))
    return 0


if __name__ == "__main__":
    sys.exit(main())
