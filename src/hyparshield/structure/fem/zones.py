"""Support zones: the regions next to the supports whose moments are support artefacts, not demands.

A support idealised as a line or a patch on a 3-D brick model concentrates its
reaction, and the stresses next to it grow as the mesh refines (METHOD §4.4,
§5: the paper ignores the elements next to the vertex). The design moment is
therefore the largest 1 m-averaged moment *outside* two zones whose sizes are
stated in metres, so that they are the same physical regions at every mesh:

* the **base zone**: a band of width ``base`` along the base support line,
  measured along the mid-surface from the base edge;
* the **vertex zone**: a square of side ``vertex`` centred on the vertex hinge,
  measured across (|y| ≤ side/2) and along the mid-surface from the transverse
  spine (±side/2).

A brick stack is in a zone when its centre is. The stacks that touch the
vertex node are always excluded (a point support's own elements).
Pure numpy: no OpenSees here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hyparshield._validate import check_range
from hyparshield.errors import InputError
from hyparshield.structure.fem.mesh import BrickMesh


@dataclass(frozen=True)
class SupportZones:
    """Sizes (m) of the excluded zones: ``base`` the band along the base edge, ``vertex`` the square's side."""

    base: float
    vertex: float

    def __post_init__(self) -> None:
        check_range("base support zone", self.base, lo=0.0, hi=10.0, unit="m")
        check_range("vertex support zone", self.vertex, lo=0.0, hi=10.0, unit="m")

    def to_dict(self) -> dict[str, float]:
        """Sizes in m."""
        return {"base": self.base, "vertex": self.vertex}


def stack_distances(mesh: BrickMesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(y, distance from the base edge, signed distance from the transverse spine) of every stack centre (m).

    Each (ni − 1, nj − 1); distances are arc lengths along the mid-surface lines of
    constant λ1 through the stack centres.
    """
    G = mesh.grid(mesh.nodes)  # (ni, nj, nk, 3)
    mid = 0.5 * (G[:, :, 0] + G[:, :, -1])
    col = 0.5 * (mid[1:] + mid[:-1])  # (ni − 1, nj, 3): lines along v at the stack-column centres
    seg = np.linalg.norm(np.diff(col, axis=1), axis=-1)
    cum = np.concatenate([np.zeros((len(col), 1)), np.cumsum(seg, axis=1)], axis=1)  # (ni − 1, nj)
    centre = 0.5 * (cum[:, 1:] + cum[:, :-1])
    spine = cum[:, mesh.vertex_j][:, None]
    y = 0.5 * (col[:, 1:, 1] + col[:, :-1, 1]) - mesh.x0[1]
    return y, centre, centre - spine


def zone_mask(mesh: BrickMesh, zones: SupportZones | None) -> np.ndarray:
    """Bool (ni − 1, nj − 1): stacks inside the base or the vertex zone, or touching the vertex node."""
    flag = mesh.vertex_bricks()
    if zones is None:
        return flag
    y, from_base, from_spine = stack_distances(mesh)
    half = 0.5 * zones.vertex
    return flag | (from_base < zones.base) | ((np.abs(y) < half) & (np.abs(from_spine) < half))


def unresolved_zones(mesh: BrickMesh, zones: SupportZones) -> dict[str, str]:
    """The non-empty zones that hold no stack centre ("base", "vertex"), each with why and the cells it needs.

    A zone that holds no stack excludes nothing, so the design moment would sit
    on the support it is meant to step away from.
    """
    out = {}
    y, from_base, from_spine = stack_distances(mesh)
    first = float(from_base[:, 0].min())
    if zones.base > 0.0 and zones.base <= first:
        need = int(np.floor(mesh.cells * first / zones.base)) + 1
        out["base"] = (f"cells = {mesh.cells}: too coarse for the base support zone of {zones.base:g} m (the "
                       f"first row of bricks is centred {first:.3f} m from the base edge); use cells ≥ {need}")
    half = 0.5 * zones.vertex
    inside = (np.abs(y) < half) & (np.abs(from_spine) < half)
    if zones.vertex > 0.0 and not inside.any():
        nearest = float(np.min(np.maximum(np.abs(y), np.abs(from_spine))))
        need = int(np.floor(mesh.cells * nearest / half)) + 1
        out["vertex"] = (f"cells = {mesh.cells}: too coarse for the vertex support zone of {zones.vertex:g} m "
                         f"(the nearest brick stack is centred {nearest:.3f} m from the vertex); use cells ≥ {need}")
    return out


def check_resolution(mesh: BrickMesh, zones: SupportZones) -> None:
    """Raise ``ValueError`` when a non-empty zone holds no stack centre: the cells are too coarse for it
    (:func:`unresolved_zones`)."""
    bad = unresolved_zones(mesh, zones)
    if bad:
        raise InputError(next(iter(bad.values())))
