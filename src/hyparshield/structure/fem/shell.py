"""An independent shell model of the half panel, to check the brick model's reactions and moments.

The paper checked its brick moments against a Mindlin–Reissner shell model; this
is that check. The mid-surface of the half panel (y ≥ 0) is meshed on the same
(λ1, s2) node lines as the brick model (:func:`~.mesh.mesh_lines`), one shell
element per brick stack, so the shell elements' centres are the brick stacks'
centres and Mu, Mv compare element by element.

Element: **ASDShellQ4** (OpenSeesPy 3.7.1), because

* the hypar's quads are warped (each quadrant is a twisted bilinear patch, so
  the four corners of a quad are in general not coplanar): ASDShellQ4 projects them on
  their mean plane with a warpage correction (rigid offsets of the nodes),
  while ShellMITC4 and ShellDKGQ take the quad as flat. Measured on the
  proof-of-concept panel (base "hinge", vertex "head", column), Vertex-Z at 8
  cells: ASDShellQ4 1001.4 kN, ShellMITC4 1011.2, ShellDKGQ 1008.3, the
  10-layer brick model 1001.0 (and 998.8, 1006.5, 1003.9 at 16 cells, the
  bricks 998.7 at 12): the flat elements converge from further off;
* it is a Mindlin–Reissner element (MITC4 transverse shear, no shear locking)
  like the paper's check model; with t ≈ 0.105 m on 4 m spans (L/t ≈ 40)
  shear deformation is small but the element keeps it, where the Kirchhoff
  ShellDKGQ drops it;
* its membrane part (AGQI enhanced strains, on by default, with a drilling
  DOF) is accurate on coarse meshes, and a hypar carries much of its load in
  membrane action;
* it takes the section axis e1 as an argument (``-local``), so its moments
  come out in the brick model's (û, v̂) frame without a rotation.

Section: one ElasticMembranePlateSection per element, thickness the element's
true thickness ts (the soffit→shield vector at the stack centre projected on
the mid-surface normal, as :func:`~.moments.moment_field` defines it).

Supports (names as the brick model's, :data:`~.supports.BASE_MODELS`):
symmetry at y = 0 (uy = rx = rz = 0 on the spine); base "hinge" (mid-surface
base line fixed in translations: a hinge on the centre line) and "plate" (the
same: a shell's section stays straight, which is what the brick model's hinge
plate adds to its line hinge), "all" (also the
rotations: a clamp), "pin" (the hinge on the soffit base line, joined to the
mid-surface by rigid links: an eccentric hinge); vertex "point" (a hinge node
at the soffit vertex, fixed in uy, uz, rx, rz, rigid-linked to the mid-surface
vertex, with the column as a spring in x) and "head" (the same, plus
:data:`~.supports.HEAD_STIFFNESS` × E in the elements over the column head's
footprint). Loads: each cell force at the mid-surface node of the cell centre
plus the moment r × F of its offset from the shield node, so the statics equal
the brick model's; self-weight lumped from each element (area × ts × ρs g)
and scaled to exactly Vp ρs g / 2 on the half model.

Moment signs: Mu = ∫ σuu w dw, Mv = ∫ σvv w dw per unit width with w toward the
shield (positive: shield in tension), as in :mod:`.moments`. Each element is
numbered counter-clockwise about n̂ (toward the shield) and given e1 = û, so
its section axes are (û, v̂ = n̂ × û, n̂) and Mu = m11, Mv = m22 (the ASDShellQ4
conventions are measured, not assumed: see :mod:`.shell_adapter`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from hyparshield._validate import check_int, check_range
from hyparshield.cells import CellForces
from hyparshield.config import G
from hyparshield.errors import InputError, InputTypeError
from hyparshield.geometry import Panel, panel_points
from hyparshield.reactions import ForceSet
from hyparshield.structure.fem.mesh import MONITOR_POINTS, BrickMesh, build_mesh, footprint_bounds, mesh_lines
from hyparshield.structure.fem.moments import MomentField, averaged_field, stack_frames
from hyparshield.structure.fem.result import ResultProperties, model_label, result_dict, result_lines
from hyparshield.structure.fem.run import check_material, check_model_inputs, head_size_of
from hyparshield.structure.fem.shell_adapter import ELEMENT, SHELL_NUMBERERS, SHELL_SYSTEMS, ShellModel, solve_shell
from hyparshield.structure.fem.supports import HEAD_STIFFNESS, ColumnSpring, check_base
from hyparshield.structure.fem.zones import SupportZones, check_resolution, zone_mask

# ----------------------------------------------------------------------------
# inputs
# ----------------------------------------------------------------------------


def check_shell_inputs(panel: Panel, loads: CellForces | None, material: Any, cells: int, base: str,
                       vertex: str, column: ColumnSpring | None, head_size: float | None, self_weight: bool,
                       rho_g: float | None, zones: SupportZones | None, system: str = "UmfPack",
                       numberer: str = "RCM") -> int:
    """Validate everything :func:`run_shell` takes; returns ``cells`` as an int. Raises ValueError/TypeError."""
    check_base(base)
    if system not in SHELL_SYSTEMS:
        raise InputError(f"system = {system!r}: allowed values are {', '.join(SHELL_SYSTEMS)}")
    if numberer not in SHELL_NUMBERERS:
        raise InputError(f"numberer = {numberer!r}: allowed values are {', '.join(SHELL_NUMBERERS)}")
    if not isinstance(self_weight, (bool, np.bool_)):
        raise InputTypeError(f"self_weight must be True or False, got {self_weight!r}")
    return check_model_inputs(panel, loads, material, cells, vertex, column, rho_g, zones, head_size, "shell")


# ----------------------------------------------------------------------------
# geometry of the mid-surface
# ----------------------------------------------------------------------------


@dataclass(frozen=True)
class ShellGeometry:
    """Mid-surface grid of the half panel and the local frame of each element (m).

    Node (i, j) (λ1 line i, s2 line j) has index j·ni + i; element (i, j) has
    index i·(nj − 1) + j, so per-element arrays reshape to (ni − 1, nj − 1) like
    the brick model's stack grid.
    """

    l1: np.ndarray  # (ni,) λ1 node lines
    s2: np.ndarray  # (nj,) s2 node lines
    mid: np.ndarray  # (ni, nj, 3) mid-surface nodes (λ3 = ½)
    shield: np.ndarray  # (ni, nj, 3) shield points on the same lines (λ3 = 0)
    soffit: np.ndarray  # (ni, nj, 3) soffit points (λ3 = 1)
    u: np.ndarray  # (ni − 1, nj − 1, 3) û along λ1
    v: np.ndarray  # v̂ = n̂ × û, up the panel
    n: np.ndarray  # n̂, the mid-surface normal toward the shield
    thickness: np.ndarray  # (ni − 1, nj − 1) true thickness ts along n̂ (m)
    quads: np.ndarray  # (E, 4) node indices, counter-clockwise about n̂

    @property
    def ni(self) -> int:
        """Node lines along λ1."""
        return len(self.l1)

    @property
    def nj(self) -> int:
        """Node lines along the length."""
        return len(self.s2)

    @property
    def nodes(self) -> np.ndarray:
        """(ni·nj, 3) mid-surface nodes in index order (m)."""
        return self.mid.transpose(1, 0, 2).reshape(-1, 3)

    def node(self, i: Any, j: Any) -> np.ndarray:
        """Node index of grid point (i, j); broadcasts."""
        return np.asarray(j, int) * self.ni + np.asarray(i, int)


def shell_geometry(panel: Panel, cells: int, head: float | None = None, x0: Any = (0.0, 0.0, 0.0)) -> ShellGeometry:
    """Mid-surface nodes (P25 at λ3 = ½) on the brick model's node lines, and the element frames.

    ``head`` (m): a column head whose footprint edges become node lines (as in
    :func:`~.mesh.build_mesh`); ``x0`` (m) the origin offset.
    """
    l1, s2 = mesh_lines(panel, cells, head)
    S1, S2 = np.meshgrid(l1, s2, indexing="ij")  # (ni, nj)
    mid, shield, soffit = (panel_points(panel, S1, S2, lam3, x0) for lam3 in (0.5, 0.0, 1.0))
    u, v, n, ts, sign = stack_frames(mid, shield, soffit)
    ni, nj = len(l1), len(s2)
    i, j = (a.ravel() for a in np.meshgrid(np.arange(ni - 1), np.arange(nj - 1), indexing="ij"))
    a, b, c, e = j * ni + i, j * ni + i + 1, (j + 1) * ni + i + 1, (j + 1) * ni + i
    # (a, b, c, e) circles du × dv; reverse it where that points to the soffit, so that e3 = n̂
    quads = np.where((sign.ravel() > 0)[:, None], np.stack([a, b, c, e], 1), np.stack([a, e, c, b], 1))
    return ShellGeometry(l1, s2, mid, shield, soffit, u, v, n, ts, quads)


def element_areas_and_weights(nodes: np.ndarray, quads: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Area (E,) m² of each bilinear quad and ∫ Ni dA (E, 4) m² of its shape functions (2 × 2 Gauss)."""
    p = nodes[quads]  # (E, 4, 3)
    g = 0.5 / np.sqrt(3.0)
    area = np.zeros(len(quads))
    share = np.zeros((len(quads), 4))
    for xi in (0.5 - g, 0.5 + g):
        for eta in (0.5 - g, 0.5 + g):
            N = np.array([(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta])
            dxi = (1 - eta) * (p[:, 1] - p[:, 0]) + eta * (p[:, 2] - p[:, 3])
            deta = (1 - xi) * (p[:, 3] - p[:, 0]) + xi * (p[:, 2] - p[:, 1])
            dA = 0.25 * np.linalg.norm(np.cross(dxi, deta), axis=1)  # Gauss weight ¼ on the unit square
            area += dA
            share += dA[:, None] * N[None, :]
    return area, share


# ----------------------------------------------------------------------------
# the model
# ----------------------------------------------------------------------------


@dataclass(frozen=True)
class _Built:
    model: ShellModel
    geo: ShellGeometry
    base_nodes: np.ndarray  # mid-surface nodes whose reactions make up the base support
    vertex_node: int  # mid-surface vertex node (its reaction is the vertex support's)
    spring_k: float
    volume_raw: float
    gamma_c: float


def _supports(geo: ShellGeometry, panel: Panel, base: str, x0: Any
              ) -> tuple[np.ndarray, list[np.ndarray], list[tuple[int, int]], int]:
    """(fixity (M, 6), extra node coordinates, links, vertex hinge index) with M = grid nodes + extra nodes."""
    ni, nj = geo.ni, geo.nj
    n_grid = ni * nj
    extra = [np.asarray(panel.vertex_hinge(x0), float)]
    hinge = n_grid  # the vertex hinge node on the soffit
    links = [(hinge, int(geo.node(0, int(np.argmin(np.abs(geo.s2 - 1.0))))))]  # to the mid-surface vertex
    base_mid = geo.node(np.arange(ni), 0)
    if base == "pin":
        for i in range(ni):
            extra.append(geo.soffit[i, 0])
            links.append((n_grid + len(extra) - 1, int(base_mid[i])))
    fix = np.zeros((n_grid + len(extra), 6), bool)
    fix[geo.node(0, np.arange(nj)), 1] = fix[geo.node(0, np.arange(nj)), 3] = True
    fix[geo.node(0, np.arange(nj)), 5] = True  # symmetry at y = 0: uy = rx = rz = 0
    if base == "pin":
        pins = np.arange(n_grid + 1, n_grid + 1 + ni)
        fix[pins, :3] = True
        fix[pins[0], [3, 5]] = True  # the spine's pin keeps the symmetry
    else:
        fix[base_mid, : (6 if base == "all" else 3)] = True
    fix[hinge, [1, 2, 3, 5]] = True  # the vertex hinge: free in x (spring) and in ry
    for _, constrained in links:  # a constrained node takes its retained node's fixities
        fix[constrained] = False
    return fix, extra, links, hinge


def _cell_loads(geo: ShellGeometry, mesh: BrickMesh, loads: CellForces | None) -> np.ndarray:
    """(ni·nj, 6) forces and moments: each cell force at its centre's mid-surface node plus r × F."""
    f = np.zeros((geo.ni * geo.nj, 6))
    if loads is None:
        return f
    g = loads.grid
    half = g.side == 1
    m = 2 * mesh.cells
    i = mesh.line_i((2 * g.i1[half] + 1) / m)
    j = mesh.line_j(g.quadrant[half] + (2 * g.i2[half] + 1) / m)
    F = loads.force[half]
    r = geo.shield[i, j] - geo.mid[i, j]  # from the mid-surface node to the brick model's shield node
    nodes = geo.node(i, j)
    np.add.at(f[:, :3], nodes, F)
    np.add.at(f[:, 3:], nodes, np.cross(r, F))
    return f


def build_shell(panel: Panel, loads: CellForces | None, E: float, nu: float, cells: int, base: str, vertex: str,
                column: ColumnSpring | None, head: float | None, self_weight: bool, unit_weight: float,
                mesh: BrickMesh) -> _Built:
    """The :class:`ShellModel` of the half panel (inputs already checked; ``mesh`` the equivalent brick mesh)."""
    x0 = mesh.x0
    geo = shell_geometry(panel, cells, head, x0)
    fix, extra, links, hinge = _supports(geo, panel, base, x0)
    nodes = np.concatenate([geo.nodes, np.asarray(extra, float)])
    n_grid = geo.ni * geo.nj
    loads6 = np.zeros((len(nodes), 6))
    loads6[:n_grid] = _cell_loads(geo, mesh, loads)
    ts = geo.thickness.ravel()
    area, share = element_areas_and_weights(geo.nodes, geo.quads)
    volume_raw = 2.0 * float((area * ts).sum())
    gamma = panel.volume / volume_raw
    if self_weight:
        w = np.zeros(n_grid)
        np.add.at(w, geo.quads.ravel(), (gamma * unit_weight * ts[:, None] * share).ravel())
        loads6[:n_grid, 2] -= w
    modulus = np.full(len(geo.quads), float(E))
    if vertex == "head" and head is not None:
        e1, lo, hi = footprint_bounds(panel, head)
        c1, c2 = 0.5 * (geo.l1[1:] + geo.l1[:-1]), 0.5 * (geo.s2[1:] + geo.s2[:-1])
        stack = (c1 < e1)[:, None] & ((c2 > lo) & (c2 < hi))[None, :]
        modulus = np.where(stack.ravel(), HEAD_STIFFNESS * E, E)
    k = column.stiffness(panel.h) if column is not None else 0.0
    springs = ((hinge, 0, k),) if k > 0.0 else ()
    model = ShellModel(nodes, geo.quads, ts, modulus, float(nu), geo.u.reshape(-1, 3), fix, loads6,
                       tuple(links), springs)
    return _Built(model, geo, geo.node(np.arange(geo.ni), 0), links[0][1], k, volume_raw, gamma)


def shell_moments(geo: ShellGeometry, section: np.ndarray, excluded: np.ndarray, width: float = 1.0) -> MomentField:
    """Mu, Mv (N·m/m) per element from the section forces (E, 4, 8), averaged as :func:`~.moments.moment_field`.

    Elements are numbered counter-clockwise about n̂ with e1 = û, so Mu = m11 and
    Mv = m22 (the mean of the 4 Gauss points); ``excluded`` (ni − 1, nj − 1)
    are left out of the strip averages and the peaks.
    """
    shape = (geo.ni - 1, geo.nj - 1)
    mean = section.mean(axis=1)
    mu, mv = mean[:, 3].reshape(shape), mean[:, 4].reshape(shape)
    return averaged_field(mu, mv, geo.mid, geo.l1, geo.s2, geo.thickness, np.asarray(excluded, bool), width)


def square_plate(a: float, h: float, n: int, q: float, E: float, nu: float) -> tuple[ShellModel, int, np.ndarray]:
    """A flat simply supported square plate (side ``a``, thickness ``h`` m, n × n elements) under uniform ``q`` (Pa).

    The textbook check of the element and section used by :func:`run_shell`
    (Timoshenko & Woinowsky-Krieger, Table 8). The plate lies in z = 0 with
    the load along −z; the edges are "hard" simply supported: w = 0 and the
    rotation about the edge normal fixed (θx on x = const, θy on y = const),
    which is the Kirchhoff condition w = ∂w/∂s = 0 along the edge, free to
    rotate about the edge itself; the in-plane DOFs are fixed (a flat plate
    has no membrane action). Returns (model, centre node, the 4 elements
    around the centre); ``n`` must be even.
    """
    n = check_int("n", n, lo=2, hi=200)
    if n % 2:
        raise InputError(f"n = {n}: the plate needs an even number of elements per side (a node at the centre)")
    for name, value in (("a", a), ("h", h), ("E", E)):
        check_range(name, float(value), lo=0.0, lo_inclusive=False)
    x = np.linspace(0.0, float(a), n + 1)
    X, Y = np.meshgrid(x, x, indexing="xy")  # node (i, j) = (x_i, y_j) has index j (n + 1) + i
    nodes = np.stack([X.ravel(), Y.ravel(), np.zeros(X.size)], axis=1)
    i, j = (v.ravel() for v in np.meshgrid(np.arange(n), np.arange(n), indexing="ij"))
    node = lambda ii, jj: jj * (n + 1) + ii  # noqa: E731
    quads = np.stack([node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)], axis=1)  # e3 = +z
    fix = np.zeros((len(nodes), 6), bool)
    fix[:, [0, 1, 5]] = True
    on_x = np.isclose(nodes[:, 0], 0.0) | np.isclose(nodes[:, 0], a)
    on_y = np.isclose(nodes[:, 1], 0.0) | np.isclose(nodes[:, 1], a)
    fix[on_x | on_y, 2] = True
    fix[on_x, 3] = True  # θx = ∂w/∂y = 0 along x = const
    fix[on_y, 4] = True
    loads = np.zeros((len(nodes), 6))
    _, share = element_areas_and_weights(nodes, quads)
    np.add.at(loads[:, 2], quads.ravel(), -float(q) * share.ravel())
    k = len(quads)
    model = ShellModel(nodes, quads, np.full(k, float(h)), np.full(k, float(E)), float(nu),
                       np.tile([1.0, 0.0, 0.0], (k, 1)), fix, loads)
    m = n // 2
    centre_elements = np.array([(m - 1) * n + m - 1, (m - 1) * n + m, m * n + m - 1, m * n + m])
    return model, int(node(m, m)), centre_elements


