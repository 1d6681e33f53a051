"""Structured brick mesh of the half panel (y ≥ 0) from the λ grid (METHOD §4.4).

The half model holds quadrants 0 (lower, β = 1) and 1 (upper, β = 2) of the
side y ≥ 0. With ``cells`` = n cells per side per quadrant, every cell is
2 × 2 bricks in (λ1, λ2), so the node grid has

* i = 0 … 2n along λ1 (λ1 = i / 2n, from the longitudinal spine),
* j = 0 … 4n along the whole length (s2 = j / 2n ∈ [0, 2]: base edge → transverse
  spine at j = 2n → top edge),
* k = 0 … L through the thickness (λ3 = k / L, shield → soffit),

With a column head of side a (:func:`mesh_lines`), node lines are added at the
edges of its footprint on the soffit (λ1 = a / 2c, and a/2 along the soffit spine
on either side of the vertex), so that the footprint is exactly a set of whole
bricks at every mesh: the node lines are then ``l1`` and ``s2`` (not uniform),
and every cell still has its boundaries and its centre on node lines.

and node coordinates come from the solid map (P25) through
:func:`hyparshield.geometry.panel_points`. Nodes are numbered with k fastest,
then i, then j, which keeps the bandwidth to about 3 (2n + 1)(L + 1).
Pure numpy: no OpenSees here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from hyparshield._validate import check_int
from hyparshield.errors import InputError
from hyparshield.geometry import Panel, panel_points

#: monitor points on the upper panel (β = 2) as (λ1, λ2), all on the shield face (λ3 = 0).
#: Each is a node of every mesh (λ ∈ {0, ½, 1}); P5 is the centre of the upper quadrant.
MONITOR_POINTS: dict[str, tuple[float, float]] = {
    "P1": (0.0, 1.0),  # top edge on the longitudinal spine
    "P2": (1.0, 1.0),  # top outer corner
    "P3": (1.0, 0.5),  # middle of the side edge
    "P4": (0.0, 0.5),  # middle of the longitudinal spine
    "P5": (0.5, 0.5),  # centre of the upper quadrant
}


@dataclass(frozen=True)
class BrickMesh:
    """Nodes (m) and 8-node bricks of the half panel on the structured (i, j, k) grid."""

    cells: int  # n cells per side per quadrant
    layers: int  # L bricks through the thickness
    nodes: np.ndarray  # (N, 3) m
    bricks: np.ndarray  # (E, 8) node indices (0-based), OpenSees/VTK hexahedron order
    x0: tuple[float, float, float]
    l1: np.ndarray  # (ni,) λ1 of the node lines, rising from 0 (spine) to 1 (side edge)
    s2: np.ndarray  # (nj,) s2 of the node lines, rising from 0 (base edge) over 1 (spine) to 2 (top edge)

    @property
    def ni(self) -> int:
        """Nodes along λ1 (2n + 1 without a column head)."""
        return len(self.l1)

    @property
    def nj(self) -> int:
        """Nodes along the length (4n + 1 without a column head)."""
        return len(self.s2)

    @property
    def nk(self) -> int:
        """Nodes through the thickness (L + 1)."""
        return self.layers + 1

    @property
    def shape(self) -> tuple[int, int, int]:
        """Brick counts (ni − 1, nj − 1, L) along (λ1, length, thickness); (2n, 4n, L) without a head."""
        return self.ni - 1, self.nj - 1, self.layers

    def line_i(self, lam1: Any) -> np.ndarray:
        """Index of the λ1 node line at each value of ``lam1`` (which must be node lines)."""
        return _line_index(self.l1, lam1, "λ1")

    def line_j(self, s2: Any) -> np.ndarray:
        """Index of the s2 node line at each value of ``s2`` (which must be node lines)."""
        return _line_index(self.s2, s2, "s2")

    def node(self, i: Any, j: Any, k: Any) -> np.ndarray:
        """Node index (0-based) of grid point (i, j, k); broadcasts."""
        i, j, k = (np.asarray(a, int) for a in (i, j, k))
        return (j * self.ni + i) * self.nk + k

    def grid(self, values: np.ndarray) -> np.ndarray:
        """Reshape a per-node array (N, ...) to (ni, nj, nk, ...) indexed [i, j, k]."""
        v = np.asarray(values)
        return v.reshape(self.nj, self.ni, self.nk, *v.shape[1:]).transpose(1, 0, 2, *range(3, v.ndim + 2))

    def brick_grid(self, values: np.ndarray) -> np.ndarray:
        """Reshape a per-brick array (E, ...) to (2n, 4n, L, ...) indexed [i, j, k]."""
        v = np.asarray(values)
        return v.reshape(*self.shape, *v.shape[1:])

    def lam(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """λ1, s2 ∈ [0, 2] and λ3 of every node, each (N,)."""
        jj, ii, kk = np.meshgrid(np.arange(self.nj), np.arange(self.ni), np.arange(self.nk), indexing="ij")
        return self.l1[ii.ravel()], self.s2[jj.ravel()], kk.ravel() / self.layers

    def spine_nodes(self) -> np.ndarray:
        """Nodes on the longitudinal spine λ1 = 0 (symmetry plane y = 0)."""
        j, k = np.meshgrid(np.arange(self.nj), np.arange(self.nk), indexing="ij")
        return self.node(0, j.ravel(), k.ravel())

    def base_nodes(self, soffit_only: bool = False) -> np.ndarray:
        """Nodes on the base edge (s2 = 0): all through the thickness, or only the soffit line."""
        ks = [self.layers] if soffit_only else list(range(self.nk))
        i, k = np.meshgrid(np.arange(self.ni), ks, indexing="ij")
        return self.node(i.ravel(), 0, k.ravel())

    @property
    def vertex_j(self) -> int:
        """Index of the node line s2 = 1 (the transverse spine)."""
        return int(self.line_j(1.0))

    def vertex_node(self) -> int:
        """The soffit vertex (λ1 = 0, s2 = 1, λ3 = 1): the vertex hinge."""
        return int(self.node(0, self.vertex_j, self.layers))

    def cell_centre_node(self, quadrant: Any, i1: Any, i2: Any) -> np.ndarray:
        """Shield node at the centre of the 2 × 2 brick group of cell (quadrant 0|1, i1, i2)."""
        q = np.asarray(quadrant, int)
        if np.any((q != 0) & (q != 1)):
            raise InputError("the half model holds quadrants 0 and 1 (y ≥ 0) only")
        n = 2 * self.cells
        i = self.line_i((2 * np.asarray(i1) + 1) / n)
        j = self.line_j(q + (2 * np.asarray(i2) + 1) / n)
        return self.node(i, j, 0)

    def monitor_nodes(self) -> dict[str, int]:
        """Node index of each monitor point of :data:`MONITOR_POINTS` (shield face, upper quadrant)."""
        m = 2 * self.cells
        return {name: int(self.node(self.line_i(round(l1 * m) / m), self.line_j(1.0 + round(l2 * m) / m), 0))
                for name, (l1, l2) in MONITOR_POINTS.items()}

    def stack_centres(self) -> tuple[np.ndarray, np.ndarray]:
        """λ1 (ni − 1,) and s2 (nj − 1,) at the centres of the brick stacks."""
        return 0.5 * (self.l1[1:] + self.l1[:-1]), 0.5 * (self.s2[1:] + self.s2[:-1])

    def vertex_bricks(self) -> np.ndarray:
        """Bool (ni − 1, nj − 1) of brick stacks that touch the vertex node (flagged in moment results)."""
        flag = np.zeros(self.shape[:2], bool)
        flag[0, self.vertex_j - 1: self.vertex_j + 1] = True
        return flag


def _line_index(lines: np.ndarray, values: Any, name: str) -> np.ndarray:
    v = np.asarray(values, float)
    idx = np.clip(np.searchsorted(lines, v - 1e-9), 0, len(lines) - 1)
    if np.any(np.abs(lines[idx] - v) > 1e-9):
        raise InputError(f"{name} = {v[np.abs(lines[idx] - v) > 1e-9].ravel()[0]:g} is not a node line of the mesh")
    return idx


#: an edge line of the column-head footprint closer than this fraction of the local line spacing to an
#: existing node line is not added: that line becomes the edge (no sliver bricks)
SNAP = 0.1


def footprint_bounds(panel: Panel, size: float) -> tuple[float, float, float]:
    """(λ1 edge, s2 low, s2 high) of a square column head of side ``size`` (m) centred on the soffit vertex.

    The footprint spans y ∈ [−a/2, a/2] (λ1 ≤ a / 2c, since y = c λ1) and a/2 along the
    soffit spine on either side of the vertex (the soffit spine segments are straight,
    of lengths m1(0) and m2(0)). Raises ``ValueError`` when it does not fit on the panel.
    """
    from hyparshield._validate import check_range

    check_range("column head size", size, lo=0.0, lo_inclusive=False, unit="m")
    m1 = float(np.linalg.norm(panel_points(panel, 0.0, 1.0, 1.0) - panel_points(panel, 0.0, 0.0, 1.0)))
    m2 = float(np.linalg.norm(panel_points(panel, 0.0, 2.0, 1.0) - panel_points(panel, 0.0, 1.0, 1.0)))
    half = 0.5 * size
    if half >= panel.c or half >= m1 or half >= m2:
        raise InputError(f"column head size = {size:g} m does not fit on the panel (half of it must be below "
                         f"c = {panel.c:g} m and the soffit spine segments {m1:.3f} m, {m2:.3f} m)")
    return half / panel.c, 1.0 - half / m1, 1.0 + half / m2


def _insert(lines: np.ndarray, value: float) -> np.ndarray:
    k = int(np.searchsorted(lines, value))
    gap = lines[k] - lines[k - 1]
    if min(value - lines[k - 1], lines[k] - value) <= SNAP * gap:
        return lines
    return np.insert(lines, k, value)


def mesh_lines(panel: Panel, cells: int, head: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Node lines λ1 (ni,) and s2 (nj,) of the half model with ``cells`` per side per quadrant.

    Without a column head they are uniform, 1/2n apart (every cell boundary and
    centre). With ``head`` = a (m), the edges of the head's footprint
    (:func:`footprint_bounds`) are added as node lines unless one lies within
    :data:`SNAP` of the local spacing of an existing line.
    """
    n = check_int("cells", cells, lo=1, hi=100)
    l1 = np.arange(2 * n + 1) / (2 * n)
    s2 = np.arange(4 * n + 1) / (2 * n)
    if head is not None:
        e1, lo, hi = footprint_bounds(panel, head)
        l1 = _insert(l1, e1)
        s2 = _insert(_insert(s2, lo), hi)
    return l1, s2


