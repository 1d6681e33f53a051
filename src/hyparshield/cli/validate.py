"""``hyparshield validate``: the SPH–FEM validation study of the paper (Figs. 8–10)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hyparshield.cli._common import check_out_folder, guard, print_json
from hyparshield.errors import InputError


def _floats(text: str | None, name: str) -> tuple[float, ...]:
    if not text:
        return ()
    try:
        return tuple(float(v) for v in text.split(",") if v.strip())
    except ValueError as exc:
        raise InputError(f"--{name} = {text!r}: give comma-separated numbers, e.g. 0.25,0.2") from exc


def _cells(text: str) -> tuple[int, ...]:
    try:
        if "-" in text:
            lo, hi = (int(v) for v in text.split("-", 1))
            return tuple(range(lo, hi + 1))
        return tuple(int(v) for v in text.split(","))
    except ValueError as exc:
        raise InputError(f"--cells = {text!r}: give a range such as 1-7 or a list such as 2,4,6") from exc


def validate(case: Annotated[Path, typer.Argument(help="case file (TOML)")],
             dp: Annotated[str | None, typer.Option(help="SPH particle spacings (m), comma separated")] = None,
             variants: Annotated[bool, typer.Option(help="run δΦ ∈ {0, 0.1} × fvb ∈ {1, 10} at each dp")] = False,
             cells: Annotated[str, typer.Option(help="cells per side per quadrant, e.g. 1-7")] = "1-7",
             base: Annotated[str, typer.Option(help="FEM base support: pin (soffit line) or all (paper)")] = "pin",
             load_point: Annotated[str, typer.Option(help="cell force at its centre of pressure (pressure) or at "
                                                     "the cell's centre node (centre, the paper)")] = "pressure",
             scheduler: Annotated[str | None, typer.Option(help="Dask scheduler address; 'sync' = in process")]
             = None,
             workers: Annotated[int | None, typer.Option(help="local cluster workers (default: cores)")] = None,
             out: Annotated[Path, typer.Option(help="output folder")] = Path("results/validate"),
             cache: Annotated[Path | None, typer.Option(help="run cache (default OUT/cache)")] = None,
             t_end: Annotated[float | None, typer.Option(help="SPH physical time (s); default [sph] or 15")] = None,
             window: Annotated[float | None, typer.Option(help="SPH averaging window (s); default 7.5")] = None,
             settle: Annotated[float | None, typer.Option(help="SPH settling (damping) time (s)")] = None,
             until_converged: Annotated[float | None, typer.Option(help="stop an SPH run when its running "
                                                                    "average is steady to this tolerance")] = None,
             json_out: Annotated[bool, typer.Option("--json", help="print the study as JSON")] = False,
             quiet: Annotated[bool, typer.Option(help="no progress bar")] = False) -> None:
    """Errors of the FEM reactions fed by cell forces (SPH runs and the exact-loads control)."""
    from hyparshield.app.studies import FluidRun, Study, check_scheduler, run_study
    from hyparshield.app.studyplots import write_figures, write_table
    from hyparshield.config import load_case

    with guard():
        check_out_folder(out)
        c = load_case(case)
        dps = _floats(dp, "dp")
        combos = [(0.0, 1.0), (0.1, 1.0), (0.0, 10.0), (0.1, 10.0)] if variants else [(0.0, 1.0)]
        over = tuple((k, v) for k, v in (("t_end", t_end), ("window", window), ("settle_time", settle),
                                         ("until_converged", until_converged)) if v is not None)
        fluids = [FluidRun("exact")] + [FluidRun("sph", d, delta, fvb, over) for d in dps for delta, fvb in combos]
        study = Study(c, tuple(fluids), _cells(cells), 1, base, load_point)
        if scheduler == "":
            raise InputError("--scheduler is empty: give an address such as tcp://127.0.0.1:8786, or sync")
        check_scheduler(scheduler)
    res = run_study(study, cache or out / "cache", scheduler=scheduler, workers=workers, quiet=quiet or json_out)
    write_table(res, out)
    figs = write_figures(res, out)
    if json_out:
        print_json(res.to_dict())
        return
    from rich.console import Console
    from rich.table import Table

    t = Table(title=f"{c.name}: FEM errors against the closed form (%), base = {base}, loads at {load_point}")
    for col in ("fluid", "cells/quad", "Base-X", "Base-Z", "Vertex-Z", "Half-Y", "FEM s"):
        t.add_column(col, justify="right")
    for r in res.rows:
        t.add_row(r["fluid"], str(r["cells_per_quadrant"]),
                  *(f"{100 * r[f'err_{k}']:+.3f}" for k in ("base_x", "base_z", "vertex_z", "half_y")),
                  f"{r['fem_runtime_s']:.2f}")
    Console().print(t)
    typer.echo(f"{res.computed} runs computed, {res.reused} reused; table and figures in {out}/ "
               f"({', '.join(p.name for p in figs)})")
    from hyparshield.fluid.sph.run import spurious_flow_warning

    for f in res.fluids:
        if (msg := spurious_flow_warning(f.get("meta") or {})) is not None:
            typer.echo(f"warning: {f.get('label')}: {msg} and its rows should not be used", err=True)


def register(app: typer.Typer, plot_app: typer.Typer) -> None:
    """Add the validate command."""
    app.command()(validate)
