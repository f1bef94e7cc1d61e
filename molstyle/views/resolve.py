"""Views that depend on the atoms: centre on a selection, fit the visible atoms.

Pure numpy over the molecule and the style (which atoms show, their radii); no GL.
A selection is the rules' selection language (molstyle.molecule.selection),
checked against the same schema the stylesheet's rules use.
"""
import json
import math
from dataclasses import replace
from typing import Optional

import jsonschema
import numpy as np

from molstyle.errors import MolstyleError
from molstyle.molecule.model import Molecule
from molstyle.molecule.selection import select
from molstyle.providers import framing
from molstyle.providers.camera import View
from molstyle.geometry.cartoon import build_cartoon, shape_of
from molstyle.render.instances import framed_atoms, style_atoms
from molstyle.style.model import Style
from molstyle.style.rules import selection_schema
from molstyle.molecule.selection import KEYS
from molstyle.style.problems import describe, did_you_mean

FIT_MARGIN = 1.05   # --fit: the outline fills 95 % of the image in its tighter direction


def parse_selection(text: str, option: str = "--center-on"):
    """A selection given as JSON text (`{"residue": ["HEM"]}`), checked."""
    try:
        selection = json.loads(text)
    except json.JSONDecodeError as error:
        raise MolstyleError(f"{option} {text!r}: not JSON ({error.msg} at column {error.colno}); "
                            'a selection looks like {"residue": ["HEM"], "chain": ["A"]}') from None
    check_selection(selection, option)
    return selection


def check_selection(selection, where: str = "selection") -> None:
    schema = {"$defs": {"selection": selection_schema()}, "$ref": "#/$defs/selection"}
    error = jsonschema.exceptions.best_match(jsonschema.Draft202012Validator(schema).iter_errors(selection))
    if error is not None:
        path = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in error.absolute_path)
        if error.validator == "additionalProperties" and isinstance(error.instance, dict):
            key = next(k for k in error.instance if k not in KEYS)
            raise MolstyleError(f"{where}{path}: unknown selection key {json.dumps(key)}"
                                f"{did_you_mean(key, KEYS)}, expected one of {', '.join(KEYS)}")
        raise MolstyleError(f"{where}{path}: {error.message} (found {describe(error.instance)})")


def orientation(molecule: Molecule) -> np.ndarray:
    """The molecule's default turn (the camera applies it to an `oriented` view)."""
    return np.eye(3) if molecule.cell is None else framing.crystal_orientation(molecule.cell)


def whole_rotation(view: View, molecule: Molecule) -> np.ndarray:
    rotation = np.asarray(view.rotation, np.float64)
    return rotation @ orientation(molecule) if view.oriented else rotation


def selected_atoms(molecule: Molecule, style: Style, selection, where: str = "--center-on"):
    """(points, radii) of what draws the visible atoms the selection picks, every frame:
    their spheres, and for cartoon residues the cartoon (its trace atoms with the reach
    there, and the mesh's vertices, as the camera's own framing has), not the side
    chains under it; an error if none."""
    rep, mapping = style.representation, style.mapping
    styling = style_atoms(molecule, rep, mapping.atom, mapping.connector, style.rules)
    picked = styling.visible if selection is None else select(molecule, selection) & styling.visible
    if not picked.any():
        raise MolstyleError(f"{where} {json.dumps(selection)}: selects no visible atom of {molecule.source or molecule.name}")
    radii, drawn = framed_atoms(molecule, styling, rep)
    points, point_radii = framing.fit_points(molecule.frames, drawn & picked, radii)
    vertices = _cartoon_vertices(molecule, styling, rep, picked)
    return np.vstack([points, vertices]), np.r_[point_radii, np.zeros(len(vertices))]


def _cartoon_vertices(molecule: Molecule, styling, rep, picked: np.ndarray) -> np.ndarray:
    """(V, 3) vertices of the picked residues' cartoon in the first frame (at most some 50k):
    ribbons and arrows reach past their trace atoms between them."""
    residues = molecule.residues
    if residues is None:
        return np.zeros((0, 3))
    drawn = styling.cartoon_residues(molecule) & picked[np.maximum(residues.trace, 0)]
    if not drawn.any():
        return np.zeros((0, 3))
    positions = build_cartoon(residues, molecule.positions(0), drawn, shape_of(rep)).positions
    return positions[::max(1, len(positions) // 50_000)].astype(np.float64)


def centred(view: View, molecule: Molecule, style: Style, aspect: float, selection=None,
            fit: bool = False, where: str = "--center-on") -> View:
    """The view turned the same way, centred on the selection's outline (None: every
    visible atom); with `fit`, also framed tightly on it (FIT_MARGIN)."""
    points, radii = selected_atoms(molecule, style, selection, where)
    rotation = whole_rotation(view, molecule)
    ortho = style.camera.orthographic if view.orthographic is None else view.orthographic
    margin = FIT_MARGIN if fit else style.camera.margin
    found = framing.fit(points, radii, rotation, aspect, math.radians(style.camera.fov) / 2.0, margin, ortho)
    return replace(view, rotation=rotation, oriented=False, center=tuple(float(v) for v in found.center),
                   extent=float(found.extent) if fit else None, pan=(0.0, 0.0),
                   margin=None if fit else view.margin)


def fitted(view: View, molecule: Molecule, style: Style, aspect: float,
           selection=None) -> View:
    """Tight framing of the visible atoms (or a selection of them) for the view's rotation;
    a centre the view already names stays."""
    if view.center is not None and selection is None:
        return replace(view, extent=None, margin=FIT_MARGIN, pan=(0.0, 0.0))
    return centred(view, molecule, style, aspect, selection, fit=True)


def center_point(text: Optional[str]) -> Optional[tuple]:
    """`--center X,Y,Z` in ångström."""
    if text is None:
        return None
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        values = ()
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise MolstyleError(f"--center {text!r}: expected three numbers X,Y,Z in ångström, like 1.5,0,-2")
    return values
