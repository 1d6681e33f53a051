"""The main job: run every stage of the chain that is available for a case.

Stages: geometry → closed-form reactions → exact integration (third route)
and its cell forces → FEM fed by those cell forces → member checks and the
HTML report; outputs go to one folder, each file written atomically.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

from hyparshield import __version__
from hyparshield._io import check_out_folder, write_text_atomic
from hyparshield.analytic import reactions as closed_form_reactions
from hyparshield.config import Case
from hyparshield.fluid.exact import exact_reactions
from hyparshield.fluid.models import Exact
from hyparshield.geometry import export_vtk
from hyparshield.reactions import COMPONENTS, LABELS, relative_error


def compare(a: dict[str, float], b: dict[str, float]) -> dict[str, dict[str, float]]:
    """Per-component absolute (N) and relative difference of two reaction dicts."""
    out = {}
    for k in COMPONENTS:
        diff = b[k] - a[k]
        out[k] = {"a": a[k], "b": b[k], "diff": diff, "rel": relative_error(b[k], a[k])}
    return out


def _design_stage(case: Case, out: Path, quiet: bool) -> dict[str, Any]:
    """Member checks (10-layer FEM, column spring, sections) and the HTML report in ``out``."""
    from hyparshield.app.report import write_report
    from hyparshield.checks.design import run_design

    res = run_design(case, quiet=quiet)
    paths = write_report(res, out)
    d = res.to_dict()
    hyd = d["hydrostatic"]
    return {"passes": d["passes"], "uplift": d["uplift"]["uplift"], "demands": hyd["demands"],
            "checks": hyd["checks"], "report": str(paths["report"])}


def run_case(case: Case, out: str | Path, quiet: bool = False, cells: int = 6, design: bool = True) -> dict[str, Any]:
    """Run the chain on ``case`` and write its outputs to ``out``; returns the summary.

    geometry → closed-form reactions → exact integration and its cell forces →
    FEM (every base support model, fem.stage.BASE_LAYERS) → member checks and the HTML report
    (``design=False`` skips the last stage).
    """
    from rich.console import Console
    from rich.table import Table

    console = Console(stderr=True, quiet=quiet)
    out = Path(out)
    check_out_folder(out)
    if design and case.panel.tpv > 0.0 and case.panel.tpe > 0.0:
        from hyparshield.checks.design import check_design

        check_design(case)  # a design that cannot run fails here, before any output is written
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    p, hw = case.panel, case.hw
    stages: dict[str, float] = {}

    def stage(name: str, start: float) -> None:
        stages[name] = time.perf_counter() - start
        console.print(f"{name}: {stages[name] * 1e3:.1f} ms", highlight=False)

    s = time.perf_counter()
    geo = p.derived()
    export_vtk(p, out / "panel.vtu", 8, 8, 1)
    stage("geometry", s)
    s = time.perf_counter()
    ana = closed_form_reactions(p, hw, case.water.rho, case.material.rho, case.water.g)
    stage("closed-form reactions", s)
    s = time.perf_counter()
    exa = exact_reactions(p, hw, case.water.rho, case.material.rho, case.water.g)
    cf = Exact().cell_forces(p, case.water, cells)
    cf.save(out / "cell_forces_exact.csv")
    stage("exact integration", s)
    cmp_total = compare(ana.to_dict(), exa.to_dict())
    cmp_water = compare(ana.hydrostatic.to_dict(), exa.hydrostatic.to_dict())
    summary = {
        "case": case.name, "version": __version__, "hw": hw,
        "geometry": geo,
        "reactions": {"analytic": ana.to_dict(), "exact": exa.to_dict()},
        "comparison": {"total": cmp_total, "hydrostatic": cmp_water},
        "stages_s": stages, "wall_s": time.perf_counter() - t0,
    }
    write_text_atomic(out / "summary.json", json.dumps(summary, indent=2))
    t = Table(title=f"{case.name}: reactions at hw = {hw:.3f} m (kN)")
    for col in ("component", "closed form", "exact", "difference"):
        t.add_column(col, justify="right")
    for k in COMPONENTS:
        c = cmp_total[k]
        t.add_row(LABELS[k], f"{c['a'] / 1e3:,.2f}", f"{c['b'] / 1e3:,.2f}", f"{100 * c['rel']:+.3f} %")
    Console(quiet=quiet).print(t)
    Console(quiet=quiet).print(f"uplift (Base-Z < 0): {'YES' if ana.uplift else 'no'}; outputs in {out}/")
    from hyparshield.app.fem_stage import fem_stage  # FEM stage: exact loads, every base model, vs the closed form

    s = time.perf_counter()
    summary["fem"] = fem_stage(case, cf, out, ana, quiet)
    stage("fem", s)
    if design and "skipped" not in summary["fem"]:
        s = time.perf_counter()
        summary["design"] = _design_stage(case, out / "design", quiet)
        stage("design checks and report", s)
        checks = ", ".join(f"{c['name']} {c['ratio']:.2f}" for c in summary["design"]["checks"])
        Console(quiet=quiet).print(f"member checks (demand/capacity): {checks} → "
                                   f"{'PASS' if summary['design']['passes'] else 'FAIL'}; "
                                   f"report: {summary['design']['report']}")
    summary["wall_s"] = time.perf_counter() - t0
    write_text_atomic(out / "summary.json", json.dumps(summary, indent=2))
    return summary
