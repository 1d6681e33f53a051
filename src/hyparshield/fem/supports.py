"""Supports of the half model and the column spring (METHOD §4.4, §5).

* Symmetry: nodes on the longitudinal spine (λ1 = 0) are fixed in y.
* Vertex hinge: the soffit vertex is fixed in y and z and free in x — or, with
  a :class:`ColumnSpring`, held in x by a linear spring kv = 3 E Ic / h³ (the
  column as a cantilever of height h; Ic is half the section's second moment of
  area because the model is half the panel).
* Base support, three named models (:data:`BASE_MODELS`):

  - ``"hinge"`` (the design default): the mid-thickness node line of the base
    edge is fixed in x, y, z, so the section is free to rotate about its own
    centre line and no support line lies off the mid-surface. It needs an even
    number of brick layers (the mid-thickness must be a node line). The
    structure is a hinge along the base by design (METHOD §1–2) and a hinge
    bearing is detailed on the section's centre line, so this is the model the
    design uses.
  - ``"pin"``: only the soffit base line is fixed: the closed form's hinge line
    (P32 measures db from it) but an eccentric line support, which bends the
    base rows by about N·t/2.
  - ``"all"``: every base-edge node through the thickness is fixed (the paper's
    words): a clamped edge, a different structure from the closed form's.

* Vertex support, two named models (:data:`VERTEX_MODELS`):

  - ``"point"``: the soffit vertex node alone (the paper's). A point support on
    a 3-D solid has no finite displacement limit: the node sinks further, and
    the column shear grows, as the mesh refines.
  - ``"head"``: the column head of side a (the column size): the bricks over
    its a × a footprint on the soffit (through the thickness; the footprint's
    edges are node lines, :func:`~.mesh.mesh_lines`) are given
    :data:`HEAD_STIFFNESS` times the panel's modulus, and the support (y, z and
    the column spring in x) acts at the soffit vertex at the footprint's
    centre. The stiff block spreads the reaction over the footprint as a rigid
    head plate would, and, carried at one point, it is free to rotate: a hinge
    of the column head's real size.
Pure numpy: the adapter turns the fixity table into OpenSees ``fix`` commands.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import check_range
from .mesh import BrickMesh

#: the base support models and what each one is
BASE_MODELS: dict[str, str] = {
    "hinge": "mid-thickness line fixed: a hinge on the section's centre line (design default)",
    "pin": "soffit base line fixed: the closed form's hinge line, an eccentric line support",
    "all": "every base-edge node fixed: a clamped edge (the paper's words)",
}
BASES = tuple(BASE_MODELS)
#: the vertex support models
VERTEX_MODELS: dict[str, str] = {
    "head": "column head: a stiff block over the head's footprint, carried at the soffit vertex (design default)",
    "point": "the soffit vertex node alone (the paper's point support)",
}
VERTICES = tuple(VERTEX_MODELS)
#: modulus of the column-head block relative to the panel's: stiff enough to act as a rigid plate (the
#: vertex displacement changes by < 0.1 % from 1e3 to 1e4, benchmarks/RESULTS.md), soft enough to keep the
#: banded Cholesky solve well conditioned
HEAD_STIFFNESS = 1000.0


@dataclass(frozen=True)
class ColumnSpring:
    """The column under the vertex as a linear spring in x (half model).

    ``E`` (Pa) the column concrete's modulus, ``width`` and ``depth`` (m) of the
    rectangular section (depth along x, the bending direction), ``height`` (m)
    the cantilever length; ``None`` takes the panel's vertex height h.
    """

    E: float
    width: float = 0.5
    depth: float = 0.5
    height: float | None = None

    def __post_init__(self) -> None:
        check_range("column.E", self.E, lo=0.0, lo_inclusive=False, unit="Pa")
        check_range("column.width", self.width, lo=0.0, lo_inclusive=False, hi=10.0, unit="m")
        check_range("column.depth", self.depth, lo=0.0, lo_inclusive=False, hi=10.0, unit="m")
        if self.height is not None:
            check_range("column.height", self.height, lo=0.0, lo_inclusive=False, unit="m")

    @classmethod
    def default(cls, E: float, size: float = 0.5) -> ColumnSpring:
        """A square column of side ``size`` (m, default 500 mm, METHOD §5) with modulus E (Pa)."""
        return cls(E=float(E), width=float(size), depth=float(size))

    @property
    def second_moment(self) -> float:
        """Second moment of area of the full section, width·depth³/12 (m⁴)."""
        return self.width * self.depth**3 / 12.0

    @property
    def second_moment_half(self) -> float:
        """Ic of the half model: half the section's second moment (m⁴)."""
        return 0.5 * self.second_moment

    def stiffness(self, h: float) -> float:
        """kv = 3 E Ic / H³ (N/m) of the half model, H = ``height`` or else ``h`` (m)."""
        H = self.height if self.height is not None else h
        check_range("column height", H, lo=0.0, lo_inclusive=False, unit="m")
        return 3.0 * self.E * self.second_moment_half / H**3

    def to_dict(self) -> dict[str, float | None]:
        """Fields in SI units."""
        return {"E": self.E, "width": self.width, "depth": self.depth, "height": self.height}


