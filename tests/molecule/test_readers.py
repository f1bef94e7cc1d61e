import gzip

import numpy as np
import pytest

from molstyle.molecule import Molecule, elements, read_molecule
from molstyle.molecule.readers import sniff

# Every file of molecules/ (the shared sample set, the largest gzip-compressed): format, atoms per frame, frames, bonds.
# (SOURCES.md gives RDKit/OpenBabel counts as guides: 4HHB 4636, 1CRN 337, 2JUY 401.)
SHARED_FILES = {
    "1crn.cif": ("mmcif", 327, 1, 337),
    "1crn.pdb": ("pdb", 327, 1, 337),
    "2juy_nmr_ensemble.pdb.gz": ("pdb", 392, 24, 401),
    "4hhb.cif.gz": ("mmcif", 4779, 1, 4631),  # no CONECT in mmCIF: 5 stretched heme bonds fewer
    "4hhb.pdb": ("pdb", 4779, 1, 4636),
    "9bhh.cif.gz": ("mmcif", 92756, 1, 93904),
    "anthracene.sdf": ("sdf", 24, 1, 26),
    "anthracene.xyz": ("xyz", 24, 1, 26),
    "as4o6_constructed.xyz": ("xyz", 10, 1, 12),
    "c60.xyz": ("xyz", 60, 1, 90),
    "c60_ase.xyz": ("xyz", 60, 1, 90),
    "caffeine.sdf": ("sdf", 24, 1, 25),
    "caffeine.xyz": ("xyz", 24, 1, 25),
    "mg_hcp_4x4x3.cif": ("cif", 96, 1, 383),
    "mg_hcp_4x4x3.extxyz": ("extxyz", 96, 1, 383),
    "nacl_rocksalt_3x3x3.cif": ("cif", 216, 1, 540),
    "nacl_rocksalt_3x3x3.extxyz": ("extxyz", 216, 1, 540),
    "water.xyz": ("xyz", 3, 1, 2),
    "water_trajectory.xyz.gz": ("xyz", 297, 100, 186),
}
BUNDLED_FILES = ["water.xyz", "caffeine.xyz", "caffeine.sdf", "anthracene.xyz", "anthracene.sdf",
                 "c60.xyz", "nacl_rocksalt_3x3x3.extxyz", "as4o6_constructed.xyz",
                 "mg_hcp_4x4x3.extxyz", "4hhb.pdb", "1crn.pdb"]


def test_the_table_covers_every_shared_file(shared):
    assert {p.name for p in shared.iterdir() if p.is_file()} - {"SOURCES.md", "__init__.py"} == set(SHARED_FILES)


@pytest.mark.parametrize("name", sorted(SHARED_FILES))
def test_every_shared_file_loads_with_its_counts(shared, name):
    fmt, atoms, frames, bonds = SHARED_FILES[name]
    molecule = read_molecule(shared / name)
    assert (molecule.format, molecule.n_atoms, molecule.n_frames, molecule.n_bonds) == \
        (fmt, atoms, frames, bonds)
    assert molecule.warnings == []
    assert_well_formed(molecule)


def assert_well_formed(molecule: Molecule):
    n = molecule.n_atoms
    assert molecule.frames.dtype == np.float32 and molecule.frames.shape[1:] == (n, 3)
    assert molecule.numbers.dtype == np.int16 and (molecule.numbers > 0).all()
    assert (molecule.numbers <= elements.DUMMY).all()  # every number indexes the element tables
    assert molecule.elements.shape == (n,) and molecule.elements.dtype.kind == "U"
    assert molecule.bonds.dtype == np.int32 and molecule.bond_orders.dtype == np.int8
    assert molecule.bond_orders.shape == (molecule.n_bonds,)
    if molecule.n_bonds:
        assert (molecule.bonds[:, 0] < molecule.bonds[:, 1]).all()
        assert molecule.bonds.max() < n
        assert len(np.unique(molecule.bonds, axis=0)) == molecule.n_bonds


def test_bundled_molecules_are_there_and_sourced(bundled):
    sources = (bundled / "SOURCES.md").read_text()
    for name in BUNDLED_FILES:
        assert f"| {name} |" in sources
        assert read_molecule(bundled / name).n_atoms == SHARED_FILES[name][1]


