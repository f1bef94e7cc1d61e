"""The VTK side of bench/peers.py, in its own process: JSON lines in, JSON lines out.

First line: {"molecule": path, "size": [w, h], "bgcolor": [r, g, b],
"representations": {name: {"atom_scale": .., "bond_radius": ..}},
"pairings": [[representation, ssao, samples], ...]}. Then per line either
{"frame": [camera per pairing]} (renders every pairing once; answers {"ms": [...]}),
{"images": [camera per pairing], "folder": path} (answers {"images": [png paths], "coverage": [fractions]}) or {"quit": true}.
"""
import json
import sys
import time
from pathlib import Path
from types import SimpleNamespace


def main() -> int:
    from molstyle.bench.vtk_scene import VtkScene
    from molstyle.bench import cases
    from PIL import Image
    setup = json.loads(sys.stdin.readline())
    molecule = cases.read_molecule(Path(setup["molecule"]))
    scenes = [VtkScene(molecule, rep, ssao, setup["size"], SimpleNamespace(**setup["representations"][rep]),
                       setup["bgcolor"], samples) for rep, ssao, samples in setup["pairings"]]
    import vtk
    _answer({"ready": True, "vtk": vtk.vtkVersion.GetVTKVersion()})
    for line in sys.stdin:
        command = json.loads(line)
        if command.get("quit"):
            break
        cameras = command.get("frame") or command.get("images")
        times = []
        for scene, camera in zip(scenes, cameras):
            scene.set_camera(camera)
            start = time.perf_counter()
            scene.render()
            times.append((time.perf_counter() - start) * 1000.0)
        if "frame" in command:
            _answer({"ms": times})
            continue
        paths, coverage = [], []
        for (rep, ssao, _), scene in zip(setup["pairings"], scenes):
            path = Path(command["folder"]) / f"vtk-{rep}{'-ssao' if ssao else ''}.png"
            Image.fromarray(scene.image()).save(path)
            paths.append(str(path))
            coverage.append(scene.coverage())
        _answer({"images": paths, "coverage": coverage})
    for scene in scenes:
        scene.release()
    return 0


def _answer(message: dict) -> None:
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


if __name__ == "__main__":
    sys.exit(main())
