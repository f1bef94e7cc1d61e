"""Molecules: the Molecule model, element data, bond perception and file readers."""
from molstyle.molecule.model import Molecule
from molstyle.molecule.readers import read_molecule

__all__ = ["Molecule", "read_molecule"]
