"""The frozen result of one FEM run (METHOD §4.4, §5)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .mesh import BrickMesh
from .moments import MomentField
from .supports import ColumnSpring
from .zones import SupportZones

_REACTIONS = ("base_x", "base_z", "vertex_z", "vertex_x", "half_y")
_LABELS = {"base_x": "Base-X", "base_z": "Base-Z", "vertex_z": "Vertex-Z", "vertex_x": "Vertex-X (column)",
           "half_y": "Half-Panel-Y"}


@dataclass(frozen=True)
class FemResult:
    """Reactions, displacements, moments and demands of the brick model (SI units).

    Reactions are those of the full panel (twice the half model), forces the
    supports exert on the panel, in N, vertical positive up: ``base_x``,
    ``base_z``, ``vertex_z``, ``vertex_x`` (the column spring's force; 0 without
    a column); ``half_y`` is the y force of the applied cell loads on one half.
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
    base_x: float
    base_z: float
    vertex_z: float
    vertex_x: float
    half_y: float
    applied: tuple[float, float, float]  # total applied load of the full panel (cells + weight), N
    volume_raw: float
    volume: float
    gamma_c: float
    monitor: dict[str, tuple[float, float, float]]
    runtime_s: float
    build_s: float
    solve_s: float
    moments: MomentField | None
    nc: float
    vc: float
    mc: float
    mesh: BrickMesh
    displacement: np.ndarray
    stress: np.ndarray
    loads_model: str | None = None
    system: str = "BandSPD/Plain"  # OpenSees system/numberer

    @property
    def vertical_sum(self) -> float:
        """base_z + vertex_z (N): equals minus the applied vertical load."""
        return self.base_z + self.vertex_z

    @property
    def uplift(self) -> bool:
        """True where the base must be held down (Base-Z < 0)."""
        return self.base_z < 0.0

    @property
    def max_mu(self) -> float:
        """Largest 1 m-averaged |Mu| (N·m/m); NaN with one layer."""
        return self.moments.max_mu if self.moments is not None else float("nan")

    @property
    def max_mv(self) -> float:
        """Largest 1 m-averaged |Mv| (N·m/m); NaN with one layer."""
        return self.moments.max_mv if self.moments is not None else float("nan")

    def reactions(self) -> dict[str, float]:
        """Base-X, Base-Z, Vertex-Z, Half-Y (N), keyed as :class:`hyparshield.reactions.ForceSet`."""
        return {"base_x": self.base_x, "base_z": self.base_z, "vertex_z": self.vertex_z, "half_y": self.half_y}

    def to_dict(self) -> dict[str, Any]:
        """The scalar fields in SI units (N, m, m³, N·m/m, s)."""
        d: dict[str, Any] = {"cells": self.cells, "layers": self.layers, "base": self.base, "vertex": self.vertex,
                             "head_size": self.head_size,
                             "zones": self.zones.to_dict() if self.zones is not None else None,
                             "column": self.column.to_dict() if self.column else None,
                             "spring_k": self.spring_k, "self_weight": self.self_weight,
                             "loads_model": self.loads_model, "system": self.system}
        d.update({k: getattr(self, k) for k in _REACTIONS})
        d.update({"uplift": self.uplift, "applied_x": self.applied[0], "applied_y": self.applied[1],
                  "applied_z": self.applied[2],
                  "volume_raw": self.volume_raw, "volume": self.volume, "gamma_c": self.gamma_c})
        for name, u in self.monitor.items():
            d.update({f"{name}_ux": u[0], f"{name}_uy": u[1], f"{name}_uz": u[2],
                      f"{name}_u": float(np.linalg.norm(u))})
        if self.moments is not None:
            d.update(self.moments.peaks())
            d["moment_strip_width"] = self.moments.width
        d.update({"nc": self.nc, "vc": self.vc, "mc": self.mc,
                  "runtime_s": self.runtime_s, "build_s": self.build_s, "solve_s": self.solve_s,
                  "n_nodes": len(self.mesh.nodes), "n_bricks": len(self.mesh.bricks)})
        return d

    def table(self) -> str:
        """A readable table (kN, mm, kN·m/m)."""
        col = "none" if self.column is None else f"{self.column.width * 1e3:.0f} × {self.column.depth * 1e3:.0f} mm"
        head = f" {self.head_size * 1e3:.0f} mm" if self.head_size is not None else ""
        lines = [f"FEM: {self.cells} × {self.cells} cells per quadrant, {self.layers} layer(s), base = {self.base}, "
                 f"vertex = {self.vertex}{head}, column = {col}, {len(self.mesh.bricks)} bricks (half model), "
                 f"{self.runtime_s:.2f} s",
                 f"{'quantity':<26}{'value':>16}"]
        for k in _REACTIONS:
            lines.append(f"{_LABELS[k] + ' (kN)':<26}{getattr(self, k) / 1e3:>16,.2f}")
        lines.append(f"{'uplift (Base-Z < 0)':<26}{'YES' if self.uplift else 'no':>16}")
        lines.append(f"{'volume raw / Vp (m³)':<26}{self.volume_raw:>8.4f} /{self.volume:>7.4f}")
        lines.append(f"{'γc':<26}{self.gamma_c:>16.6f}")
        for name, u in self.monitor.items():
            lines.append(f"{name + ' |u| (mm)':<26}{np.linalg.norm(u) * 1e3:>16.3f}")
        if self.moments is not None:
            lines.append(f"{'max |Mu|, 1 m avg (kN·m/m)':<26}{self.max_mu / 1e3:>16.3f}")
            lines.append(f"{'max |Mv|, 1 m avg (kN·m/m)':<26}{self.max_mv / 1e3:>16.3f}")
        lines.append(f"{'column Nc (kN)':<26}{self.nc / 1e3:>16,.2f}")
        lines.append(f"{'column Vc (kN)':<26}{self.vc / 1e3:>16,.2f}")
        lines.append(f"{'column Mc (kN·m)':<26}{self.mc / 1e3:>16,.2f}")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.table()
