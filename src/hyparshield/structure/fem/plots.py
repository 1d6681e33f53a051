"""Figures of a FEM result: the deformed shape and the Mu, Mv moment maps (paper Fig. 12(c)).

Each function takes ``ax=None`` and returns the matplotlib Axes; none calls
``plt.show()``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from hyparshield.errors import InputError
from hyparshield.structure.fem.result import FemResult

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
    from matplotlib.ticker import MaxNLocator

    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # a short axis (x: 3.5 m) would print its ticks over each other
        axis.set_major_locator(MaxNLocator(4))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.zaxis.set_rotate_label(False)  # matplotlib turns the z label upside down in this view
    ax.set_zlabel("z (m)", rotation=90)
    ax.set_title(f"deformed shield (displacements × {scale:.3g}), base = {result.base}", fontsize="medium")
    ax.set_box_aspect(tuple(np.maximum(np.ptp(D.reshape(-1, 3), axis=0), 1e-3)))  # true proportions
    ax.view_init(elev=18, azim=-140)  # from the water side
    return ax


def spine_distance(mesh, s2: np.ndarray) -> np.ndarray:
    """Distance (m) along the mid-surface spine (λ1 = 0) from the base edge to the points ``s2`` ∈ [0, 2]."""
    G = mesh.grid(mesh.nodes)
    spine = 0.5 * (G[0, :, 0] + G[0, :, -1])  # (nj, 3) mid-surface points on the spine's node lines
    d = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(spine, axis=0), axis=1))])
    return np.interp(np.asarray(s2, float), mesh.s2, d)


def plot_moments(result: FemResult, component: str = "mu", ax: Axes | None = None, levels: int = 15,
                 limit: float | None = None, capacity: float | None = None) -> Axes:
    """Contour map of Mu or Mv (kN·m/m) over the full panel, in metres: y across, the distance up the spine.

    The vertical axis is the distance along the mid-surface spine from the base
    edge (the dashed line is the transverse spine, s2 = 1, the top edge is s2 = 2);
    the support zones left out of the design moment are hatched (the colour scale
    is set by the field outside them) and the 1 m-averaged peak is marked ×.
    ``limit`` (kN·m/m) fixes the colour scale to ±limit (to compare two maps);
    ``capacity`` (N·m/m) draws the contour |M| = capacity (solid black) where the
    field reaches it and names it in the legend. Needs a moment field (layers > 1).
    """
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    if component not in ("mu", "mv"):
        raise InputError(f"component = {component!r}: allowed values are mu, mv")
    mf = result.moments
    if mf is None:
        raise InputError(f"layers = {result.layers}: moment maps need at least 2 brick layers")
    if ax is None:
        _, ax = plt.subplots(figsize=(5.2, 5.8))
    c = result.mesh
    field = getattr(mf, component) / 1e3
    y = np.concatenate([-mf.lam1[::-1], mf.lam1]) * _half_width(c)
    v = spine_distance(c, mf.s2)
    F = np.concatenate([field[::-1], field], axis=0)  # (4n, 4n) over (y, s2)
    flag = np.concatenate([mf.flagged[::-1], mf.flagged], axis=0)
    lim = limit or float(np.nanmax(np.abs(np.where(flag, np.nan, F)))) or 1.0  # scale from outside the zones
    cs = ax.contourf(y, v, F.T, levels=np.linspace(-lim, lim, levels), cmap="RdBu_r", extend="both")
    ax.figure.colorbar(cs, ax=ax, label=f"M{component[1]} (kN·m/m, + = shield in tension)")
    _hatch_zones(ax, c, mf.flagged)
    pk = mf.peaks()
    py = pk[f"max_{component}_lam1"] * _half_width(c)
    handles = [Line2D([], [], color="k", marker="x", ls="none", ms=8, mew=2, label="1 m-averaged peak")]
    ax.plot([-py, py], [float(spine_distance(c, pk[f"max_{component}_s2"]))] * 2, "kx", ms=9, mew=2,
            clip_on=False)
    if capacity is not None:
        cap = float(capacity) / 1e3
        outside = np.abs(np.where(flag, np.nan, F))  # the design field: the support zones left out
        reached = float(np.nanmax(outside)) >= cap
        if reached:
            ax.contour(y, v, outside.T, levels=[cap], colors="k", linewidths=1.4)
        handles.append(Line2D([], [], color="k", lw=1.4, label=f"|M| = capacity {cap:.2f} kN·m/m"
                              + ("" if reached else " (not reached)")))
    top = float(spine_distance(c, 2.0))
    ax.set_xlim(-_half_width(c), _half_width(c))
    ax.set_ylim(0.0, top)
    ax.axhline(float(spine_distance(c, 1.0)), color="k", lw=0.6, ls="--")
    ax.set_xlabel("y (m)")
    ax.set_ylabel("distance up the spine from the base edge (m); dashed: transverse spine")
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2, fontsize="small",
              frameon=False)
    name = "Mu (across)" if component == "mu" else "Mv (up the panel)"
    ax.set_title(f"{name}: max 1 m avg {getattr(result, 'max_' + component) / 1e3:.2f} kN·m/m\n"
                 f"(hatched: support zones, left out)", fontsize="medium")
    return ax


def _hatch_zones(ax: Axes, mesh, flagged: np.ndarray) -> None:
    """Hatch every excluded stack over its whole extent (both halves), outlined in black."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Rectangle

    c = _half_width(mesh)
    y, v = mesh.l1 * c, spine_distance(mesh, mesh.s2)
    rects = []
    for i, j in zip(*np.nonzero(flagged), strict=True):
        for sign in (1.0, -1.0):
            y0, y1 = sorted((sign * y[i], sign * y[i + 1]))
            rects.append(Rectangle((y0, v[j]), y1 - y0, v[j + 1] - v[j]))
    ax.add_collection(PatchCollection(rects, facecolor="none", edgecolor="k", hatch="///", linewidth=0.0))


def _half_width(mesh) -> float:
    return float(mesh.nodes[:, 1].max() - mesh.nodes[:, 1].min())