def test_perceived_caffeine_bonds_are_the_sdf_bond_block(bundled):
    from_xyz = read_molecule(bundled / "caffeine.xyz")
    from_sdf = read_molecule(bundled / "caffeine.sdf")
    assert from_xyz.bond_source == "perceived" and from_sdf.bond_source == "file"
    assert from_xyz.elements.tolist() == from_sdf.elements.tolist()
    assert from_xyz.bonds.tolist() == from_sdf.bonds.tolist()


def test_sdf_bond_orders(bundled):
    caffeine = read_molecule(bundled / "caffeine.sdf")
    assert np.bincount(caffeine.bond_orders).tolist() == [0, 21, 4]  # 2 C=O, C=C, C=N
    assert caffeine.charges.tolist() == [0] * 24


def test_mmcif_and_pdb_of_one_entry_agree(shared):
    cif, pdb = read_molecule(shared / "1crn.cif"), read_molecule(shared / "1crn.pdb")
    np.testing.assert_array_equal(cif.frames, pdb.frames)
    assert cif.bonds.tolist() == pdb.bonds.tolist()
    assert cif.atom_names.tolist() == pdb.atom_names.tolist()
    assert cif.residue_names[:2].tolist() == ["THR", "THR"] and cif.chains[0] == "A"


def test_biomolecule_fields(bundled):
    hb = read_molecule(bundled / "4hhb.pdb")
    assert set(hb.chains.tolist()) == {"A", "B", "C", "D"}
    assert hb.hetero.sum() == 395 and (hb.residue_names == "HOH").sum() == 221
    assert hb.hetero[hb.residue_names == "HEM"].all()
    assert hb.element_counts()["Fe"] == 4
    assert hb.bond_source == "file+perceived"


def test_small_molecule_cif_matches_its_extended_xyz(shared):
    for stem in ("nacl_rocksalt_3x3x3", "mg_hcp_4x4x3"):
        cif, xyz = read_molecule(shared / f"{stem}.cif"), read_molecule(shared / f"{stem}.extxyz")
        assert cif.elements.tolist() == xyz.elements.tolist()
        np.testing.assert_allclose(cif.frames, xyz.frames, atol=1e-4)
        np.testing.assert_allclose(cif.cell, xyz.cell, atol=1e-6)


def test_extended_xyz_lattice(bundled):
    nacl = read_molecule(bundled / "nacl_rocksalt_3x3x3.extxyz")
    np.testing.assert_allclose(nacl.cell, np.eye(3) * 16.92)


def test_extended_xyz_properties_pick_the_columns(tmp_path):
    path = tmp_path / "h2o.extxyz"
    path.write_text('3\nProperties=id:I:1:pos:R:3:species:S:1:force:R:3 energy=-1.0\n'
                    '7 0.0 0.0 0.0 O 0.1 0.1 0.1\n8 0.96 0.0 0.0 H 0 0 0\n9 -0.24 0.93 0.0 H 0 0 0\n')
    water = read_molecule(path)
    assert water.elements.tolist() == ["O", "H", "H"] and water.n_bonds == 2
    assert water.format == "extxyz" and water.frames[0, 1, 0] == pytest.approx(0.96)


def test_xyz_frames_with_other_atoms_keep_the_first_frame_and_warn(tmp_path):
    path = tmp_path / "two.xyz"
    path.write_text("2\nA\nH 0 0 0\nH 0.74 0 0\n2\nB\nH 0 0 0\nF 0.9 0 0\n")
    molecule = read_molecule(path)
    assert molecule.n_frames == 1 and len(molecule.warnings) == 1
    assert "different atoms" in molecule.warnings[0]


def test_frame_policy_first(shared):
    assert read_molecule(shared / "water_trajectory.xyz.gz", frame_policy="first").n_frames == 1
    assert read_molecule(shared / "2juy_nmr_ensemble.pdb.gz", frame_policy="first").n_frames == 1


def test_nmr_models_are_frames_that_move(shared):
    ensemble = read_molecule(shared / "2juy_nmr_ensemble.pdb.gz")
    assert ensemble.frames.shape == (24, 392, 3)
    assert np.abs(ensemble.frames[1] - ensemble.frames[0]).max() > 0.5


