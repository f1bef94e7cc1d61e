"""Cartoon colours per residue: chain, secondary structure, rainbow, uniform."""
import dataclasses

import numpy as np

from molstyle.geometry.colors import CHAIN_PALETTE, residue_colors
from molstyle.molecule import read_molecule
from molstyle.molecule.residues import HELIX, STRAND
from molstyle.style.model import Representation
from tests.conftest import BUNDLED_MOLECULES


def test_every_coloring():
    hemoglobin = read_molecule(BUNDLED_MOLECULES / "4hhb.pdb").residues
    by_chain = residue_colors(hemoglobin, Representation(cartoon_coloring="chain"))
    for k, chain in enumerate(["A", "B", "C", "D"]):
        assert np.allclose(by_chain[hemoglobin.chain == chain], CHAIN_PALETTE[k])
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb").residues
    rep = Representation(cartoon_coloring="secondary", helix_color=(255, 0, 0),
                         strand_color=(0, 255, 0), coil_color=(0, 0, 255))
    colors = residue_colors(crambin, rep)
    assert np.allclose(colors[crambin.secondary == HELIX], (255, 0, 0))
    assert np.allclose(colors[crambin.secondary == STRAND], (0, 255, 0))
    assert np.allclose(colors[crambin.secondary == 0], (0, 0, 255))
    rainbow = residue_colors(crambin, dataclasses.replace(rep, cartoon_coloring="rainbow"))
    assert rainbow[0, 2] > rainbow[0, 0] and rainbow[-1, 0] > rainbow[-1, 2]   # blue N, red C
    uniform = residue_colors(crambin, dataclasses.replace(rep, cartoon_coloring="uniform",
                                                          cartoon_color=(10, 20, 30)))
    assert np.allclose(uniform, (10, 20, 30))