def build_mesh(panel: Panel, cells: int = 6, layers: int = 1, x0: Any = (0.0, 0.0, 0.0),
               head: float | None = None) -> BrickMesh:
    """Half-panel brick mesh: 2 × 2 bricks per cell in (λ1, λ2), ``layers`` through the thickness.

    Coordinates in m from (P25), offset by x0 (m). ``head`` (m): the side of a
    column head whose footprint edges become node lines (:func:`mesh_lines`).
    Raises ``ValueError`` for cells or layers below 1, or for a panel too thin
    to mesh (zero thickness).
    """
    n = check_int("cells", cells, lo=1, hi=100)
    nl = check_int("layers", layers, lo=1, hi=100)
    if panel.tpv <= 0.0 or panel.tpe <= 0.0:
        raise InputError(f"panel thickness tpv = {panel.tpv:g} m, tpe = {panel.tpe:g} m: the brick model "
                         "needs both > 0")
    s1, s2 = mesh_lines(panel, n, head)
    l3 = np.arange(nl + 1) / nl
    S2, S1, L3 = np.meshgrid(s2, s1, l3, indexing="ij")  # node order: j slowest, then i, then k
    nodes = panel_points(panel, S1, S2, L3, x0).reshape(-1, 3)
    ni, nk = len(s1), nl + 1
    i, j, k = (a.ravel() for a in np.meshgrid(np.arange(ni - 1), np.arange(len(s2) - 1), np.arange(nl),
                                              indexing="ij"))
    idx = lambda a, b, c: (b * ni + a) * nk + c  # noqa: E731
    bricks = np.stack([idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
                       idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)],
                      axis=1)
    mesh = BrickMesh(n, nl, nodes, bricks, tuple(float(v) for v in np.asarray(x0, float)), s1, s2)
    jac = brick_jacobians(mesh)
    if np.any(jac <= 0.0):  # pragma: no cover - the (λ1, s2, λ3) map is right-handed for every valid panel
        raise InputError("the panel gives bricks with a non-positive Jacobian; check the geometry")
    return mesh


def brick_jacobians(mesh: BrickMesh) -> np.ndarray:
    """det of the trilinear map at each brick centre (m³ per unit reference cube), (E,)."""
    p = mesh.nodes[mesh.bricks]  # (E, 8, 3)
    d1 = (p[:, [1, 2, 5, 6]] - p[:, [0, 3, 4, 7]]).mean(axis=1)
    d2 = (p[:, [3, 2, 7, 6]] - p[:, [0, 1, 4, 5]]).mean(axis=1)
    d3 = (p[:, 4:] - p[:, :4]).mean(axis=1)
    return np.einsum("ei,ei->e", np.cross(d1, d2), d3)