PDB_FEATURES = """\
ATOM      1  N   SER A  52      10.000  10.000  10.000  1.00 10.00           N
ATOM      2  CA ASER A  52      11.450  10.000  10.000  0.60 10.00           C
ATOM      3  CA BSER A  52      11.450  10.600  10.000  0.40 10.00           C
ATOM      4  C   SER A  52      12.000  11.400  10.000  1.00 10.00           C
ATOM      5  N   GLY A  52A     13.300  11.600  10.000  1.00 10.00           N
ATOM      6  CA  GLY A  52A     13.900  12.900  10.000  1.00 10.00
HETATM    7 FE   HEM A 100      20.000  20.000  20.000  1.00 10.00
HETATM    8  NA  HEM A 100      23.000  20.000  20.000  1.00 10.00           N
HETATM    9  O   HOH A 201      30.000  30.000  30.000  1.00 10.00           O
CONECT    7    8
CONECT    8    7
END
"""


def test_pdb_altlocs_insertion_codes_hetatm_conect_and_missing_elements(tmp_path):
    path = tmp_path / "features.pdb"
    path.write_text(PDB_FEATURES)
    molecule = read_molecule(path)
    # One conformer of CA (the first), both residues 52 and 52A, inferred Fe and C.
    assert molecule.n_atoms == 8
    assert molecule.elements.tolist() == ["N", "C", "C", "N", "C", "Fe", "N", "O"]
    assert molecule.residue_numbers.tolist() == [52] * 5 + [100, 100, 201]
    assert molecule.hetero.tolist() == [False] * 5 + [True] * 3
    assert molecule.frames[0, 1].tolist() == pytest.approx([11.45, 10.0, 10.0])
    # The 3 A Fe-N bond only CONECT gives; the backbone from distances.
    assert molecule.bonds.tolist() == [[0, 1], [1, 2], [2, 3], [3, 4], [5, 6]]


def test_models_holding_other_atoms_keep_the_first_and_warn(tmp_path):
    atom = "ATOM  {:5d}  {:<3} GLY A   1      {:6.3f}   0.000   0.000  1.00  0.00           {}\n"
    text = ("MODEL        1\n" + atom.format(1, "N", 0.0, "N") + atom.format(2, "CA", 1.45, "C") +
            "ENDMDL\nMODEL        2\n" + atom.format(1, "N", 0.0, "N") + "ENDMDL\nEND\n")
    path = tmp_path / "models.pdb"
    path.write_text(text)
    molecule = read_molecule(path)
    assert molecule.n_frames == 1 and molecule.n_atoms == 2 and molecule.n_bonds == 1
    assert "models hold different atoms" in molecule.warnings[0]


def v3000(molecule: Molecule) -> str:
    """The molecule written as a V3000 molfile, a line continued with '-' on the way."""
    atoms = [f"M  V30 {k + 1} {e} {x:.4f} {y:.4f} {z:.4f} 0" + (" CHG=-1" if k == 0 else "")
             for k, (e, (x, y, z)) in enumerate(zip(molecule.elements, molecule.frames[0]))]
    bonds = [f"M  V30 {k + 1} {o} {i + 1} {j + 1}"
             for k, ((i, j), o) in enumerate(zip(molecule.bonds, molecule.bond_orders))]
    atoms[1] = atoms[1][:12] + "-\nM  V30 " + atoms[1][12:]
    return "\n".join([molecule.name, "  test", "", "  0  0  0     0  0            999 V3000",
                      "M  V30 BEGIN CTAB", f"M  V30 COUNTS {molecule.n_atoms} {molecule.n_bonds} 0 0 0",
                      "M  V30 BEGIN ATOM", *atoms, "M  V30 END ATOM", "M  V30 BEGIN BOND", *bonds,
                      "M  V30 END BOND", "M  V30 END CTAB", "M  END", "$$$$", ""])


def test_v3000_reads_like_v2000(bundled, tmp_path):
    v2000 = read_molecule(bundled / "caffeine.sdf")
    path = tmp_path / "caffeine_v3000.mol"
    path.write_text(v3000(v2000))
    molecule = read_molecule(path)
    assert molecule.elements.tolist() == v2000.elements.tolist()
    np.testing.assert_allclose(molecule.frames, v2000.frames, atol=1e-4)
    assert molecule.bonds.tolist() == v2000.bonds.tolist()
    assert molecule.bond_orders.tolist() == v2000.bond_orders.tolist()
    assert molecule.charges[:2].tolist() == [-1, 0]


