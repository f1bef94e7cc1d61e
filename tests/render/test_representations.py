"""Representations per atom: representation.mode for the molecule, a rule's
`representation` per selection (ball-and-stick, spacefill, licorice, cartoon, hidden)."""
import numpy as np
import pytest

from molstyle.molecule import elements, read_molecule
from molstyle.molecule.selection import select
from molstyle.render.instances import build_mesh
from molstyle.render.instances import build_geometry, style_atoms
from molstyle.style.loader import load_style_text
from tests.conftest import BUNDLED_MOLECULES


@pytest.fixture(scope="module")
def hemoglobin():
    return read_molecule(BUNDLED_MOLECULES / "4hhb.pdb")


PROTEIN_STYLE = """{
  "representation": {"bond_radius": 0.2},
  "rules": [
    {"select": {"protein": true}, "representation": "cartoon"},
    {"select": {"water": true}, "representation": "hidden"},
    {"select": {"ligand": true}, "representation": "ball-and-stick"}
  ]
}"""


def geometry_of(molecule, text):
    style = load_style_text(text, "test.json")
    styling = style_atoms(molecule, style.representation, style.mapping.atom, style.mapping.connector,
                          style.rules)
    geometry = build_geometry(molecule, style.representation, style.mapping.atom,
                              style.mapping.connector, styling=styling)
    return style, styling, geometry


def drawn_spheres(geometry):
    return sum(len(a.radii) for a in geometry.atoms.values())


def test_rules_draw_protein_as_cartoon_ligands_as_balls_and_hide_waters(hemoglobin):
    style, styling, geometry = geometry_of(hemoglobin, PROTEIN_STYLE)
    ligand = select(hemoglobin, {"ligand": True})
    # the spheres are exactly the ligands' atoms (hemes, phosphate): no protein, no water
    assert drawn_spheres(geometry) == ligand.sum()
    spheres = np.concatenate([a.centers for a in geometry.atoms.values()])
    assert np.allclose(np.sort(spheres, axis=0), np.sort(hemoglobin.positions(0)[ligand], axis=0))
    mesh, _ = build_mesh(hemoglobin, styling, style.representation, 0)
    assert mesh.segments == 4 and mesh.helices == hemoglobin.residues.segments(1)
    # the hemes keep their bonds; no half-bond touches the protein or a water
    bonds = np.concatenate([b.starts for b in geometry.bonds.values()])
    assert len(bonds) and np.isin(bonds.view([("", bonds.dtype)] * 3),
                                  hemoglobin.positions(0)[ligand].view([("", bonds.dtype)] * 3)).all()


def test_mode_sets_every_atom_and_rules_override_it(hemoglobin):
    text = '{"representation": {"mode": "hidden"}, "rules": [{"select": {"residue": ["HEM"]}, "representation": "spacefill"}]}'
    _, styling, geometry = geometry_of(hemoglobin, text)
    heme = select(hemoglobin, {"residue": ["HEM"]})
    assert drawn_spheres(geometry) == heme.sum() and not geometry.bonds   # spacefill: no sticks
    radii = np.concatenate([a.radii for a in geometry.atoms.values()])
    assert np.allclose(np.sort(radii), np.sort(elements.vdw_radii(hemoglobin.numbers[heme])))


def test_licorice_atoms_are_as_thick_as_the_bonds(hemoglobin):
    _, styling, geometry = geometry_of(hemoglobin, '{"representation": {"mode": "licorice", "bond_radius": 0.3}}')
    radii = np.concatenate([a.radii for a in geometry.atoms.values()])
    assert np.allclose(radii, 0.3) and drawn_spheres(geometry) == hemoglobin.n_atoms
    assert sum(len(b.radii) for b in geometry.bonds.values()) == hemoglobin.n_bonds   # one row a bond


def test_ball_and_stick_is_as_before(hemoglobin):
    _, styling, geometry = geometry_of(hemoglobin, "{}")
    assert drawn_spheres(geometry) == hemoglobin.n_atoms
    assert build_mesh(hemoglobin, styling, load_style_text("{}", "t.json").representation, 0) is None


def test_a_rule_colour_colours_the_cartoon(hemoglobin):
    text = PROTEIN_STYLE.replace('"representation": "cartoon"}',
                                 '"representation": "cartoon"}, {"select": {"chain": ["B"]}, "color": [255, 0, 0]}')
    style, styling, _ = geometry_of(hemoglobin, text)
    mesh, rows = build_mesh(hemoglobin, styling, style.representation, 0)
    chain_b = hemoglobin.residues.chain[mesh.residue] == "B"
    assert np.allclose(rows[chain_b, 6:9], (1.0, 0.0, 0.0))
    assert not np.allclose(rows[~chain_b, 6:9], (1.0, 0.0, 0.0))


def test_small_molecules_look_as_before_in_every_built_in_style():
    """The built-ins' protein rules select nothing in caffeine: every atom a sphere."""
    from molstyle.style.loader import load_style
    from molstyle.style.sources import builtin_names
    caffeine = read_molecule(BUNDLED_MOLECULES / "caffeine.xyz")
    for name in builtin_names():
        style = load_style(name)
        styling = style_atoms(caffeine, style.representation, style.mapping.atom,
                              style.mapping.connector, style.rules)
        assert styling.spheres().all() and styling.sticks().all(), name


def test_a_misspelt_representation_is_one_clear_message(tmp_path):
    from molstyle.errors import MolstyleError
    with pytest.raises(MolstyleError, match=r'bad.json:1:\d+: rules\[0\]\.representation: .*did you mean "cartoon"'):
        load_style_text('{"rules": [{"select": {}, "representation": "cartton"}]}', "bad.json")


def test_what_is_framed_is_the_spheres_and_the_cartoons_trace(hemoglobin):
    _, styling, _ = geometry_of(hemoglobin, PROTEIN_STYLE)
    radii, mask = styling.framed(hemoglobin, 2.0)
    trace = hemoglobin.residues.trace[hemoglobin.residues.kind == 1]
    assert mask[trace].all() and np.allclose(radii[trace], 2.0)
    side_chains = select(hemoglobin, {"protein": True}) & ~np.isin(np.arange(hemoglobin.n_atoms), trace)
    assert not mask[side_chains].any() and not mask[select(hemoglobin, {"water": True})].any()
    assert mask[select(hemoglobin, {"ligand": True})].all()