@dataclass(frozen=True)
class Supports:
    """Fixity table of the half model and the node sets that report reactions."""

    fixity: np.ndarray  # (N, 3) bool: fixed in x, y, z
    base: np.ndarray  # node indices of the base support
    vertex: int  # node index of the vertex hinge
    spring_k: float  # N/m of the x spring at the vertex (0: none)


def check_base(base: str, layers: int | None = None) -> None:
    """Raise ``ValueError`` for an unknown base model, or "hinge" with an odd brick layer count (``layers``;
    None for a model without layers, the shell)."""
    if base not in BASES:
        raise ValueError(f"base = {base!r}: allowed values are {', '.join(BASES)}")
    if base == "hinge" and layers is not None and layers % 2:
        raise ValueError(f"base = 'hinge' needs an even number of brick layers (the hinge is the mid-thickness "
                         f"node line); layers = {layers}")


def check_vertex(vertex: str) -> None:
    """Raise ``ValueError`` for an unknown vertex support model."""
    if vertex not in VERTICES:
        raise ValueError(f"vertex = {vertex!r}: allowed values are {', '.join(VERTICES)}")


def base_support_nodes(mesh: BrickMesh, base: str) -> np.ndarray:
    """Node indices fixed by the base model ``base`` (see :data:`BASE_MODELS`)."""
    check_base(base, mesh.layers)
    if base == "all":
        return mesh.base_nodes()
    k = mesh.layers if base == "pin" else mesh.layers // 2
    return mesh.node(np.arange(mesh.ni), 0, k)


def head_bricks(mesh: BrickMesh, bounds: tuple[float, float, float]) -> np.ndarray:
    """Bool (E,): the bricks over the column head's footprint (λ1 edge, s2 low, s2 high), all layers."""
    e1, lo, hi = bounds
    c1, c2 = mesh.stack_centres()
    stack = (c1 < e1)[:, None] & ((c2 > lo) & (c2 < hi))[None, :]
    return np.repeat(stack.ravel(), mesh.layers)  # bricks are ordered (i, j, k), k fastest


def supports(mesh: BrickMesh, base: str = "all", spring_k: float = 0.0) -> Supports:
    """Fixities for the base model ``base`` (:data:`BASES`) and an optional vertex spring kv (N/m, 0 for none)."""
    check_range("spring_k", spring_k, lo=0.0, unit="N/m")
    b = base_support_nodes(mesh, base)
    fix = np.zeros((len(mesh.nodes), 3), bool)
    fix[mesh.spine_nodes(), 1] = True
    v = mesh.vertex_node()
    fix[v, 1:] = True
    fix[b] = True
    return Supports(fix, b, v, float(spring_k))