# ----------------------------------------------------------------------------
# result
# ----------------------------------------------------------------------------


@dataclass(frozen=True)
class ShellResult(ResultProperties):
    """Reactions, displacements, moments and column demands of the shell model (SI units).

    Reactions are those of the full panel (twice the half model): forces the
    supports exert on the panel, N, vertical positive up: ``forces`` holds
    Base-X, Base-Z, Vertex-Z and Half-Y (the y force of the cell loads on one
    half); ``vertex_x`` is the column spring's force (0 without a column). ``moments`` holds Mu, Mv (N·m/m) on
    the brick model's stack grid; ``nodes`` (N, 3) m are the half model's
    mid-surface nodes and ``displacement`` (N, 6) their displacements and
    rotations (m, rad); ``monitor`` the P1…P5 displacement vectors (m) at
    λ3 = ½; ``mesh`` the equivalent brick mesh (same stack grid, 2 layers), for
    :func:`~.plots.plot_moments` and the zone masks.
    """

    cells: int
    base: str
    vertex: str
    head_size: float | None
    zones: SupportZones | None
    column: ColumnSpring | None
    spring_k: float
    self_weight: bool
    forces: ForceSet  # Base-X, Base-Z, Vertex-Z, Half-Y of the full panel, N
    vertex_x: float  # N, the column spring's force on the full panel
    applied: tuple[float, float, float]  # total applied force on the full panel (cells + weight), N
    volume_raw: float  # m³, 2 Σ area × ts before the correction
    volume: float  # m³, Vp
    gamma_c: float
    monitor: dict[str, tuple[float, float, float]]
    runtime_s: float
    build_s: float
    solve_s: float
    moments: MomentField
    mc: float
    nodes: np.ndarray
    displacement: np.ndarray
    mesh: BrickMesh
    loads_model: str | None = None
    system: str = "UmfPack/RCM"
    model: str = "shell"
    element: str = ELEMENT

    def to_dict(self) -> dict[str, Any]:
        """The scalar fields in SI units (N, m, m³, N·m/m, s)."""
        return {"model": self.model, "element": self.element, "cells": self.cells, **result_dict(self),
                "n_nodes": len(self.nodes), "n_elements": int(self.moments.mu.size)}

    def table(self) -> str:
        """A readable table (kN, mm, kN·m/m)."""
        return "\n".join(result_lines(self, f"FEM model: {model_label(self)} ({self.element}); "
                                             f"{self.moments.mu.size:,} elements (half model), "
                                             f"{self.runtime_s:.2f} s"))

    def __str__(self) -> str:
        return self.table()


