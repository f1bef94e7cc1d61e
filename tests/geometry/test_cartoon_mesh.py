"""The cartoon mesh (molstyle/geometry): segments as the file says, breaks at gaps,
a closed outward surface, right-handed helices and arrows pointing N to C."""
import numpy as np
import pytest

from molstyle.geometry.cartoon import ARROW, CartoonShape, build_cartoon
from molstyle.geometry.trace import build_trace, spline
from molstyle.molecule import read_molecule
from molstyle.molecule.residues import HELIX, STRAND
from molstyle.molecule.secondary import file_ranges
from tests.cartoon_scenes import alpha_helix, chain, straight
from tests.conftest import BUNDLED_MOLECULES


def everything(molecule):
    return np.ones(molecule.residues.n_residues, bool)


def test_crambin_cartoon_has_the_files_helices_and_strands():
    import gemmi
    structure = gemmi.read_structure(str(BUNDLED_MOLECULES / "1crn.pdb"))
    helices, strands = file_ranges(structure)
    assert (len(helices), len(strands)) == (2, 2)   # HELIX 7-19, 23-30; SHEET 1-4, 32-35
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    mesh = build_cartoon(crambin.residues, crambin.positions(0), everything(crambin))
    assert (mesh.helices, mesh.strands) == (len(helices), len(strands))
    assert mesh.segments == 1 and crambin.residues.secondary_source == "file"


def test_the_mmcif_gives_the_same_secondary_structure_as_the_pdb():
    pdb = read_molecule(BUNDLED_MOLECULES / "1crn.pdb").residues
    cif = read_molecule(BUNDLED_MOLECULES / "1crn.cif").residues
    assert np.array_equal(pdb.secondary, cif.secondary) and cif.secondary_source == "file"


def test_a_file_without_records_gets_computed_secondary_structure(tmp_path):
    text = (BUNDLED_MOLECULES / "1crn.pdb").read_text().splitlines()
    path = tmp_path / "bare.pdb"
    path.write_text("\n".join(l for l in text if not l.startswith(("HELIX", "SHEET"))) + "\n")
    residues = read_molecule(path).residues
    assert residues.secondary_source == "computed"
    # P-SEA finds crambin's two helices from the Cα trace alone, and a strand
    assert residues.segments(HELIX) == 2 and residues.segments(STRAND) >= 1
    helix = np.flatnonzero(residues.secondary == HELIX)
    assert set(range(8, 17)) <= set(residues.number[helix].tolist())


def test_a_gap_breaks_the_chain_instead_of_bridging_it():
    ca, numbers = straight(10, skip=(5, 6, 7))
    molecule = chain(ca, numbers)
    mesh = build_cartoon(molecule.residues, molecule.positions(0), everything(molecule))
    assert mesh.segments == 2
    before = molecule.residues.number[mesh.residue] < 5
    # no triangle joins a vertex before the gap to one after it
    sides = before[mesh.triangles]
    assert (sides.all(axis=1) | ~sides.any(axis=1)).all()
    # and no vertex lies in the gap's middle
    x = mesh.positions[:, 0]
    gap_middle = (5 - 1 + 1.5) * 3.8
    assert not (np.abs(x - gap_middle) < 3.0).any()


