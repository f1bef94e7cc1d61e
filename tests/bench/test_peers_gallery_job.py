"""The PyMOL column gets our atom positions (bench/peers_gallery.py): PyMOL applies a PDB
file's ORIGX matrix on load, which moved 4HHB 40 Å out of our camera's view."""
import numpy as np

from molstyle.bench import cases, peers_gallery
from molstyle.render.context import headless_context
from molstyle.style.loader import load_style


def test_the_pymol_job_carries_our_positions_and_the_script_loads_them(tmp_path):
    path = cases.find_molecule("4hhb.pdb").path
    molecule = cases.read_molecule(path)
    style = load_style(peers_gallery.STYLE)
    _, camera = peers_gallery.ours(headless_context(), molecule, style, (64, 48))
    job = peers_gallery.pymol_job(path, molecule, style, camera, (64, 48), tmp_path)
    saved = np.load(job["coordinates"])
    assert saved.shape == (molecule.n_atoms, 3)
    np.testing.assert_allclose(saved, molecule.positions(0))
    # the camera centre is in those coordinates: near our molecule's middle, not PyMOL's ORIGX frame
    assert np.linalg.norm(np.asarray(job["center"]) - saved.mean(axis=0)) < 5.0
    script = peers_gallery.PYMOL_SCRIPT
    assert 'cmd.set("retain_order", 1)' in script
    assert script.index("retain_order") < script.index("cmd.load(") < script.index("cmd.load_coords(")
