"""FEM commands: ``hyparshield fem`` and ``hyparshield plot moments`` / ``plot deformed``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from hyparshield.cli._common import FIGURE_SUFFIXES, check_out_file, guard, print_json, stderr_is_tty
from hyparshield.errors import InputError


def _settings(case: Any, cells: int | None, layers: int | None, base: str | None,
              column: bool | None, vertex: str | None = None, model: str | None = None,
              zones: str | None = None) -> dict[str, Any]:
    """Command-line options over the case's [fem] section over the defaults."""
    from hyparshield.structure.fem import FemSettings
    from hyparshield.structure.fem.settings import MODELS
    from hyparshield.structure.fem.supports import VERTICES

    s = case.sections.get("fem") or FemSettings()
    out = {"cells": s.cells if cells is None else cells, "layers": s.layers if layers is None else layers,
           "base": s.base if base is None else base, "column": s.column if column is None else column,
           "column_size": s.column_size, "vertex": s.vertex if vertex is None else vertex,
           "model": s.model if model is None else model, "zones": s.zones()}
    if out["model"] not in MODELS:
        raise InputError(f"--model = {out['model']!r}: allowed values are {', '.join(MODELS)}")
    if out["vertex"] not in VERTICES:
        raise InputError(f"--vertex = {out['vertex']!r}: allowed values are {', '.join(VERTICES)}")
    if out["model"] == "shell" and layers is not None:
        raise InputError(f"--layers = {layers}: the shell model has no layers through the thickness (the brick "
                         "model has); leave --layers out with --model shell")
    if zones is not None:
        out["zones"] = parse_zones(zones)
    return out


def parse_zones(text: str) -> Any:
    """``"B,V"`` → SupportZones(base = B m, vertex = V m)."""
    from hyparshield.structure.fem.zones import SupportZones

    parts = [p.strip() for p in str(text).split(",")]
    try:
        if len(parts) != 2:
            raise ValueError
        b, v = float(parts[0]), float(parts[1])
    except ValueError:
        raise InputError(f"--zones {text!r} must be BASE,VERTEX in metres, e.g. 0.3,1.0") from None
    return SupportZones(base=b, vertex=v)


def _loads(case: Any, spec: str, cells: int) -> Any:
    from hyparshield.fluid.models import fluid_model

    if spec == "exact":
        return fluid_model("exact").cell_forces(case.panel, case.water, cells)
    return None


def _run(case_path: Path, cells: int | None, layers: int | None, base: str | None, column: bool | None,
         loads: str, quiet: bool, load_point: str = "centre", vertex: str | None = None, model: str | None = None,
         zones: str | None = None) -> Any:
    """Load the case, resolve the settings, check everything, run the FEM (with a spinner on a TTY)."""
    import contextlib

    from rich.console import Console

    from hyparshield.cells import load_cell_forces
    from hyparshield.config import load_case
    from hyparshield.structure.fem import ColumnSpring, check_loads, run_fem
    from hyparshield.structure.fem.loads import LOAD_POINTS

    if load_point not in LOAD_POINTS:
        raise InputError(f"--load-point = {load_point!r}: allowed values are {', '.join(LOAD_POINTS)}")
    c = load_case(case_path)
    s = _settings(c, cells, layers, base, column, vertex, model, zones)
    if loads not in ("exact", "none"):
        lf = load_cell_forces(loads)
        if cells is None:  # a loads file sets the mesh unless --cells says otherwise
            s["cells"] = lf.n
    else:
        lf = _loads(c, loads, s["cells"])
    check_loads(lf, c.panel, s["cells"])  # clear errors before any long work
    col = ColumnSpring.default(c.material.E, s["column_size"]) if s["column"] else None
    console = Console(stderr=True, quiet=quiet or not stderr_is_tty())
    status = console.status(f"FEM ({s['model']}): {s['cells']} cells, base {s['base']}, vertex {s['vertex']} …") \
        if not console.quiet else contextlib.nullcontext()
    common = {"cells": s["cells"], "base": s["base"], "vertex": s["vertex"], "column": col,
              "head_size": s["column_size"], "zones": s["zones"], "rho_g": c.material.rho * c.water.g}
    with status:
        if s["model"] == "shell":
            from hyparshield.structure.fem.shell import run_shell

            return c, run_shell(c.panel, lf, c.material, **common)
        return c, run_fem(c.panel, lf, c.material, layers=s["layers"], load_point=load_point, **common)