def test_the_surface_is_closed_and_faces_outward():
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    mesh = build_cartoon(crambin.residues, crambin.positions(0), everything(crambin))
    tri = mesh.positions[mesh.triangles].astype(float)
    face = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    big = np.linalg.norm(face, axis=1) > 1e-6
    along = np.einsum("ij,ij->i", face, mesh.normals[mesh.triangles].sum(axis=1))
    assert (along[big] > 0).mean() > 0.999
    # closed: every edge is shared by exactly two triangles (caps close the ends)
    edges = np.sort(np.concatenate([mesh.triangles[:, [0, 1]], mesh.triangles[:, [1, 2]],
                                    mesh.triangles[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    rim = counts != 2   # the caps have their own rim vertices: their edges pair with nothing
    assert rim.sum() <= 2 * 2 * 16 * mesh.segments


def _dihedrals(points):
    b0, b1, b2 = points[1:-2] - points[:-3], points[2:-1] - points[1:-2], points[3:] - points[2:-1]
    n0, n1 = np.cross(b0, b1), np.cross(b1, b2)
    return np.degrees(np.arctan2(np.einsum("ij,ij->i", np.cross(n0, n1), b1 / np.linalg.norm(b1, axis=1)[:, None]),
                                 np.einsum("ij,ij->i", n0, n1)))


def test_helix_keeps_its_right_handed_twist():
    molecule = chain(alpha_helix(14), secondary=[HELIX] * 14)
    path = spline(build_trace(molecule.residues, molecule.positions(0), everything(molecule)), 8)
    # Cα dihedrals of an α-helix are about +50 degrees; the spline's turn the same way
    assert (_dihedrals(path.position[::8]) > 20).all()
    # and a left-handed helix stays left-handed
    mirrored = chain(alpha_helix(14) * [1, -1, 1], secondary=[HELIX] * 14)
    path = spline(build_trace(mirrored.residues, mirrored.positions(0), everything(mirrored)), 8)
    assert (_dihedrals(path.position[::8]) < -20).all()


def _widths(mesh, ring):
    """Each ring's largest extent (its width) in sample order, over the side vertices."""
    sides = mesh.positions[: len(mesh.positions) - 2 * mesh.segments * (ring + 1)]
    rings = sides.reshape(-1, ring, 3)
    centre = rings.mean(axis=1, keepdims=True)
    return 2 * np.linalg.norm(rings - centre, axis=2).max(axis=1)


def test_strand_arrow_widens_then_points_to_the_c_terminus():
    ss = [0, 0] + [STRAND] * 6 + [0, 0]
    ca, _ = straight(10)
    ca[:, 1] = 0.4 * (-1) ** np.arange(10)   # a pleat
    molecule = chain(ca, secondary=ss)
    shape = CartoonShape(tube_radius=0.3, strand_width=2.0)
    mesh = build_cartoon(molecule.residues, molecule.positions(0), everything(molecule), shape,
                         samples=8, ring=16)
    widths = _widths(mesh, 16)
    # samples 8 per residue: residue k at sample 8k; the strand's last residue is 7
    assert widths[8 * 4] == pytest.approx(2.0, abs=0.05)                 # the strand's body
    assert widths[8 * 6] == pytest.approx(ARROW * 2.0, abs=0.05)         # the arrow's base
    head = widths[8 * 6: 8 * 7 + 1]
    assert (np.diff(head) < 0).all()                                     # narrowing toward C
    assert widths[8 * 7] == pytest.approx(0.6, abs=0.05)                 # the tip: the tube


def test_ribbon_and_tube_sizes_follow_the_shape():
    molecule = chain(alpha_helix(12), secondary=[HELIX] * 12)
    for width in (1.5, 3.0):
        mesh = build_cartoon(molecule.residues, molecule.positions(0), everything(molecule),
                             CartoonShape(helix_width=width), samples=4, ring=16)
        assert np.median(_widths(mesh, 16)) == pytest.approx(width, rel=0.02)
    coil = chain(straight(8)[0])
    for radius in (0.3, 0.8):
        mesh = build_cartoon(coil.residues, coil.positions(0), everything(coil),
                             CartoonShape(tube_radius=radius), samples=4, ring=16)
        assert np.median(_widths(mesh, 16)) == pytest.approx(2 * radius, rel=0.02)


def nucleotides(spacing, n=6):
    """A strand of n nucleotides along x: P, C4' and C1' each, `spacing` apart."""
    from molstyle.molecule.residues import build_residues
    names = np.tile(["P", "C4'", "C1'"], n)
    symbols = np.tile(["P", "C", "C"], n)
    base = np.repeat(np.arange(n) * spacing, 3)
    positions = np.column_stack([base, np.tile([0.0, 1.5, 3.0], n), np.zeros(3 * n)])
    return build_residues(np.full(3 * n, "B"), np.repeat(np.arange(1, n + 1), 3), np.full(3 * n, ""),
                          np.full(3 * n, "DA"), names, symbols, positions), positions


def test_nucleic_acids_run_through_their_phosphates():
    from molstyle.molecule.residues import NUCLEIC
    residues, positions = nucleotides(6.5)
    assert (residues.kind == NUCLEIC).all()
    assert np.array_equal(residues.trace, np.arange(6) * 3)         # the P atoms
    mesh = build_cartoon(residues, positions, np.ones(6, bool), samples=4, ring=8)
    assert mesh.segments == 1 and (mesh.helices, mesh.strands) == (0, 0)
    far, positions = nucleotides(9.0)                                 # too far for a backbone step
    assert build_cartoon(far, positions, np.ones(6, bool)).segments == 0


@pytest.mark.parametrize("angles", [(0, 0, 0), (30, 45, 0), (90, 0, 20), (10, 70, 33)])
def test_residue_reach_frames_the_mesh_as_drawn(angles):
    """Spheres of each residue's reach around the trace atoms span the mesh itself
    within an ångström on every side, seen from any side (for framing the cartoon)."""
    from molstyle.geometry.cartoon import residue_reach
    from molstyle.providers.camera import rotation_matrix
    crambin = read_molecule(BUNDLED_MOLECULES / "1crn.pdb")
    residues, shape = crambin.residues, CartoonShape()
    mesh = build_cartoon(residues, crambin.positions(0), everything(crambin), shape)
    reach = residue_reach(residues, shape)[:, None]
    turn = rotation_matrix(*angles)[:3, :3]
    vertices, trace = mesh.positions @ turn.T, crambin.positions(0)[residues.trace] @ turn.T
    assert np.abs((trace + reach).max(axis=0) - vertices.max(axis=0)).max() < 1.0
    assert np.abs(vertices.min(axis=0) - (trace - reach).min(axis=0)).max() < 1.0
    assert reach.max() == pytest.approx(ARROW * shape.strand_width / 2)


@pytest.mark.parametrize("name", ["1crn.pdb", "4hhb.pdb", "9bhh.cif.gz"])
def test_ribbons_turn_smoothly_without_pinched_necks(name):
    # where two neighbouring residues' face normals are near opposite (a helix's kink or
    # end: 4HHB has 12 such places, 9BHH dozens) the blend between them spun the ribbon
    # up to 176 degrees within one sample step, a twisted neck that reads as a break
    molecule = read_molecule(BUNDLED_MOLECULES / name)
    residues = molecule.residues
    trace = build_trace(residues, molecule.positions(0), residues.trace >= 0)
    path = spline(trace, 6)
    flat = np.isin(residues.secondary[trace.residue[path.point]], [HELIX, STRAND]) & \
        np.isin(residues.secondary[trace.residue[path.point + 1]], [HELIX, STRAND])
    step = np.ones(len(path.position) - 1, bool)
    step[path.ends[:-1] - 1] = False                         # not across a chain's break
    step &= flat[1:] & flat[:-1]                             # on ribbons and arrows
    turn = np.einsum("ij,ij->i", path.normal[1:], path.normal[:-1])[step]
    assert np.degrees(np.arccos(np.clip(turn.min(), -1, 1))) < 45