def test_v2000_charges_from_m_chg_and_from_the_atom_block(tmp_path):
    text = ("ammonium acetate\n\n\n  3  0  0  0  0  0            999 V2000\n"
            "    0.0000    0.0000    0.0000 N   0  3  0  0  0  0\n"
            "    5.0000    0.0000    0.0000 O   0  0  0  0  0  0\n"
            "   10.0000    0.0000    0.0000 Na  0  0  0  0  0  0\n"
            "M  CHG  2   2  -1   3   1\nM  END\n")
    path = tmp_path / "ions.mol"
    path.write_text(text)
    molecule = read_molecule(path)
    assert molecule.charges.tolist() == [0, -1, 1]  # M  CHG replaces the atom block's charges
    path.write_text(text.replace("M  CHG  2   2  -1   3   1\n", ""))
    assert read_molecule(path).charges.tolist() == [1, 0, 0]  # code 3 is +1


def test_several_sdf_records_show_the_first_and_count_them(bundled, tmp_path):
    path = tmp_path / "two.sdf"
    path.write_text((bundled / "caffeine.sdf").read_text() + (bundled / "anthracene.sdf").read_text())
    molecule = read_molecule(path)
    assert (molecule.n_atoms, molecule.n_bonds, molecule.records) == (24, 25, 2)
    assert molecule.warnings == ["2 records in the file; showing the first"]


def test_sdf_without_bonds_gets_perceived_bonds(bundled, tmp_path):
    lines = (bundled / "caffeine.sdf").read_text().splitlines()
    lines[3] = " 24  0" + lines[3][6:]
    del lines[4 + 24:4 + 24 + 25]
    path = tmp_path / "nobonds.sdf"
    path.write_text("\n".join(lines) + "\n")
    molecule = read_molecule(path)
    assert molecule.bond_source == "perceived" and molecule.n_bonds == 25


@pytest.mark.parametrize("name", ["caffeine.xyz", "caffeine.sdf", "1crn.pdb"])
def test_gzip_is_read_transparently_with_or_without_the_suffix(bundled, tmp_path, name):
    data = gzip.compress((bundled / name).read_bytes())
    (tmp_path / (name + ".gz")).write_bytes(data)
    (tmp_path / name).write_bytes(data)  # gzip data under the plain name
    expected = read_molecule(bundled / name)
    for path in (tmp_path / (name + ".gz"), tmp_path / name):
        molecule = read_molecule(path)
        assert (molecule.n_atoms, molecule.n_bonds, molecule.format) == \
            (expected.n_atoms, expected.n_bonds, expected.format)
    assert read_molecule(tmp_path / (name + ".gz")).name == name.rsplit(".", 1)[0]


@pytest.mark.parametrize("name, kind", [("caffeine.xyz", "xyz"), ("caffeine.sdf", "sdf"),
                                        ("1crn.pdb", "pdb"), ("1crn.cif", "cif")])
def test_content_decides_when_the_extension_says_nothing(shared, tmp_path, name, kind):
    text = (shared / name).read_text()  # plain-text files only (the .gz ones are tested above)
    assert sniff(text) == kind
    path = tmp_path / "molecule.dat"
    path.write_text(text)
    assert read_molecule(path).n_atoms == SHARED_FILES[name][1]


def test_crlf_line_ends(bundled, tmp_path):
    path = tmp_path / "caffeine.sdf"
    path.write_bytes((bundled / "caffeine.sdf").read_bytes().replace(b"\n", b"\r\n"))
    assert read_molecule(path).n_bonds == 25


def test_bounds_and_element_counts(bundled):
    water = read_molecule(bundled / "water.xyz")
    low, high = water.bounds()
    np.testing.assert_allclose(low, [-0.779012, -0.026505, -0.34219], atol=1e-6)
    np.testing.assert_allclose(high, [0.631087, 0.029981, 0.474853], atol=1e-6)
    assert list(read_molecule(bundled / "caffeine.xyz").element_counts().items()) == \
        [("C", 8), ("H", 10), ("N", 4), ("O", 2)]