def fem(case: Annotated[Path, typer.Argument(help="case file (TOML)")],
        cells: Annotated[int | None, typer.Option("--cells", help="cells per side per quadrant (default: [fem] or 6)")]
        = None,
        layers: Annotated[int | None, typer.Option("--layers", help="brick layers through the thickness")] = None,
        loads: Annotated[str, typer.Option("--loads", help="'exact' (exact hydrostatic cells at the case's hw), "
                                           "'none' (self-weight only) or a CellForces file (.csv/.json)")] = "exact",
        base: Annotated[str | None, typer.Option("--base", help="plate (a hinge plate: the base section held "
                                                 "plane, turning about its mid-thickness line), hinge (the "
                                                 "mid-thickness node line alone, even layers), pin (soffit base "
                                                 "line) or all (every base-edge node fixed: a clamp, the paper's "
                                                 "words)")] = None,
        vertex: Annotated[str | None, typer.Option("--vertex", help="point (the soffit vertex node, the paper) or "
                                                   "head (the column head over its footprint)")] = None,
        model: Annotated[str | None, typer.Option("--model", help="brick (SSPbrick solid) or shell (the "
                                                  "mid-surface in shell elements, the independent check)")] = None,
        zones: Annotated[str | None, typer.Option("--zones", help="support zones left out of the peak moments, "
                                                  "BASE,VERTEX in m (e.g. 0.3,1.0)")] = None,
        column: Annotated[bool | None, typer.Option("--column/--no-column", help="vertex spring for the column "
                                                    "(kv = 3 E Ic / h³)")] = None,
        json_out: Annotated[bool, typer.Option("--json", help="print the scalar results as JSON (N, m, N·m/m)")]
        = False,
        vtk: Annotated[Path | None, typer.Option("--vtk", help="write the mesh with displacements and stresses "
                                                 "(.vtu)")] = None,
        load_point: Annotated[str, typer.Option("--load-point", help="centre (each cell force at its centre "
                                                "node, the paper) or pressure (at its centre of pressure)")]
        = "centre",
        ) -> None:
    """OpenSees brick model of the panel under cell forces: reactions, displacements, moments, column demands."""
    from hyparshield.analytic import reactions as closed_form
    from hyparshield.structure.fem import write_vtk

    with guard():
        if vtk is not None and model == "shell":
            raise InputError("--vtk writes the brick model's mesh; leave it out with --model shell")
        if vtk is not None:
            check_out_file(vtk, "--vtk")
        if vtk is not None and vtk.suffix.lower() != ".vtu":
            raise InputError(f"--vtk {str(vtk)!r}: the extension must be .vtu")
        c, r = _run(case, cells, layers, base, column, loads, quiet=json_out, load_point=load_point, vertex=vertex,
                    model=model, zones=zones)
        if vtk is not None:
            if getattr(r, "model", "brick") == "shell":
                raise InputError("--vtk writes the brick model's mesh; leave it out with --model shell")
            write_vtk(r, vtk)
    if json_out:
        print_json(r.to_dict())
        return
    typer.echo(r.table())
    if loads == "exact":
        ana = closed_form(c.panel, c.hw, c.water.rho, c.material.rho, c.water.g)
        rel = r.forces.relative_to(ana)
        typer.echo("difference from the closed form: " + ", ".join(
            f"{k} {100 * rel[k]:+.2f} %" for k in ("base_x", "base_z", "vertex_z")))
    if vtk is not None:
        typer.echo(f"wrote {vtk}")


def plot_moments_cmd(case: Annotated[Path, typer.Argument(help="case file (TOML)")],
                     out: Annotated[Path, typer.Option("--out", help="image file")] = Path("moments.png"),
                     cells: Annotated[int | None, typer.Option("--cells", help="cells per side per quadrant")] = None,
                     layers: Annotated[int, typer.Option("--layers", help="brick layers (≥ 2)")] = 10,
                     base: Annotated[str | None, typer.Option("--base", help="plate, hinge, pin or all")] = None,
                     column: Annotated[bool, typer.Option("--column/--no-column", help="vertex column spring")] = True,
                     loads: Annotated[str, typer.Option("--loads", help="exact, none or a CellForces file")] = "exact",
                     vertex: Annotated[str | None, typer.Option("--vertex", help="point or head")] = None,
                     model: Annotated[str | None, typer.Option("--model", help="brick or shell")] = None,
                     zones: Annotated[str | None, typer.Option("--zones", help="support zones BASE,VERTEX (m)")]
                     = None,
                     ) -> None:
    """Mu and Mv maps (kN·m/m) over the panel, like the paper's Fig. 12(c)."""
    import matplotlib.pyplot as plt

    from hyparshield.plotting import save_figure, use_headless_backend
    from hyparshield.structure.fem import plot_moments

    with guard():
        check_out_file(out, "--out", FIGURE_SUFFIXES)
        if layers < 2:
            raise InputError(f"--layers = {layers}: moment maps need at least 2 layers")
        use_headless_backend()
        _, r = _run(case, cells, None if model == "shell" else layers, base, column, loads, quiet=False,
                    vertex=vertex, model=model, zones=zones)
        fig, axes = plt.subplots(1, 2, figsize=(11, 5.5), layout="constrained")
        plot_moments(r, "mu", ax=axes[0])
        plot_moments(r, "mv", ax=axes[1])
        save_figure(fig, out)
    typer.echo(f"wrote {out}")


def plot_deformed_cmd(case: Annotated[Path, typer.Argument(help="case file (TOML)")],
                      out: Annotated[Path, typer.Option("--out", help="image file")] = Path("deformed.png"),
                      cells: Annotated[int | None, typer.Option("--cells", help="cells per side per quadrant")] = None,
                      layers: Annotated[int | None, typer.Option("--layers", help="brick layers")] = None,
                      base: Annotated[str | None, typer.Option("--base", help="all or pin")] = None,
                      column: Annotated[bool | None, typer.Option("--column/--no-column", help="column spring")] = None,
                      loads: Annotated[str, typer.Option("--loads", help="exact, none or a CellForces file")] = "exact",
                      ) -> None:
    """The deformed shield (magnified), coloured by the displacement magnitude."""
    from hyparshield.plotting import save_figure, use_headless_backend
    from hyparshield.structure.fem import plot_deformed

    with guard():
        check_out_file(out, "--out", FIGURE_SUFFIXES)
        use_headless_backend()
        _, r = _run(case, cells, layers, base, column, loads, quiet=False)
        ax = plot_deformed(r)
        save_figure(ax.figure, out)
    typer.echo(f"wrote {out}")


def register(app: typer.Typer, plot_app: typer.Typer) -> None:
    """Add ``fem`` and the ``plot moments`` / ``plot deformed`` figures."""
    app.command("fem")(fem)
    plot_app.command("moments")(plot_moments_cmd)
    plot_app.command("deformed")(plot_deformed_cmd)
