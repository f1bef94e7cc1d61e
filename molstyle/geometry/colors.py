"""Per-residue cartoon colours (sRGB 0-255): by chain, secondary structure, rainbow, uniform."""
import colorsys

import numpy as np

from molstyle.molecule.residues import HELIX, STRAND, Residues

# distinct, light enough to shade: chain A, B, C, ... (repeats after 12)
CHAIN_PALETTE = np.array([
    (104, 157, 220), (238, 130, 98), (120, 196, 120), (232, 190, 80), (170, 130, 210),
    (90, 200, 200), (230, 120, 170), (160, 170, 90), (140, 160, 235), (220, 160, 120),
    (100, 180, 150), (200, 110, 110)], np.float32)
COLORINGS = ("chain", "secondary", "rainbow", "uniform")


def chain_order(residues: Residues) -> np.ndarray:
    """(R,) each residue's chain as 0, 1, 2 ... in order of first appearance."""
    names, first, inverse = np.unique(residues.chain, return_index=True, return_inverse=True)
    rank = np.argsort(np.argsort(first))
    return rank[inverse.reshape(-1)]


def rainbow(residues: Residues) -> np.ndarray:
    """Blue at each chain's N terminus through green and yellow to red at its C terminus."""
    chain = chain_order(residues)
    polymer = residues.trace >= 0
    position = np.zeros(residues.n_residues)
    for c in np.unique(chain):
        where = np.flatnonzero((chain == c) & polymer)
        if len(where):
            position[where] = np.linspace(0.0, 1.0, len(where)) if len(where) > 1 else 0.0
    hues = (1.0 - position) * (240.0 / 360.0)
    return np.array([colorsys.hsv_to_rgb(h, 0.65, 0.95) for h in hues], np.float32).reshape(-1, 3) * 255.0


def residue_colors(residues: Residues, rep) -> np.ndarray:
    """(R, 3) float32 sRGB 0-255 after rep.cartoon_coloring."""
    coloring = rep.cartoon_coloring
    if coloring == "chain":
        return CHAIN_PALETTE[chain_order(residues) % len(CHAIN_PALETTE)]
    if coloring == "rainbow":
        return rainbow(residues)
    if coloring == "secondary":
        colors = np.empty((residues.n_residues, 3), np.float32)
        colors[:] = rep.coil_color
        colors[residues.secondary == HELIX] = rep.helix_color
        colors[residues.secondary == STRAND] = rep.strand_color
        return colors
    return np.tile(np.asarray(rep.cartoon_color, np.float32), (residues.n_residues, 1))
