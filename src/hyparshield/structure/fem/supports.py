"""Supports of the half model and the column spring (METHOD §4.4, §5).

* Symmetry: nodes on the longitudinal spine (λ1 = 0) are fixed in y.
* Vertex hinge: the soffit vertex is fixed in y and z and free in x — or, with
  a :class:`ColumnSpring`, held in x by a linear spring kv = 3 E Ic / h³ (the
  column as a cantilever of height h; Ic is half the section's second moment of
  area because the model is half the panel).
* Base support, four named models (:data:`BASE_MODELS`):

  - ``"plate"`` (the design default): a hinge whose bearing spans the section,
    as the hinge plate of a real base hinge does. Every through-thickness line
    of the base face is held straight by a stiff beam chain
    (:class:`~.adapter.HingeLines`, :data:`PLATE_STIFFNESS` × E) and turns
    about its mid-thickness point, which is fixed in x, y, z; each line turns
    on its own, so the plate adds no stiffness along the base. The section at
    the base stays plane and is free to rotate about its centre line: the
    kinematics of a shell's hinge, and of the closed form's. The reaction
    spreads over the thickness, so the model has a mesh limit: going from 4 to
    16 layers changes the peak Mv by less than 0.5 % (benchmarks/RESULTS.md).
    Any layer count (the pivot need not be a brick node).
  - ``"hinge"``: the mid-thickness node line of the base edge alone is fixed in
    x, y, z — a line support on a 3-D solid. The section is free to rotate
    about its centre line, but the whole base reaction passes through one
    node line, whose local give has no mesh limit: the peak Mv near the base
    creeps up as the layers refine (+2 % from 2 to 16 layers) and sits 6–7 %
    above the shell's and the plate's. Needs an even number of layers (the
    mid-thickness must be a node line). The design default of version 0.4.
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

from hyparshield._validate import check_range
from hyparshield.errors import InputError
from hyparshield.structure.fem.adapter import HingeLines
from hyparshield.structure.fem.mesh import BrickMesh

#: the base support models and what each one is
BASE_MODELS: dict[str, str] = {
    "plate": "hinge plate: each through-thickness line of the base held straight, turning about its "
             "mid-thickness point (design default)",
    "hinge": "mid-thickness line fixed: a line hinge on the section's centre line",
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
#: modulus of the "plate" base's beam chains relative to the panel's (Mv changes by < 0.1 % from 1e2 to 1e4,
#: benchmarks/RESULTS.md); their square section's side is the thickness at the base
PLATE_STIFFNESS = 1000.0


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
    base: np.ndarray  # node indices of the base support (empty for "plate": its pivots carry the base)
    vertex: int  # node index of the vertex hinge
    spring_k: float  # N/m of the x spring at the vertex (0: none)
    hinge_lines: HingeLines | None = None  # the "plate" base's lines and pivots


def check_base(base: str, layers: int | None = None) -> None:
    """Raise ``ValueError`` for an unknown base model, or "hinge" with an odd brick layer count (``layers``;
    None for a model without layers, the shell)."""
    if base not in BASES:
        raise InputError(f"base = {base!r}: allowed values are {', '.join(BASES)}")
    if base == "hinge" and layers is not None and layers % 2:
        raise InputError(f"base = 'hinge' needs an even number of brick layers (the hinge is the mid-thickness "
                         f"node line); layers = {layers}")


def check_vertex(vertex: str) -> None:
    """Raise ``ValueError`` for an unknown vertex support model."""
    if vertex not in VERTICES:
        raise InputError(f"vertex = {vertex!r}: allowed values are {', '.join(VERTICES)}")


def base_support_nodes(mesh: BrickMesh, base: str) -> np.ndarray:
    """Node indices fixed by the base model ``base`` (see :data:`BASE_MODELS`)."""
    check_base(base, mesh.layers)
    if base == "all":
        return mesh.base_nodes()
    if base == "plate":
        return np.zeros(0, int)
    k = mesh.layers if base == "pin" else mesh.layers // 2
    return mesh.node(np.arange(mesh.ni), 0, k)


def head_bricks(mesh: BrickMesh, bounds: tuple[float, float, float]) -> np.ndarray:
    """Bool (E,): the bricks over the column head's footprint (λ1 edge, s2 low, s2 high), all layers."""
    e1, lo, hi = bounds
    c1, c2 = mesh.stack_centres()
    stack = (c1 < e1)[:, None] & ((c2 > lo) & (c2 < hi))[None, :]
    return np.repeat(stack.ravel(), mesh.layers)  # bricks are ordered (i, j, k), k fastest


def plate_lines(mesh: BrickMesh, E: float) -> HingeLines:
    """The "plate" base's :class:`~.adapter.HingeLines`: one per base-face line, pivot at mid-thickness.

    ``E`` (Pa) the panel's modulus (the chains get :data:`PLATE_STIFFNESS` × E);
    the pivots are fixed in x, y, z, and the spine's line (λ1 = 0) also keeps
    the symmetry plane's uy, rx, rz at every chain node.
    """
    i, k = np.meshgrid(np.arange(mesh.ni), np.arange(mesh.nk), indexing="ij")
    lines = mesh.node(i, 0, k)  # (ni, nk)
    ends = mesh.nodes[lines[:, [0, -1]]]  # P25 is linear in λ3: the mid-thickness point is the mean of the ends
    pivots = ends.mean(axis=1)
    size = float(np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1).max())
    pivot_fix = np.zeros((mesh.ni, 6), bool)
    pivot_fix[:, :3] = True
    chain_fix = np.zeros((mesh.ni, 6), bool)
    chain_fix[0, [1, 3, 5]] = True
    return HingeLines(lines, pivots, pivot_fix, chain_fix, PLATE_STIFFNESS * float(E), size)


def supports(mesh: BrickMesh, base: str = "all", spring_k: float = 0.0, E: float | None = None) -> Supports:
    """Fixities for the base model ``base`` (:data:`BASES`) and an optional vertex spring kv (N/m, 0 for none).

    ``E`` (Pa): the panel's modulus, needed by the "plate" base (its beam chains).
    """
    check_range("spring_k", spring_k, lo=0.0, unit="N/m")
    b = base_support_nodes(mesh, base)
    fix = np.zeros((len(mesh.nodes), 3), bool)
    fix[mesh.spine_nodes(), 1] = True
    v = mesh.vertex_node()
    fix[v, 1:] = True
    fix[b] = True
    lines = None
    if base == "plate":
        if E is None:
            raise InputError("base = 'plate' needs the panel's modulus E (Pa) for its hinge plate")
        lines = plate_lines(mesh, E)
        fix[lines.lines.ravel()] = False  # the tied nodes follow their chains (which keep the symmetry)
    return Supports(fix, b, v, float(spring_k), lines)

