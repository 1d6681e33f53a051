"""Tables and figures of a validation study (paper Figs. 8–10)."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from hyparshield._io import write_text_atomic
from hyparshield.app.studies import COMPONENTS, StudyResult
from hyparshield.reactions import LABELS

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes

_MARKERS = {"base_x": "o", "base_z": "s", "vertex_z": "^", "half_y": "D"}
_FLAT = ("fluid", "n", "cells_per_quadrant", "bricks_per_quadrant", "layers", "base", "fluid_model", "fluid_dp",
         "fluid_delta", "fluid_fvb", *COMPONENTS, *(f"err_{k}" for k in COMPONENTS),
         *(f"err_exact_{k}" for k in COMPONENTS), "fem_runtime_s", "fluid_wall_s")


def table_rows(result: StudyResult) -> list[dict[str, Any]]:
    """Flat rows for CSV: the fields of :data:`_FLAT` plus monitor displacements ux/uy/uz of P1…P5 (m)."""
    out = []
    for r in result.rows:
        row = {k: r.get(k) for k in _FLAT}
        for name, u in sorted(r["monitor"].items()):
            for axis, v in zip("xyz", u, strict=True):
                row[f"{name}_u{axis}"] = v
        out.append(row)
    return out


def write_table(result: StudyResult, out: str | Path) -> tuple[Path, Path]:
    """Write validation.csv and validation.json into ``out`` (atomically); returns the two paths."""
    out = Path(out)
    rows = table_rows(result)
    buf = io.StringIO()
    if rows:
        w = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
    p_csv = write_text_atomic(out / "validation.csv", buf.getvalue())
    p_json = write_text_atomic(out / "validation.json", json.dumps(result.to_dict(), indent=1, default=str))
    return p_csv, p_json


def _new_ax(ax: Axes | None) -> Axes:
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(6, 4))
    return ax


def _by_fluid(result: StudyResult) -> dict[str, list[dict[str, Any]]]:
    groups: dict[str, list[dict[str, Any]]] = {}
    for r in result.rows:
        groups.setdefault(r["fluid"], []).append(r)
    return {k: sorted(v, key=lambda r: r["n"]) for k, v in groups.items()}


def plot_errors(result: StudyResult, ax: Axes | None = None, reference: str = "closed") -> Axes:
    """Fig. 8 (left): |relative error| (%) of each reaction against cells per quadrant, per fluid run."""
    ax = _new_ax(ax)
    prefix = "err_" if reference == "closed" else "err_exact_"
    styles = ["-", "--", ":", "-."]
    for i, (fluid, rows) in enumerate(_by_fluid(result).items()):
        x = [r["cells_per_quadrant"] for r in rows]
        for k in COMPONENTS:
            y = [max(abs(r[prefix + k]) * 100, 1e-6) for r in rows]
            ax.plot(x, y, styles[i % 4], marker=_MARKERS[k], label=f"{LABELS[k]} ({fluid})")
    ax.axhline(5.0, color="0.5", lw=0.8)
    ax.annotate("5 %", (1.0, 5.0), xycoords=("axes fraction", "data"), xytext=(-4, 3), textcoords="offset points",
                ha="right", va="bottom", fontsize="x-small", color="0.4")
    ax.set_yscale("log")
    ax.set_ylim(top=max(ax.get_ylim()[1], 12.0))  # the 5 % line and its label inside the axes
    ax.set_xlabel("cells per quadrant")
    ax.set_ylabel(f"|error| vs {'closed form' if reference == 'closed' else 'exact integration'} (%)")
    ax.set_title("Reactions: FEM fed by cell forces")
    # below the axes: inside, the legend covered the lines near the top
    ax.legend(fontsize="x-small", ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.15))
    ax.grid(True, which="both", alpha=0.3)
    return ax


def plot_fem_runtime(result: StudyResult, ax: Axes | None = None) -> Axes:
    """Fig. 8 (right): FEM build + solve time (s) against bricks per quadrant."""
    ax = _new_ax(ax)
    for fluid, rows in _by_fluid(result).items():
        ax.plot([r["bricks_per_quadrant"] for r in rows], [r["fem_runtime_s"] for r in rows], "o-", label=fluid)
    ax.set_xlabel("bricks per quadrant")
    ax.set_ylabel("FEM runtime (s)")
    ax.set_title("FEM runtime")
    ax.legend(fontsize="x-small")
    ax.grid(True, alpha=0.3)
    return ax


def plot_dp_study(result: StudyResult, n: int | None = None, ax: Axes | None = None) -> Axes:
    """Fig. 9: largest |error| (%) of the four reactions against dp, one line per SPH variant (δΦ, fvb),
    at ``n`` cells per side per quadrant (default: 6, or the finest run); SPH wall time on a twin axis."""
    ax = _new_ax(ax)
    sph = [r for r in result.rows if r.get("fluid_model") == "sph"]
    if not sph:
        ax.text(0.5, 0.5, "no SPH runs in this study", ha="center", va="center", transform=ax.transAxes)
        ax.set_axis_off()
        return ax
    ns = sorted({r["n"] for r in sph})
    n = n if n in ns else (6 if 6 in ns else ns[-1])
    variants: dict[tuple[float, float], list[dict[str, Any]]] = {}
    for r in sph:
        if r["n"] == n:
            variants.setdefault((r["fluid_delta"], r["fluid_fvb"]), []).append(r)
    twin = ax.twinx()
    for (delta, fvb), rows in sorted(variants.items()):
        rows = sorted(rows, key=lambda r: r["fluid_dp"])
        dp = [r["fluid_dp"] for r in rows]
        err = [max(abs(r[f"err_{k}"]) for k in COMPONENTS) * 100 for r in rows]
        line, = ax.plot(dp, err, "o-", label=f"δΦ = {delta:g}, fvb = {fvb:g}")
        twin.plot(dp, [(r["fluid_wall_s"] or np.nan) / 60 for r in rows], "x:", color=line.get_color())
    ax.set_xlabel("particle spacing dp (m)")
    ax.set_ylabel(f"largest |error| at {n * n} cells per quadrant (%)")
    twin.set_ylabel("SPH wall time (min, dotted)")
    ax.invert_xaxis()
    ax.set_title("SPH variants and resolution")
    ax.legend(fontsize="x-small")
    ax.grid(True, alpha=0.3)
    return ax


def plot_displacements(result: StudyResult, ax: Axes | None = None, fluid: str | None = None) -> Axes:
    """Fig. 10: displacement magnitude (mm) of the monitor points P1…P5 against cells per quadrant."""
    ax = _new_ax(ax)
    groups = _by_fluid(result)
    fluid = fluid if fluid in groups else next(iter(groups))
    rows = groups[fluid]
    names = sorted(rows[0]["monitor"])
    x = [r["cells_per_quadrant"] for r in rows]
    for name in names:
        ax.plot(x, [1e3 * float(np.linalg.norm(r["monitor"][name])) for r in rows], "o-", label=name)
    ax.set_xlabel("cells per quadrant")
    ax.set_ylabel("|u| (mm)")
    ax.set_title(f"Monitor-point displacements ({fluid})")
    ax.legend(fontsize="x-small")
    ax.grid(True, alpha=0.3)
    return ax


def write_figures(result: StudyResult, out: str | Path) -> list[Path]:
    """fig8_errors.png (errors + FEM runtime), fig9_variants.png, fig10_displacements.png in ``out``."""
    import matplotlib.pyplot as plt

    from hyparshield.plotting import save_figure

    out = Path(out)
    paths = []
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    plot_errors(result, a)
    plot_fem_runtime(result, b)
    paths.append(save_figure(fig, out / "fig8_errors.png"))
    fig, a = plt.subplots(figsize=(6.5, 4.5))
    plot_dp_study(result, ax=a)
    paths.append(save_figure(fig, out / "fig9_variants.png"))
    fig, a = plt.subplots(figsize=(6.5, 4.5))
    plot_displacements(result, a)
    paths.append(save_figure(fig, out / "fig10_displacements.png"))
    return paths