# ----------------------------------------------------------------------------
# run
# ----------------------------------------------------------------------------


def run_shell(panel: Panel, loads: CellForces | None, material: Any, cells: int = 6, base: str = "hinge",
              vertex: str = "point", column: ColumnSpring | None = None, head_size: float | None = None,
              self_weight: bool = True, rho_g: float | None = None, zones: SupportZones | None = None, *,
              system: str = "UmfPack", numberer: str = "RCM") -> ShellResult:
    """Half-panel ASDShellQ4 model under cell forces and self-weight; returns the full-panel results.

    ``panel``: the geometry (m); ``loads``: a :class:`CellForces` with ``cells``
    per side per quadrant made for this panel (None: self-weight only);
    ``material``: E (Pa), nu, rho (kg/m³); ``base``: "hinge" (mid-surface line,
    default) or "plate" (the same in a shell), "all" (clamped) or "pin" (soffit line through rigid links);
    ``vertex``: "point" or "head" (a column head of side ``head_size`` m,
    default the column's width or 0.5 m, HEAD_STIFFNESS × E over its
    footprint); ``column``: the vertex spring in x; ``rho_g``: unit weight
    ρs g (N/m³), default material.rho × config.G; ``zones``: the support zones (m)
    left out of the design moments (None: the elements touching the vertex);
    ``system``, ``numberer``: OpenSees' solver and DOF numberer.
    Raises ``ValueError``/``TypeError`` on bad input before OpenSees starts and
    :class:`~.adapter.AnalysisError` if it fails.
    """
    t0 = time.perf_counter()
    cells = check_shell_inputs(panel, loads, material, cells, base, vertex, column, head_size, self_weight, rho_g,
                               zones, system, numberer)
    E, nu, rho = check_material(material)
    unit_weight = rho * G if rho_g is None else float(rho_g)
    x0 = loads.x0 if loads is not None else (0.0, 0.0, 0.0)
    head = head_size_of(head_size, column) if vertex == "head" else None
    mesh = build_mesh(panel, cells, 2, x0, head=head)  # the brick model's stack grid: zones, monitor lines
    if zones is not None:
        check_resolution(mesh, zones)
    built = build_shell(panel, loads, E, nu, cells, base, vertex, column, head, bool(self_weight), unit_weight,
                        mesh)
    sol = solve_shell(built.model, system=system, numberer=numberer)
    geo_n = mesh.ni * mesh.nj
    R = sol.reaction
    base_x, base_z = 2.0 * float(R[built.base_nodes, 0].sum()), 2.0 * float(R[built.base_nodes, 2].sum())
    vertex_z = 2.0 * float(R[built.vertex_node, 2])
    vertex_x = 2.0 * float(sol.spring_force[0]) if built.model.springs else 0.0
    half_y = float(loads.half_total(1)[1]) if loads is not None else 0.0
    f = built.model.loads
    applied = (2.0 * float(f[:, 0].sum()), 0.0, 2.0 * float(f[:, 2].sum()))
    geo = built.geo
    moments = shell_moments(geo, sol.section, zone_mask(mesh, zones))
    m = 2 * cells
    monitor = {name: tuple(float(v) for v in sol.displacement[
        int(geo.node(mesh.line_i(round(l1 * m) / m), mesh.line_j(1.0 + round(l2 * m) / m))), :3])
        for name, (l1, l2) in MONITOR_POINTS.items()}
    height = (column.height or panel.h) if column is not None else panel.h
    return ShellResult(
        cells=cells, base=base, vertex=vertex, head_size=head, zones=zones, column=column, spring_k=built.spring_k,
        self_weight=bool(self_weight), forces=ForceSet(base_x, base_z, vertex_z, half_y), vertex_x=vertex_x,
        applied=applied, volume_raw=built.volume_raw, volume=built.gamma_c * built.volume_raw,
        gamma_c=built.gamma_c, monitor=monitor, runtime_s=time.perf_counter() - t0, build_s=sol.build_s,
        solve_s=sol.solve_s, moments=moments, mc=vertex_x * height,
        nodes=built.model.nodes[:geo_n], displacement=sol.displacement[:geo_n], mesh=mesh,
        loads_model=loads.model if loads is not None else None, system=f"{system}/{numberer}",
    )
