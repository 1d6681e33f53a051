"""``run_fem``: the FEM route from CellForces to reactions, moments and demands (METHOD §4.4, §5).

Every input is checked before OpenSees starts; the model is built from the
λ grid (:mod:`.mesh`), supported (:mod:`.supports`), loaded with the cell
forces (:mod:`.loads`) and the 8-sector self-weight (:mod:`.selfweight`),
solved by the adapter (:mod:`.adapter`, the only place OpenSees is called) and
post-processed into a frozen :class:`~.result.FemResult`.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from hyparshield._validate import check_int, check_range
from hyparshield.cells import CellForces
from hyparshield.config import G
from hyparshield.errors import InputError, InputTypeError
from hyparshield.geometry import Panel
from hyparshield.reactions import ForceSet
from hyparshield.structure.fem.adapter import NUMBERERS, SYSTEMS, BrickModel, solve
from hyparshield.structure.fem.loads import check_loads, nodal_cell_loads
from hyparshield.structure.fem.mesh import BrickMesh, build_mesh, footprint_bounds
from hyparshield.structure.fem.moments import moment_field
from hyparshield.structure.fem.result import FemResult
from hyparshield.structure.fem.selfweight import self_weight as sector_self_weight
from hyparshield.structure.fem.supports import (
    HEAD_STIFFNESS,
    ColumnSpring,
    check_base,
    check_vertex,
    head_bricks,
    supports,
)
from hyparshield.structure.fem.zones import SupportZones, check_resolution, zone_mask


def check_material(material: Any) -> tuple[float, float, float]:
    """(E Pa, ν, ρ kg/m³) of ``material`` after checking E > 0, −1 < ν < 0.5, ρ ≥ 0."""
    for attr in ("E", "nu", "rho"):
        if not hasattr(material, attr):
            raise InputTypeError(f"material must have E (Pa), nu and rho (kg/m³); {attr} is missing")
    E, nu, rho = float(material.E), float(material.nu), float(material.rho)
    check_range("material.E", E, lo=0.0, lo_inclusive=False, unit="Pa")
    check_range("material.nu", nu, lo=-1.0, lo_inclusive=False, hi=0.5, hi_inclusive=False)
    check_range("material.rho", rho, lo=0.0, unit="kg/m³")
    return E, nu, rho


def check_inputs(panel: Panel, loads: CellForces | None, material: Any, cells: int, layers: int, base: str,
                 column: ColumnSpring | None, rho_g: float | None, system: str | None = None,
                 numberer: str | None = None, vertex: str = "point", head_size: float | None = None,
                 zones: SupportZones | None = None) -> tuple[int, int]:
    """Validate everything ``run_fem`` takes; returns (cells, layers) as ints. Raises ValueError/TypeError."""
    layers = check_int("layers", layers, lo=1, hi=100)
    check_base(base, layers)
    if system is not None and system not in SYSTEMS:
        raise InputError(f"system = {system!r}: allowed values are {', '.join(SYSTEMS)}")
    if numberer is not None and numberer not in NUMBERERS:
        raise InputError(f"numberer = {numberer!r}: allowed values are {', '.join(NUMBERERS)}")
    cells = check_model_inputs(panel, loads, material, cells, vertex, column, rho_g, zones, head_size, "brick")
    from hyparshield._budget import check_memory
    from hyparshield.structure.fem.settings import fem_memory

    check_memory(f"cells = {cells}, layers = {layers}", fem_memory(cells, layers), "the brick model's stiffness "
                 "matrix and mesh")
    return cells, layers


def check_model_inputs(panel: Panel, loads: CellForces | None, material: Any, cells: int, vertex: str,
                       column: ColumnSpring | None, rho_g: float | None, zones: SupportZones | None,
                       head_size: float | None, model: str) -> int:
    """The checks the brick and the shell ``model`` share: the panel (thick enough to mesh), the vertex model
    and its column head (m), the material, the column, ρs g (N/m³), the zones and the loads. Returns cells."""
    if not isinstance(panel, Panel):
        raise InputTypeError(f"panel must be a hyparshield.geometry.Panel, got {type(panel).__name__}")
    cells = check_int("cells", cells, lo=1, hi=100)
    check_vertex(vertex)
    if zones is not None and not isinstance(zones, SupportZones):
        raise InputTypeError(f"zones must be a SupportZones or None, got {type(zones).__name__}")
    check_material(material)
    if column is not None and not isinstance(column, ColumnSpring):
        raise InputTypeError(f"column must be a ColumnSpring or None, got {type(column).__name__}")
    if rho_g is not None:
        check_range("rho_g", float(rho_g), lo=0.0, unit="N/m³")
    if head_size is not None:
        check_range("head_size", float(head_size), lo=0.0, lo_inclusive=False, unit="m")
    if panel.tpv <= 0.0 or panel.tpe <= 0.0:
        raise InputError(f"panel thickness tpv = {panel.tpv:g} m, tpe = {panel.tpe:g} m: the {model} model "
                         "needs both > 0")
    if vertex == "head":
        footprint_bounds(panel, head_size_of(head_size, column))
    check_loads(loads, panel, cells)
    return cells


def head_size_of(head_size: float | None, column: ColumnSpring | None) -> float:
    """The column head's side (m): given, else the column's width, else 0.5 m (METHOD §5)."""
    if head_size is not None:
        return float(head_size)
    return float(column.width) if column is not None else 0.5


def _monitor(mesh: BrickMesh, disp: np.ndarray) -> dict[str, tuple[float, float, float]]:
    return {name: tuple(float(v) for v in disp[node]) for name, node in mesh.monitor_nodes().items()}


def run_fem(panel: Panel, loads: CellForces | None, material: Any, cells: int = 6, layers: int = 1,
            base: str = "all", column: ColumnSpring | None = None, self_weight: bool = True,
            rho_g: float | None = None, system: str | None = None, numberer: str | None = None,
            load_point: str = "centre", vertex: str = "point", head_size: float | None = None,
            zones: SupportZones | None = None) -> FemResult:
    """Half-panel SSPbrick model under cell forces and self-weight; returns the full-panel results.

    ``panel``: the geometry (m); ``loads``: a :class:`CellForces` with ``cells``
    per side per quadrant made for this panel (None: self-weight only);
    ``material``: :class:`hyparshield.config.Material` (E Pa, nu, rho kg/m³);
    ``layers``: bricks through the thickness (moments need ≥ 2); ``base``: the
    base support model (:data:`~.supports.BASE_MODELS`: "hinge" the mid-thickness
    line, even layers; "pin" the soffit line; "all" the clamped edge, the paper's
    words); ``vertex``: "point" (the soffit vertex node, the paper's) or "head"
    (a column head of side ``head_size`` m, default the column's width or
    0.5 m; :data:`~.supports.VERTEX_MODELS`); ``zones``: the support zones
    (m) left out of the design moments (None: only the stacks touching the
    vertex node); ``column``: a vertex spring in x;
    ``rho_g``: unit weight ρs g (N/m³), default material.rho × g (standard gravity, ``config.G``); ``system``,
    ``numberer``: the OpenSees linear solver and DOF numberer (None: BandSPD/Plain,
    or SparseSYM/Plain for the "plate" base, :func:`~.adapter.default_solver`); ``load_point``:
    "centre" (each cell force at its centre node, the paper's choice) or
    "pressure" (at the cell's centre of pressure, when the loads carry it).
    Raises ``ValueError``/``TypeError`` on bad input
    before OpenSees starts and :class:`~.adapter.AnalysisError` if it fails.
    """
    t0 = time.perf_counter()
    cells, layers = check_inputs(panel, loads, material, cells, layers, base, column, rho_g, system, numberer,
                                 vertex, head_size, zones)
    E, nu, rho = check_material(material)
    unit_weight = rho * G if rho_g is None else float(rho_g)
    x0 = loads.x0 if loads is not None else (0.0, 0.0, 0.0)
    head = head_size_of(head_size, column) if vertex == "head" else None
    mesh = build_mesh(panel, cells, layers, x0, head=head)
    if zones is not None and layers > 1:
        check_resolution(mesh, zones)
    f = nodal_cell_loads(mesh, loads, load_point)
    sw = sector_self_weight(mesh, panel, unit_weight)
    if self_weight:
        f[:, 2] -= sw.nodal_weight
    k = column.stiffness(panel.h) if column is not None else 0.0
    sup = supports(mesh, base, k, E)
    springs = ((sup.vertex, 0, k),) if k > 0.0 else ()
    brick_modulus = None
    if head is not None:
        brick_modulus = np.where(head_bricks(mesh, footprint_bounds(panel, head)), HEAD_STIFFNESS * E, E)
    model = BrickModel(mesh.nodes, mesh.bricks, sup.fixity, f, E, nu, rho, springs, brick_modulus, sup.hinge_lines)
    sol = solve(model, system=system, numberer=numberer)
    R = sol.reaction
    Rb = sol.line_reaction if sol.line_reaction is not None else R[sup.base]
    base_x, base_z = 2.0 * float(Rb[:, 0].sum()), 2.0 * float(Rb[:, 2].sum())
    vertex_z = 2.0 * float(R[sup.vertex, 2])
    vertex_x = 2.0 * float(sol.spring_force[0]) if springs else 0.0
    half_y = float(loads.half_total(1)[1]) if loads is not None else 0.0
    applied = (2.0 * float(f[:, 0].sum()), 0.0, 2.0 * float(f[:, 2].sum()))
    mf = moment_field(mesh, sol.stress, excluded=zone_mask(mesh, zones)) if layers > 1 else None
    height = (column.height or panel.h) if column is not None else panel.h
    return FemResult(
        cells=cells, layers=layers, base=base, vertex=vertex, head_size=head, zones=zones, column=column,
        spring_k=k, self_weight=bool(self_weight),
        forces=ForceSet(base_x, base_z, vertex_z, half_y), vertex_x=vertex_x, applied=applied,
        volume_raw=sw.volume_raw, volume=sw.volume, gamma_c=sw.gamma_c, monitor=_monitor(mesh, sol.displacement),
        runtime_s=time.perf_counter() - t0, build_s=sol.build_s, solve_s=sol.solve_s, moments=mf,
        mc=vertex_x * height, mesh=mesh, displacement=sol.displacement,
        stress=sol.stress, loads_model=loads.model if loads is not None else None, system=sol.system,
    )
