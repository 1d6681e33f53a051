"""The frozen result of one FEM run (METHOD §4.4, §5)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from hyparshield.reactions import ForceSet
from hyparshield.structure.fem.mesh import BrickMesh
from hyparshield.structure.fem.moments import MomentField
from hyparshield.structure.fem.supports import ColumnSpring
from hyparshield.structure.fem.zones import SupportZones

_REACTIONS = ("base_x", "base_z", "vertex_z", "vertex_x", "half_y")
_LABELS = {"base_x": "Base-X", "base_z": "Base-Z", "vertex_z": "Vertex-Z", "vertex_x": "Vertex-X (column)",
           "half_y": "Half-Panel-Y"}


class ResultProperties:
    """What the brick and the shell results derive alike from their fields (N, N·m/m).

    ``forces`` holds the four reaction components of the full panel (N), the
    same :class:`~hyparshield.reactions.ForceSet` the closed form and the exact
    integration give; ``vertex_x`` is the column spring's force (N), which has
    no counterpart there.
    """

    forces: ForceSet
    vertex_x: float
    moments: MomentField | None

    @property
    def nc(self) -> float:
        """The column's axial demand Nc (N): the vertex's vertical reaction."""
        return self.forces.vertex_z

    @property
    def vc(self) -> float:
        """The column's shear demand Vc (N): the vertex's horizontal (spring) reaction."""
        return self.vertex_x

    @property
    def vertical_sum(self) -> float:
        """Base-Z + Vertex-Z (N): equals minus the applied vertical load."""
        return self.forces.base_z + self.forces.vertex_z

    @property
    def uplift(self) -> bool:
        """True where the base must be held down (Base-Z < 0)."""
        return self.forces.base_z < 0.0

    @property
    def max_mu(self) -> float:
        """Largest 1 m-averaged |Mu| outside the excluded zones (N·m/m); NaN without a moment field."""
        return self.moments.max_mu if self.moments is not None else float("nan")

    @property
    def max_mv(self) -> float:
        """Largest 1 m-averaged |Mv| outside the excluded zones (N·m/m); NaN without a moment field."""
        return self.moments.max_mv if self.moments is not None else float("nan")

    def reactions(self) -> dict[str, float]:
        """Base-X, Base-Z, Vertex-Z, Half-Y (N), keyed as :class:`hyparshield.reactions.ForceSet`."""
        return self.forces.to_dict()

    def reaction(self, key: str) -> float:
        """One reaction (N) by its key: a :data:`~hyparshield.reactions.COMPONENTS` name or ``vertex_x``."""
        return self.vertex_x if key == "vertex_x" else getattr(self.forces, key)


@dataclass(frozen=True)
class FemResult(ResultProperties):
    """Reactions, displacements, moments and demands of the brick model (SI units).

    Reactions are those of the full panel (twice the half model), forces the
    supports exert on the panel, in N, vertical positive up: ``forces`` holds
    Base-X, Base-Z, Vertex-Z and Half-Y (the y force of the applied cell loads
    on one half); ``vertex_x`` is the column spring's force (0 without a column).
    ``volume_raw`` = 2 Σ ci and ``volume`` = γc · volume_raw = Vp (m³).
    ``monitor`` maps P1…P5 to their displacement vectors (m). With layers > 1,
    ``moments`` holds Mu, Mv (N·m/m) and ``nc``, ``vc``, ``mc`` the column demands
    (N, N, N·m). ``mesh``, ``displacement`` (N, 3) m and ``stress`` (E, 6) Pa are
    the half model's fields, for VTK output and plots.
    """

    cells: int
    layers: int
    base: str
    vertex: str  # vertex support model: "point" or "head"
    head_size: float | None  # m, side of the column head (vertex = "head")
    zones: SupportZones | None  # support zones left out of the design moments
    column: ColumnSpring | None
    spring_k: float  # N/m of the half model's vertex spring (0 without a column)
    self_weight: bool
    forces: ForceSet  # Base-X, Base-Z, Vertex-Z, Half-Y of the full panel, N
    vertex_x: float  # N, the column spring's force on the full panel
    applied: tuple[float, float, float]  # total applied load of the full panel (cells + weight), N
    volume_raw: float
    volume: float
    gamma_c: float
    monitor: dict[str, tuple[float, float, float]]
    runtime_s: float
    build_s: float
    solve_s: float
    moments: MomentField | None
    mc: float
    mesh: BrickMesh
    displacement: np.ndarray
    stress: np.ndarray
    loads_model: str | None = None
    system: str = "BandSPD/Plain"  # OpenSees system/numberer

    def to_dict(self) -> dict[str, Any]:
        """The scalar fields in SI units (N, m, m³, N·m/m, s)."""
        return {"model": "brick", "cells": self.cells, "layers": self.layers, **result_dict(self),
                "n_nodes": len(self.mesh.nodes), "n_bricks": len(self.mesh.bricks)}

    def table(self) -> str:
        """A readable table (kN, mm, kN·m/m)."""
        return "\n".join(result_lines(self, f"FEM model: {model_label(self)}; {len(self.mesh.bricks):,} bricks "
                                             f"(half model), {self.runtime_s:.2f} s"))

    def __str__(self) -> str:
        return self.table()


def result_dict(r: Any) -> dict[str, Any]:
    """The scalar results shared by the brick and the shell models (SI units): supports, reactions, applied
    loads, volumes, monitor displacements, peak moments and column demands."""
    d: dict[str, Any] = {"label": model_label(r), "base": r.base, "vertex": r.vertex, "head_size": r.head_size,
                         "zones": r.zones.to_dict() if r.zones is not None else None,
                         "column": r.column.to_dict() if r.column else None,
                         "spring_k": r.spring_k, "self_weight": r.self_weight,
                         "loads_model": r.loads_model, "system": r.system}
    d.update({k: r.reaction(k) for k in _REACTIONS})
    d.update({"uplift": r.uplift, "applied_x": r.applied[0], "applied_y": r.applied[1], "applied_z": r.applied[2],
              "volume_raw": r.volume_raw, "volume": r.volume, "gamma_c": r.gamma_c})
    for name, u in r.monitor.items():
        d.update({f"{name}_ux": u[0], f"{name}_uy": u[1], f"{name}_uz": u[2], f"{name}_u": float(np.linalg.norm(u))})
    if r.moments is not None:
        d.update(r.moments.peaks())
        d["moment_strip_width"] = r.moments.width
    d.update({"nc": r.nc, "vc": r.vc, "mc": r.mc, "runtime_s": r.runtime_s, "build_s": r.build_s,
              "solve_s": r.solve_s})
    return d


def result_lines(r: Any, title: str) -> list[str]:
    """The readable table (kN, mm, kN·m/m) shared by the brick and the shell models, under ``title``."""
    import textwrap

    lines = [*textwrap.wrap(title, 78, subsequent_indent="  "), f"{'quantity':<26}{'value':>16}"]
    for k in _REACTIONS:
        lines.append(f"{_LABELS[k] + ' (kN)':<26}{r.reaction(k) / 1e3:>16,.2f}")
    lines.append(f"{'uplift (Base-Z < 0)':<26}{'YES' if r.uplift else 'no':>16}")
    lines.append(f"{'volume raw / Vp (m³)':<26}{r.volume_raw:>8.4f} /{r.volume:>7.4f}")
    lines.append(f"{'γc':<26}{r.gamma_c:>16.6f}")
    for name, u in r.monitor.items():
        lines.append(f"{name + ' |u| (mm)':<26}{np.linalg.norm(u) * 1e3:>16.3f}")
    if r.moments is not None:
        lines.append(f"{'max |Mu|, 1 m avg (kN·m/m)':<26}{r.max_mu / 1e3:>16.3f}")
        lines.append(f"{'max |Mv|, 1 m avg (kN·m/m)':<26}{r.max_mv / 1e3:>16.3f}")
    lines.append(f"{'column Nc (kN)':<26}{r.nc / 1e3:>16,.2f}")
    lines.append(f"{'column Vc (kN)':<26}{r.vc / 1e3:>16,.2f}")
    lines.append(f"{'column Mc (kN·m)':<26}{r.mc / 1e3:>16,.2f}")
    return lines


#: every symbol the FEM tables print, defined once
GLOSSARY: dict[str, str] = {
    "γc": "the self-weight's volume correction Vp / (2 Σ ci): the panel's true volume over the sum of the bricks' "
          "sector volumes (METHOD §4.4, P11)",
    "P1–P5": "monitor points on the upper quadrant's shield face at (λ1, λ2): P1 (0, 1) top edge on the spine, "
             "P2 (1, 1) top outer corner, P3 (1, ½) middle of the side edge, P4 (0, ½) middle of the spine, "
             "P5 (½, ½) centre of the quadrant",
    "Mu, Mv": "bending moments per metre (P12, P13) about the panel's two ruling directions, averaged over 1 m, "
              "largest outside the support zones; positive: tension on the shield",
    "Nc, Vc, Mc": "the column's axial force, shear and moment: Nc = Vertex-Z, Vc = the column spring's force "
                  "(Vertex-X), Mc = Vc·H with H the column's height (the panel's h unless column_height is set)",
}


def comparison_notes(r: Any) -> list[str]:
    """Why the model's reactions differ from the closed form's, one sentence per modelling difference.

    The closed form (METHOD §2) hinges the base on the soffit line and carries the vertex on a roller
    (no horizontal force); every difference of ``r``'s supports from those is named with its size where it
    has one (N, m). With the closed form's own supports the remainder is discretisation.
    """
    notes = []
    if r.column is not None and abs(r.vertex_x) > 0.0:
        notes.append(f"the column spring carries Vc = {abs(r.vertex_x) / 1e3:,.1f} kN of the water's push at the "
                     "vertex, where the closed form's roller carries none: Base-X is smaller by Vc, and the "
                     "moment of Vc about the base lowers the uplift (Base-Z) and Vertex-Z")
    if r.base == "all":
        notes.append("the base is clamped (every base-edge node fixed): it takes part of the overturning moment "
                     "that the closed form's hinge leaves to the vertex")
    elif r.base in ("plate", "hinge"):
        m = r.mesh
        t = float(np.linalg.norm(m.nodes[m.node(0, 0, m.nk - 1)] - m.nodes[m.node(0, 0, 0)]))
        notes.append(f"the base hinge turns about the section's mid-thickness line, {t / 2 * 1e3:.0f} mm from the "
                     "closed form's hinge on the soffit line")
    if r.vertex == "head" and r.head_size is not None:
        notes.append(f"the vertex reaction spreads over the column head ({r.head_size:.2f} × {r.head_size:.2f} m)")
    if not notes or (r.base == "pin" and r.vertex == "point" and r.column is None):
        notes.append("the supports are the closed form's: the difference is the mesh's and shrinks as it refines")
    return notes


def model_label(r: Any) -> str:
    """The structural model that produced ``r`` in one line, for every table, figure title and file:
    the element model (brick with its layers, or shell), the mesh, the base and vertex supports, the column
    spring and the support zones, e.g. "brick 10 layers, 6 × 6 cells/quadrant; base plate, vertex head
    0.50 m, column 0.50 × 0.50 m; zones: base 0.30 m, vertex 1.00 m"."""
    kind = getattr(r, "model", "brick")
    elem = f"brick {r.layers} layer{'s' if r.layers != 1 else ''}" if kind == "brick" else "shell"
    head = f" {r.head_size:.2f} m" if r.vertex == "head" and r.head_size is not None else ""
    col = "no column spring" if r.column is None else f"column {r.column.width:.2f} × {r.column.depth:.2f} m"
    z = r.zones
    zones = "zones: none" if z is None else f"zones: base {z.base:.2f} m, vertex {z.vertex:.2f} m"
    return f"{elem}, {r.cells} × {r.cells} cells/quadrant; base {r.base}, vertex {r.vertex}{head}, {col}; {zones}"
