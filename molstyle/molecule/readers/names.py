"""Elements guessed from atom and residue names, for PDB files without element columns.

CHARMM, NAMD and older tools leave columns 77-78 blank and name atoms freely
(HT1, HN, HB1, HG12, OT1, SOD, CLA). The rules follow the established guessers
(MDAnalysis' guess_atom_element, VMD's name-based guess), with residue context
where a name alone is ambiguous:
1. an ion residue (SOD, POT, CLA, CAL, MG, ZN ...) whose atom is named after it or
   after the ion's symbol is that ion (CA in CAL is calcium, CA in ALA carbon);
2. a few names are metals or halogens wherever they sit (FE in a heme, MG in a
   chlorophyll, CL1 and BR in ligands, SE in selenomethionine);
3. a name whose letters start with H is a hydrogen (HT1, HN, HG12, 1HB);
4. otherwise the first letter, when it is an element symbol (OT1 -> O, CB -> C).
"""
import re

from molstyle.molecule import elements

# Residue names of single ions, as CHARMM/NAMD, AMBER and the PDB write them.
ION_RESIDUES = {
    "SOD": "Na", "NA": "Na", "NA+": "Na", "POT": "K", "K": "K", "K+": "K",
    "CLA": "Cl", "CL": "Cl", "CL-": "Cl", "CAL": "Ca", "CA": "Ca", "CA2": "Ca",
    "MG": "Mg", "MG2": "Mg", "ZN": "Zn", "ZN2": "Zn", "CES": "Cs", "CS": "Cs",
    "LIT": "Li", "LI": "Li", "RUB": "Rb", "RB": "Rb", "BAR": "Ba", "BA": "Ba",
    "CAD": "Cd", "CD2": "Cd", "FE": "Fe", "FE2": "Fe", "FE3": "Fe", "CU": "Cu",
    "CU1": "Cu", "MN": "Mn", "NI": "Ni", "CO": "Co", "HG": "Hg", "IOD": "I",
    "BR": "Br", "SR": "Sr", "AL": "Al",
}
# Names that mean the same element in any residue (digits aside: FE1, CL2).
ELEMENT_NAMES = {"FE": "Fe", "MG": "Mg", "ZN": "Zn", "MN": "Mn", "CU": "Cu", "NI": "Ni",
                 "CL": "Cl", "BR": "Br", "SE": "Se"}
_NOT_LETTERS = re.compile(r"[^A-Z]")


def guess_element(name: str, residue: str) -> str:
    """The element symbol for an atom `name` in `residue`, or '' when there is no good guess."""
    name, residue = str(name).strip().upper(), str(residue).strip().upper()
    letters = _NOT_LETTERS.sub("", name)
    if not letters:
        return ""
    ion = ION_RESIDUES.get(residue)
    if ion and letters in (_NOT_LETTERS.sub("", residue), ion.upper()):
        return ion
    if letters in ELEMENT_NAMES:
        return ELEMENT_NAMES[letters]
    if letters[0] == "H":
        return "H"
    return letters[0] if elements.atomic_number(letters[0]) else ""
