"""The figure of the critical uplift lines (METHOD §3; paper Table 1, Fig. 5), issue 38.

Each line's legend entry says where its uplift can occur and why the line is a dot,
stops or is missing (:func:`hyparshield.checks.uplift.study.line_notes`: no root in the
r range studied); the legend says what the markers are; Candela's label is written
where it covers no marker or line.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from hyparshield.checks.uplift.study import CANDELA_MIN_R_OVER_A, line_notes

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes

    from hyparshield.checks.uplift.study import UpliftLines


_COLOURS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9")  # Okabe–Ito, print-safe
_MARKERS = ("o", "s", "^", "D", "v", "P")
_STYLES = ("-", "--", ":", "-.")


def _drawn_points(ax: Axes, per_segment: int = 24) -> np.ndarray:
    """Display coordinates (px) of every plotted line's vertices and of points along its segments."""
    out = [np.zeros((0, 2))]
    for ln in ax.get_lines():
        xy = np.asarray(ln.get_xydata(), float)
        if len(xy) == 0 or ln.get_gid() == "candela-line":
            continue
        t = np.linspace(0.0, 1.0, per_segment, endpoint=False)[:, None, None]
        seg = (xy[None, :-1] * (1.0 - t) + xy[None, 1:] * t).reshape(-1, 2) if len(xy) > 1 else xy[:0]
        pts = np.vstack([xy, seg])
        out.append(ax.transData.transform(pts[np.isfinite(pts).all(axis=1)]))
    return np.vstack(out)


def _covers(bbox: Any, pts: np.ndarray, pad_px: float) -> bool:
    """True if the display-space ``bbox`` grown by ``pad_px`` (px) covers one of ``pts`` (px)."""
    return bool(((pts[:, 0] >= bbox.x0 - pad_px) & (pts[:, 0] <= bbox.x1 + pad_px)
                 & (pts[:, 1] >= bbox.y0 - pad_px) & (pts[:, 1] <= bbox.y1 + pad_px)).any())


def _place_candela_label(ax: Axes, x: float, text: str) -> None:
    """Write ``text`` along the vertical line at r/A = x (1/m) where it covers no marker or line.

    Tries both sides of the line at the top, the bottom and in between; where
    every place is taken the label is left to the legend alone.
    """
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()  # type: ignore[attr-defined]
    pts = _drawn_points(ax)
    pad = 3.5 * fig.dpi / 72.0  # the markers' radius (4.5 pt across) and a little air, in px
    for y, va in ((0.98, "top"), (0.02, "bottom"), (0.5, "center"), (0.65, "center"), (0.35, "center")):
        for ha in ("right", "left"):
            t = ax.text(x, y, f" {text} " if ha == "left" else f"{text} ", transform=ax.get_xaxis_transform(),
                        ha=ha, va=va, rotation=90, fontsize=8.5, color="0.2", gid="candela-label")
            if not _covers(t.get_window_extent(renderer), pts, pad):
                return
            t.remove()


def plot_uplift_lines(lines: UpliftLines, ax: Axes | None = None, candela: float = CANDELA_MIN_R_OVER_A) -> Axes:
    """All critical uplift lines in one figure (x: r/A in 1/m, y: b1/b2); colour = θ1*, style = hw/h*.

    The legend has an entry per line with :func:`line_notes` (the b1/b2 where
    uplift can occur, and why a line is a dot, stops or is missing: no root in the
    study's r range), says what the markers are, and names Candela's recommended
    minimum r/A (1/m), which is also written along its line where that covers no
    point. Returns the Axes.
    """
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    if ax is None:
        _, ax = plt.subplots(figsize=(8.0, 6.2))
    st = lines.study
    handles = []
    for ln in lines.lines:
        i, j = st.theta_deg.index(ln.theta_deg), st.hw_ratio.index(ln.hw_ratio)
        x, y = ln.arrays()
        style = {"color": _COLOURS[i % 6], "ls": _STYLES[j % 4], "marker": _MARKERS[i % 6], "ms": 4.5, "lw": 1.8,
                 "mfc": "white" if j % 2 else _COLOURS[i % 6]}
        ax.plot(x, y, **style)
        missing = " (no line)" if np.isnan(x).all() else ""
        label = "\n".join([f"θ1* = {ln.theta_deg:g}°, hw = {ln.hw_ratio:g} h*{missing}",
                           *(f"   {n}" for n in line_notes(ln, st))])
        handles.append(Line2D([], [], label=label, **style))
    ax.axvline(candela, color="0.25", lw=1.2, ls=(0, (6, 2, 1, 2)), gid="candela-line")
    r_a = st.r_over_area
    ax.set_xlim(-0.015 * float(r_a[-1]), float(r_a[-1]) * 1.02)  # a root at r = 0 shows whole
    q = st.b1_b2
    ax.set_ylim(float(q.min()) - 0.05 * np.ptp(q), float(q.max()) + 0.05 * np.ptp(q))
    ax.set_xlabel("rise-to-area ratio r/A (1/m)", fontsize=11)
    ax.set_ylabel("span ratio b1/b2 (–)", fontsize=11)
    ax.set_title(f"Critical uplift lines (fb·z = 0), A = {st.area:g} m², b1 + b2 = {st.length:g} m", fontsize=11)
    ax.grid(True, color="0.88", lw=0.6)
    ax.tick_params(labelsize=10)
    candela_text = f"Candela's minimum r/A = {candela:g} 1/m"
    _place_candela_label(ax, candela, candela_text)
    filled = [f"{v:g}" for j, v in enumerate(st.hw_ratio) if j % 2 == 0]
    hollow = [f"{v:g}" for j, v in enumerate(st.hw_ratio) if j % 2]
    handles.append(Line2D([], [], color="0.3", ls="none", marker="o", ms=4.5,
                          label=f"filled marker: hw = {', '.join(filled)} h*"))
    if hollow:
        handles.append(Line2D([], [], color="0.3", ls="none", marker="o", ms=4.5, mfc="white",
                              label=f"hollow marker: hw = {', '.join(hollow)} h*"))
    handles.append(Line2D([], [], color="0.25", lw=1.2, ls=(0, (6, 2, 1, 2)), label=candela_text))
    sides = {ln.uplift_free_side for ln in lines.lines} - {None}
    side = "uplift left of it, none right" if sides == {"right"} else "uplift side: see uplift_free_side"
    title = (f"line: fb·z = 0; {side}\nmarkers: its roots at the study's b1/b2 (shape: θ1*)\n"
             f"no root: fb·z has one sign over the whole r range\n   studied, r/A = {r_a[0]:.3g}–{r_a[-1]:.3g} 1/m")
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False,
              title=title, title_fontsize=8, alignment="left", labelspacing=0.45)
    return ax
