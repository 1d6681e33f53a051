"""``hyparshield design CASE.toml [--surge FILE.csv] [--waves H,T] [--out DIR] [--json]``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hyparshield.cli._common import check_out_folder, check_threads, guard, print_json
from hyparshield.errors import InputError


def design(case: Annotated[Path, typer.Argument(help="case file (TOML); its [design] section is optional")],
           surge: Annotated[Path | None, typer.Option("--surge", help="storm-surge record CSV: date, name, "
                                                      "location, height (m)")] = None,
           waves: Annotated[str | None, typer.Option("--waves", help="Goda wave condition H,T (m, s), e.g. 2,10")]
           = None,
           out: Annotated[Path, typer.Option("--out", help="output folder for report.html and summary.json")]
           = Path("design"),
           json_out: Annotated[bool, typer.Option("--json", help="print the summary as JSON")] = False,
           quiet: Annotated[bool, typer.Option("--quiet", help="no progress output")] = False,
           optimise: Annotated[bool, typer.Option("--optimise", help="search r/A, b1/b2, thickness and strip bars "
                                                  "for the lightest panel without uplift that passes")] = False,
           waves_from: Annotated[Path | None, typer.Option("--waves-from", help="a panel flume run's folder "
                                                           "(hyparshield flume, end = \"panel\"): its SPH wave "
                                                           "load cases are checked too")] = None,
           threads: Annotated[int | None, typer.Option("--threads", help="processes for the independent FEM "
                                                       "models: the support study, or --optimise's candidates "
                                                       "(default: every core)")]
           = None,
           ) -> None:
    """Member design (METHOD §5): FEM demands, RC capacities, checks, uplift, surge and waves; HTML report.

    Exit codes: 0 when every check passes, 1 when any check fails (the report and
    summary are written either way) or when the analysis itself fails (one line on
    stderr, the traceback in a log file, no report), 2 on bad input.
    """
    from rich.console import Console

    from hyparshield.app.report import write_report
    from hyparshield.checks.design import parse_waves, run_design, summary_rows
    from hyparshield.config import load_case
    from hyparshield.plotting import use_headless_backend

    use_headless_backend()
    if optimise:
        _optimise(case, json_out, quiet, threads)
        return
    with guard():
        check_out_folder(out)
        workers = check_threads(threads)
        c = load_case(case)
        wv = parse_waves(waves) if waves is not None else None
        if surge is not None and not surge.is_file():
            raise InputError(f"--surge {str(surge)!r} does not exist")
        if waves_from is not None and not waves_from.is_dir():
            raise InputError(f"--waves-from {str(waves_from)!r} is not a folder (give a flume run's --out)")
        result = run_design(c, surge, wv, quiet=quiet or json_out, workers=workers, waves_from=waves_from)
        paths = write_report(result, out)
    if json_out:
        print_json(result.to_dict())
        raise typer.Exit(code=0 if result.passes else 1)
    from rich.markup import escape
    from rich.table import Table

    t = Table(title=f"{c.name}: member design")
    for col in ("quantity", "value", "verdict"):
        t.add_column(col, justify="right")
    for row in summary_rows(result):
        t.add_row(*(escape(v) for v in row))
    con = Console(quiet=quiet)
    con.print(t)
    con.print(f"report: {paths['report']}; summary: {paths['summary']}")
    if result.support_sentence():
        con.print(result.support_sentence())
    if not result.passes:
        raise typer.Exit(code=1)


def _optimise(case: Path, json_out: bool, quiet: bool, threads: int | None) -> None:
    from hyparshield.checks.optimise import optimise, table
    from hyparshield.config import load_case

    with guard():
        workers = check_threads(threads)
        c = load_case(case)
        result = optimise(c, quiet=quiet or json_out, workers=workers)
    if json_out:
        print_json(result.to_dict())
    else:
        typer.echo(table(result))


def register(app: typer.Typer, plot_app: typer.Typer) -> None:
    """Add the design command."""
    app.command()(design)
