"""Regenerate the figures committed under docs/.

One small function per figure, registered in :data:`FIGURES` (add yours there).
Run all of them, or only those named:

    .venv/bin/python scripts/make_figures.py                 # every figure
    .venv/bin/python scripts/make_figures.py uplift_lines    # only some
    .venv/bin/python scripts/make_figures.py --list
    .venv/bin/python scripts/make_figures.py --out-dir /tmp/figs uplift_lines
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def uplift_lines(out_dir: Path) -> list[Path]:
    """docs/uplift_lines.png: the nine critical uplift lines of the paper's Table 1 study (METHOD §3, Fig. 5)."""
    from hyparshield.checks.uplift.study import UpliftStudy, plot_uplift_lines, run_study
    from hyparshield.plotting import save_figure

    ax = plot_uplift_lines(run_study(UpliftStudy()))
    return [save_figure(ax.figure, out_dir / "uplift_lines.png", dpi=200)]


def force_polygon_validation(out_dir: Path) -> list[Path]:
    """docs/force_polygon_validation.png: the force polygon of the validation case (METHOD §2.5, Fig. 4)."""
    from hyparshield.checks.uplift.polygon import force_polygon, plot_force_polygon
    from hyparshield.config import load_case
    from hyparshield.plotting import save_figure

    case = load_case(ROOT / "examples" / "validation.toml")
    fp = force_polygon(case.panel, case.hw, case.water.rho, case.material.rho, case.water.g)
    ax = plot_force_polygon(fp)
    return [save_figure(ax.figure, out_dir / "force_polygon_validation.png", dpi=200)]


#: figure name -> function(out_dir) returning the files it wrote
FIGURES: dict[str, Callable[[Path], list[Path]]] = {
    "uplift_lines": uplift_lines,
    "force_polygon_validation": force_polygon_validation,
}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Regenerate the figures under docs/.")
    ap.add_argument("names", nargs="*", help=f"figures to make (default: all): {', '.join(FIGURES)}")
    ap.add_argument("--out-dir", type=Path, default=DOCS, help="folder for the images (default: docs/)")
    ap.add_argument("--list", action="store_true", help="list the figures and exit")
    args = ap.parse_args(argv)
    if args.list:
        for name, fn in FIGURES.items():
            print(f"{name}: {(fn.__doc__ or '').strip()}")
        return 0
    unknown = [n for n in args.names if n not in FIGURES]
    if unknown:
        print(f"error: unknown figure(s) {', '.join(unknown)}; known: {', '.join(FIGURES)}", file=sys.stderr)
        return 2
    for name in args.names or list(FIGURES):
        for path in FIGURES[name](args.out_dir):
            print(f"{name}: wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
