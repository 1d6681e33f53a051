"""The FEM stage of the main job (``hyparshield run``): the reactions' validation against the closed form.

The closed form (METHOD §2) carries the vertex on a roller and hinges the base, so this route keeps the
supports that comparison needs, whatever the case's ``[fem]`` model: the vertex on the soffit vertex node
(``vertex = "point"``) with no column spring, under each base support model: the hinge plate
(``base="plate"``, 1 layer: the design's support, a hinge on the section's
centre line whose plate keeps the base section plane), the line hinge on the
mid-thickness line (``base="hinge"``, 2 layers), the soffit line
(``base="pin"``, 1 layer: the closed form's hinge line) and every base-edge
node fixed (``base="all"``, 1 layer: the paper's words), each with the vertex
on the paper's point support; compares each with the closed form, writes
``fem_plate.json``, ``fem_hinge.json``, ``fem_pin.json``, ``fem_all.json`` and
``fem_pin.vtu`` to the output folder and returns a :class:`FemStage`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hyparshield._io import write_text_atomic
from hyparshield.cells import CellForces
from hyparshield.reactions import COMPONENTS
from hyparshield.structure.fem.run import run_fem
from hyparshield.structure.fem.vtk import write_vtk

if TYPE_CHECKING:
    from hyparshield.config import Case
    from hyparshield.reactions import Reactions
    from hyparshield.structure.fem.result import FemResult

#: the base models the main job compares, with their layer counts (the hinge needs an even count)
BASE_LAYERS = (("plate", 1), ("hinge", 2), ("pin", 1), ("all", 1))
#: the reaction components' column headings (the table fits 80 columns)
SHORT = {"base_x": "Base-X", "base_z": "Base-Z", "vertex_z": "Vertex-Z", "half_y": "Half-Y"}
#: what the table's rows mean and why they differ
CAPTION = ("the FEM rows: value/closed form − 1 in %. pin is the closed form's hinge line (the soffit) and "
           "converges to it; plate and hinge turn about the mid-thickness line, t/2 from it; all clamps the "
           "base edge (the paper's words), which takes part of the overturning moment.")


@dataclass(frozen=True)
class FemStage:
    """The FEM stage's results: one :class:`~hyparshield.structure.fem.result.FemResult` per base model of
    :data:`BASE_LAYERS` (``results``, keyed by base), under ``cells`` × ``cells`` cell loads of model
    ``loads``, with their relative differences from the closed form (``rel``, value/reference − 1);
    ``skipped`` names why the stage did not run (a panel without thickness), else None."""

    cells: int = 0
    loads: str | None = None
    results: dict[str, FemResult] = field(default_factory=dict)
    rel: dict[str, dict[str, float]] = field(default_factory=dict)
    skipped: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """The main job's ``fem`` entry of summary.json (SI units)."""
        if self.skipped is not None:
            return {"skipped": self.skipped}
        d: dict[str, Any] = {"cells": self.cells, "layers": {b: n for b, n in BASE_LAYERS}, "loads": self.loads}
        for base, r in self.results.items():
            d[base] = {"reactions": r.reactions(), "rel_to_closed_form": self.rel[base], "gamma_c": r.gamma_c,
                       "monitor": {k: list(v) for k, v in r.monitor.items()}, "runtime_s": r.runtime_s}
        return d


def fem_stage(case: Case, loads: CellForces, out: str | Path, closed: Reactions, quiet: bool = False) -> FemStage:
    """FEM results (SI) for every base model of :data:`BASE_LAYERS` with ``loads``, and their differences from
    ``closed``, the closed-form reactions of the case (N). Writes each model's JSON (and the pin model's VTK) to
    ``out``. A panel without thickness cannot be meshed: the stage is then skipped.
    """
    from rich.console import Console
    from rich.table import Table

    p = case.panel
    if p.tpv <= 0.0 or p.tpe <= 0.0:
        return FemStage(skipped=f"panel thickness tpv = {p.tpv:g} m, tpe = {p.tpe:g} m: the brick model needs "
                                "both > 0")
    out = Path(out)
    ref = closed.to_dict()
    t = Table(title=f"{case.name}: FEM reactions against the closed form, {loads.n} × {loads.n} cells/quadrant, "
                    "vertex on the soffit node without a column (the closed form's roller)",
              caption=CAPTION, title_justify="left", caption_justify="left")
    t.add_column("model", justify="left")
    for k in COMPONENTS:
        t.add_column(SHORT[k], justify="right")
    rows = {"closed form": ["closed form (kN)"] + [f"{ref[k] / 1e3:,.1f}" for k in COMPONENTS]}
    results: dict[str, FemResult] = {}
    rels: dict[str, dict[str, float]] = {}
    for base, layers in BASE_LAYERS:
        r = run_fem(p, loads, case.material, cells=loads.n, layers=layers, base=base,
                    rho_g=case.material.rho * case.water.g)
        write_text_atomic(out / f"fem_{base}.json", json.dumps(r.to_dict(), indent=2))
        if base == "pin":
            write_vtk(r, out / "fem_pin.vtu")
        results[base], rels[base] = r, r.forces.relative_to(ref)
        rows[base] = [f"{base}, {layers} layer{'s' if layers > 1 else ''} (%)"] + [
            f"{100 * rels[base][k]:+.2f}" for k in COMPONENTS]
    for row in rows.values():
        t.add_row(*row)
    Console(quiet=quiet).print(t)
    return FemStage(loads.n, loads.model, results, rels)
