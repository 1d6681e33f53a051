"""Figures of a FEM result: the deformed shape and the Mu, Mv moment maps (paper Fig. 12(c)).

Each function takes ``ax=None`` and returns the matplotlib Axes; none calls
``plt.show()``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..errors import InputError
from .result import FemResult

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes


def plot_deformed(result: FemResult, ax: Axes | None = None, scale: float | None = None) -> Axes:
    """3-D view of the shield face of the full panel, undeformed (grey) and deformed (coloured by |u|).

    ``scale`` magnifies the displacements; by default the largest one is drawn
    as 5 % of the panel length.
    """
    import matplotlib.pyplot as plt
    from matplotlib import cm, colors

    if ax is None:
        ax = plt.figure(figsize=(6.5, 5)).add_subplot(projection="3d")
    mesh = result.mesh
    X = mesh.grid(mesh.nodes)[:, :, 0]  # shield face (ni, nj, 3)
    U = mesh.grid(result.displacement)[:, :, 0]
    X = np.concatenate([X[:0:-1] * [1, -1, 1], X])  # mirror about y = 0 (full panel)
    U = np.concatenate([U[:0:-1] * [1, -1, 1], U])
    size = float(np.ptp(X.reshape(-1, 3), axis=0).max())
    umax = float(np.linalg.norm(U, axis=-1).max())
    if scale is None:
        scale = 0.05 * size / umax if umax > 0 else 1.0
    mag = np.linalg.norm(U, axis=-1)
    D = X + scale * U
    ax.plot_wireframe(X[..., 0], X[..., 1], X[..., 2], color="0.6", linewidth=0.4)
    norm = colors.Normalize(0.0, max(umax, 1e-30) * 1e3)
    ax.plot_surface(D[..., 0], D[..., 1], D[..., 2], facecolors=cm.viridis(norm(mag * 1e3)), linewidth=0,
                    shade=False)
    sm = cm.ScalarMappable(norm=norm, cmap="viridis")
    ax.figure.colorbar(sm, ax=ax, shrink=0.6, label="|u| (mm)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title(f"deformed shield (displacements × {scale:.3g}), base = {result.base}", fontsize="medium")
    ax.set_box_aspect(tuple(np.maximum(np.ptp(D.reshape(-1, 3), axis=0), 1e-3)))  # true proportions
    ax.view_init(elev=18, azim=-140)  # from the water side
    return ax


def plot_moments(result: FemResult, component: str = "mu", ax: Axes | None = None, levels: int = 15,
                 limit: float | None = None) -> Axes:
    """Contour map of Mu or Mv (kN·m/m) over the full panel in (y, s2) coordinates.

    s2 runs from the base edge (0) over the transverse spine (1) to the top edge
    (2); the support zones left out of the design moment are hatched (the colour
    scale is set by the field outside them) and the 1 m-averaged peak is marked
    ×. ``limit`` (kN·m/m) fixes the colour scale to ±limit (to compare two maps).
    Needs a moment field (layers > 1).
    """
    import matplotlib.pyplot as plt

    if component not in ("mu", "mv"):
        raise InputError(f"component = {component!r}: allowed values are mu, mv")
    mf = result.moments
    if mf is None:
        raise InputError(f"layers = {result.layers}: moment maps need at least 2 brick layers")
    if ax is None:
        _, ax = plt.subplots(figsize=(5, 5.5))
    c = result.mesh
    field = getattr(mf, component) / 1e3
    y = np.concatenate([-mf.lam1[::-1], mf.lam1]) * _half_width(c)
    F = np.concatenate([field[::-1], field], axis=0)  # (4n, 4n) over (y, s2)
    flag = np.concatenate([mf.flagged[::-1], mf.flagged], axis=0)
    lim = limit or float(np.nanmax(np.abs(np.where(flag, np.nan, F)))) or 1.0  # scale from outside the zones
    cs = ax.contourf(y, mf.s2, F.T, levels=np.linspace(-lim, lim, levels), cmap="RdBu_r", extend="both")
    ax.figure.colorbar(cs, ax=ax, label=f"M{component[1]} (kN·m/m, + = shield in tension)")
    _hatch_zones(ax, c, mf.flagged)
    pk = mf.peaks()
    py = pk[f"max_{component}_lam1"] * _half_width(c)
    ax.plot([-py, py], [pk[f"max_{component}_s2"]] * 2, "kx", ms=9, mew=2, label="1 m-averaged peak",
            clip_on=False)
    ax.set_xlim(-_half_width(c), _half_width(c))
    ax.set_ylim(0.0, 2.0)
    ax.axhline(1.0, color="k", lw=0.6, ls="--")
    ax.set_xlabel("y (m)")
    ax.set_ylabel("s2 (0 base edge, 1 spine, 2 top edge)")
    name = "Mu (across)" if component == "mu" else "Mv (up the panel)"
    ax.set_title(f"{name}: max 1 m avg {getattr(result, 'max_' + component) / 1e3:.2f} kN·m/m\n"
                 f"(hatched: support zones, left out)", fontsize="medium")
    return ax


def _hatch_zones(ax: Axes, mesh, flagged: np.ndarray) -> None:
    """Hatch every excluded stack over its whole extent (both halves), outlined in black."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Rectangle

    c = _half_width(mesh)
    y, s2 = mesh.l1 * c, mesh.s2
    rects = []
    for i, j in zip(*np.nonzero(flagged), strict=True):
        for sign in (1.0, -1.0):
            y0, y1 = sorted((sign * y[i], sign * y[i + 1]))
            rects.append(Rectangle((y0, s2[j]), y1 - y0, s2[j + 1] - s2[j]))
    ax.add_collection(PatchCollection(rects, facecolor="none", edgecolor="k", hatch="///", linewidth=0.0))


def _half_width(mesh) -> float:
    return float(mesh.nodes[:, 1].max() - mesh.nodes[:, 1].min())
