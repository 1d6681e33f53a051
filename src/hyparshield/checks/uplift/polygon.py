"""The force polygon of a panel (graphic statics; METHOD §0 and §2, paper Fig. 4).

Three forces hold the panel in the xz plane: the applied resultant F of the
water and the self-weight, the vertex reaction V (vertical, through the
vertex hinge, since that hinge slides freely in x) and the base reaction B
(through the base hinge). Three non-parallel forces in equilibrium meet in
one point P and their vectors close a triangle F + V + B = 0.

The resultant comes from the exact route, :mod:`hyparshield.fluid.exact`: the
water force is the integral of the pressure over the true shield and its
tipping moment about the base hinge is the one that
:func:`~hyparshield.fluid.exact.exact_reactions` divides by db (so M = fv·ẑ · db);
the self-weight and its moment come from the exact volume integral
:func:`~hyparshield.fluid.exact.self_weight_exact`. The line of action of F
follows from F and M; the reactions follow from statics with the hinge
positions of the geometry (P23, P24).

Because B points against the water (B·x̂ < 0) and passes through the base
hinge H and P, B·ẑ ≥ 0 exactly when P lies at or below the level of H:
**uplift is suppressed when the resultant's line of action meets the vertex
vertical below the base hinge**, and the base must be held down when it
meets it above.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from hyparshield._validate import check_range
from hyparshield.errors import InputError
from hyparshield.geometry import Panel, shield_points, soffit_points

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes


@dataclass(frozen=True)
class ForcePolygon:
    """Three-force equilibrium of the panel in the xz plane (forces in N, points in m, moments in N·m).

    Vectors are (x, z). ``resultant``: water + self-weight acting on the panel;
    ``moment``: its tipping moment about the base hinge (positive toward +x,
    M = Σ (z − zH) Fx − (x − xH) Fz); ``vertex_reaction`` = (0, V),
    ``base_reaction`` = B; ``meet``: where the resultant's line meets the vertex
    vertical (None when F is vertical, i.e. without water); ``meet_base``: where
    B's line meets it (the same point in equilibrium). ``water`` and ``weight``
    are the two parts (Fx, Fz, M).
    """

    panel: dict[str, float]
    hw: float
    base_hinge: tuple[float, float]
    vertex_hinge: tuple[float, float]
    resultant: tuple[float, float]
    moment: float
    vertex_reaction: tuple[float, float]
    base_reaction: tuple[float, float]
    meet: tuple[float, float] | None
    meet_base: tuple[float, float] | None
    water: tuple[float, float, float]
    weight: tuple[float, float, float]
    db: float
    method: str = "exact"

    @property
    def uplift_suppressed(self) -> bool:
        """True when the base reaction points up or is zero (fb·ẑ ≥ 0): no hold-down needed."""
        return self.base_reaction[1] >= 0.0

    def closure(self) -> np.ndarray:
        """F + V + B (N), zero for a closed polygon."""
        return np.add(np.add(self.resultant, self.vertex_reaction), self.base_reaction)

    def resultant_line(self, z: Any) -> np.ndarray:
        """x (m) of the resultant's line of action at heights z (m) (F not horizontal)."""
        (fx, fz), (xh, zh) = self.resultant, self.base_hinge
        return xh + ((np.asarray(z, float) - zh) * fx - self.moment) / fz

    def moment_about(self, point: tuple[float, float], which: str) -> float:
        """Moment (N·m, same sign as ``moment``) of one force ("resultant", "vertex", "base") about a point."""
        if which == "resultant":
            (fx, fz), (xh, zh) = self.resultant, self.base_hinge
            # M about the point = M about H + (H − point) × F
            return self.moment + (zh - point[1]) * fx - (xh - point[0]) * fz
        at, f = {"vertex": (self.vertex_hinge, self.vertex_reaction),
                 "base": (self.base_hinge, self.base_reaction)}[which]
        return (at[1] - point[1]) * f[0] - (at[0] - point[0]) * f[1]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (N, m, N·m)."""
        return {"panel": self.panel, "hw": self.hw, "base_hinge": list(self.base_hinge),
                "vertex_hinge": list(self.vertex_hinge), "resultant": list(self.resultant), "moment": self.moment,
                "vertex_reaction": list(self.vertex_reaction), "base_reaction": list(self.base_reaction),
                "meet": None if self.meet is None else list(self.meet),
                "meet_base": None if self.meet_base is None else list(self.meet_base),
                "water": list(self.water), "weight": list(self.weight), "db": self.db,
                "uplift_suppressed": self.uplift_suppressed, "closure": self.closure().tolist(),
                "method": self.method}


def force_polygon(panel: Panel, hw: float, rho_w: float = 1000.0, rho_s: float = 2400.0,
                  g: float = 9.81) -> ForcePolygon:
    """The force polygon of ``panel`` under water height hw (m above the shield base).

    rho_w, rho_s in kg/m³ (rho_s = 0: water only), g in m/s². Raises
    ``ValueError`` when there is no load (no water and no weight).
    """
    from hyparshield.fluid.exact import exact_reactions, self_weight_exact

    check_range("water.hw", float(hw), lo=0.0, unit="m")
    check_range("water.rho", float(rho_w), lo=0.0, unit="kg/m³")
    check_range("material.rho", float(rho_s), lo=0.0, unit="kg/m³")
    check_range("water.g", float(g), lo=0.0, lo_inclusive=False, unit="m/s²")
    hyd = exact_reactions(panel, hw, rho_w, 0.0, g).hydrostatic
    wx, wz = -float(hyd.base_x), -float(hyd.base_z + hyd.vertex_z)  # water force on the panel
    mw = float(hyd.vertex_z) * panel.db  # its tipping moment about the base hinge
    vol, fvg = self_weight_exact(panel, rho_s, g)
    weight = rho_s * g * vol
    mg = fvg * panel.db
    fx, fz, m = wx, wz - weight, mw + mg
    if math.hypot(fx, fz) == 0.0:
        raise InputError(f"water.hw = {hw:g} m and a weightless panel: no load, no force polygon")
    hx, hz = panel.base_hinge_x(), 0.0
    vtx = panel.vertex_hinge()
    vx, vz = float(vtx[0]), float(vtx[2])
    d = vx - hx  # horizontal hinge distance from the geometry (equals db of P32)
    v = m / d  # moment equilibrium about H: M − d V = 0
    bx, bz = -fx, -fz - v
    meet = meet_base = None
    if abs(fx) > 1e-9 * abs(fz):
        meet = (vx, hz + (m + d * fz) / fx)  # the resultant's line at x = vx
        meet_base = (vx, hz + d * bz / bx)  # B's line through H at x = vx
    return ForcePolygon(panel.to_dict(), float(hw), (hx, hz), (vx, vz), (fx, fz), m, (0.0, v), (bx, bz),
                        meet, meet_base, (wx, wz, mw), (0.0, -weight, mg), panel.db)


# ----------------------------------------------------------------------------
# Figure
# ----------------------------------------------------------------------------


def _section(panel: Panel, n: int = 41) -> tuple[np.ndarray, np.ndarray]:
    """Spine section λ1 = 0 of the shield and the soffit, base to top: two (2n, 2) arrays of (x, z) in m."""
    lam2 = np.linspace(0.0, 1.0, n)
    out = []
    for f in (shield_points, soffit_points):
        p = np.concatenate([f(panel, 0.0, lam2, beta=1), f(panel, 0.0, lam2, beta=2)])
        out.append(p[:, [0, 2]])
    return out[0], out[1]


def _arrow(ax: Axes, tail: np.ndarray, vec: np.ndarray, color: str, lw: float = 2.2) -> None:
    ax.annotate("", xy=tuple(tail + vec), xytext=tuple(tail),
                arrowprops={"arrowstyle": "-|>", "color": color, "lw": lw, "mutation_scale": 16,
                            "shrinkA": 0, "shrinkB": 0})


def _triangle(ax: Axes, F: np.ndarray, V: np.ndarray, B: np.ndarray, colours: tuple[str, str, str]) -> None:
    """The closed force triangle F → V → B in kN on its own inset axes."""
    k = 1e-3
    pts = [np.zeros(2), F * k, (F + V) * k, (F + V + B) * k]
    turn = 1.0 if F[0] * V[1] - F[1] * V[0] >= 0.0 else -1.0  # +1: counter-clockwise, outward = right normal
    labels = []
    for a, vec, c, name in zip(pts, (F, V, B), colours, ("F", "V", "B"), strict=False):
        _arrow(ax, a, vec * k, c, lw=2.6)
        mid = a + 0.5 * vec * k
        out = turn * np.array([vec[1], -vec[0]]) / max(np.linalg.norm(vec), 1e-30)
        labels.append(ax.annotate(
            f"{name} = {np.linalg.norm(vec) / 1e3:,.0f} kN", xy=tuple(mid), xytext=tuple(8 * out),
            textcoords="offset points", fontsize=9, color=c,
            ha="left" if out[0] > 0.3 else "right" if out[0] < -0.3 else "center",
            va="bottom" if out[1] > 0.3 else "top" if out[1] < -0.3 else "center"))
    allp = np.array(pts)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    pad = 0.3 * float(np.max(hi - lo))
    ax.set_xlim(lo[0] - pad, hi[0] + pad)
    ax.set_ylim(lo[1] - pad, hi[1] + pad)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title("force triangle (kN), F + V + B = 0", fontsize=9)
    _keep_inside(ax, labels)


def _keep_inside(ax: Axes, texts: list[Any]) -> None:
    """Set the limits of an equal-aspect axes so that every annotation (offset in points) lies inside its frame.

    Each label's extent in pixels around its anchor is measured once; the scale s (px per data unit)
    is then the largest at which the box that holds the data and the labels still fits the axes'
    available width and height, found by fixed-point iteration.
    """
    fig = ax.figure
    if not hasattr(fig.canvas, "get_renderer"):  # pragma: no cover - every Agg-based canvas has one
        return
    fig.canvas.draw()  # lays out the axes (an inset's place is set at draw time) and the labels
    renderer = fig.canvas.get_renderer()
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    locator = ax.get_axes_locator()
    place = locator(ax, renderer) if locator is not None else ax.get_position(original=True)
    avail = place.transformed(fig.transFigure)  # the room the axes may take, in pixels
    spans = []  # (anchor x, anchor y, px left, right, below, above)
    for t in texts:
        e = t.get_window_extent(renderer)
        px, py = ax.transData.transform(t.xy)
        spans.append((t.xy[0], t.xy[1], px - e.x0, e.x1 - px, py - e.y0, e.y1 - py))
    pad = 4.0  # px between a label and the frame
    scale = min(avail.width / (x1 - x0), avail.height / (y1 - y0))
    lo_x, hi_x, lo_y, hi_y = x0, x1, y0, y1
    for _ in range(100):
        lo_x = min([x0, *(a - (left + pad) / scale for a, _, left, _, _, _ in spans)])
        hi_x = max([x1, *(a + (right + pad) / scale for a, _, _, right, _, _ in spans)])
        lo_y = min([y0, *(b - (below + pad) / scale for _, b, _, _, below, _ in spans)])
        hi_y = max([y1, *(b + (above + pad) / scale for _, b, _, _, _, above in spans)])
        new = min(avail.width / (hi_x - lo_x), avail.height / (hi_y - lo_y))
        if abs(new - scale) <= 1e-9 * scale:
            break
        scale = new
    ax.set_xlim(lo_x, hi_x)
    ax.set_ylim(lo_y, hi_y)


def plot_force_polygon(fp: ForcePolygon, ax: Axes | None = None) -> Axes:
    """Draw the section (λ1 = 0), the water, the three lines of action, their meeting point
    and the closed force triangle (kN), and say whether uplift is suppressed. Returns the Axes."""
    import matplotlib.pyplot as plt

    panel = Panel(**fp.panel)
    if ax is None:
        _, ax = plt.subplots(figsize=(9.0, 6.0))
    shield, soffit = _section(panel)
    (hx, hz), (vx, vz) = fp.base_hinge, fp.vertex_hinge
    top = float(max(shield[:, 1].max(), soffit[:, 1].max()))
    zw = panel.tpe * math.cos(panel.theta_star) + fp.hw
    x_left = float(shield[:, 0].min()) - 0.25 * top
    # water: the region in front of the shield below the free surface
    wet = shield[shield[:, 1] <= zw]
    if fp.hw > 0.0 and len(wet):
        edge = wet[-1] if zw >= top else np.array([np.interp(zw, shield[:, 1], shield[:, 0]), zw])
        poly = np.vstack([[x_left, shield[0, 1]], wet, edge, [x_left, min(zw, top)]])
        ax.fill(poly[:, 0], poly[:, 1], color="#cfe6f5", zorder=0, label="water")
        ax.plot([x_left, edge[0]], [min(zw, top)] * 2, color="#3a8ac2", lw=1.2, zorder=1)
    ring = np.vstack([shield, soffit[::-1]])
    ax.fill(ring[:, 0], ring[:, 1], color="0.55", ec="k", lw=1.2, zorder=2, label="panel section (λ1 = 0)")
    ax.plot(shield[:, 0], shield[:, 1], color="k", lw=1.6, zorder=2)
    ax.axhline(hz, color="0.3", lw=1.0, zorder=1)
    F, V, B = (np.array(v) for v in (fp.resultant, fp.vertex_reaction, fp.base_reaction))
    scale = 0.4 * top / max(np.linalg.norm(F), np.linalg.norm(V), np.linalg.norm(B))  # m per N
    cF, cV, cB = "#D55E00", "#0072B2", "#009E73"
    x_right = vx + 0.35 * top
    z_lo, z_hi = min(hz, 0.0) - 0.2 * top, top + 0.15 * top
    if fp.meet is not None:
        mz = fp.meet[1]
        z_lo, z_hi = min(z_lo, mz - 0.1 * top), max(z_hi, mz + 0.1 * top)
        zs = np.linspace(z_lo, z_hi, 200)
        xs = fp.resultant_line(zs)
        keep = (xs >= x_left) & (xs <= x_right)
        ax.plot(xs[keep], zs[keep], color=cF, ls="--", lw=1.3, zorder=3, label="line of action of F")
        ax.plot([vx, vx], [z_lo, z_hi], color=cV, ls="--", lw=1.3, zorder=3, label="line of V (vertical)")
        ax.plot([hx, vx + 0.15 * (vx - hx)], [hz, hz + 1.15 * (mz - hz)], color=cB, ls="--", lw=1.3, zorder=3,
                label="line of B (base hinge → meeting point)")
        ax.plot(*fp.meet, "o", ms=9, mfc="white", mec="k", mew=1.6, zorder=6, label="meeting point of the three lines")
        where = "below" if mz <= hz else "above"
        ax.annotate(f"{where} the base hinge\n→ {'no uplift' if fp.uplift_suppressed else 'uplift'}",
                    xy=fp.meet, xytext=(12, -4 if mz > hz else 4), textcoords="offset points", fontsize=8.5,
                    va="top" if mz > hz else "bottom", ha="left", zorder=8,
                    bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "0.6", "alpha": 0.9})
    # forces in the space diagram: F on its line near the panel, V into the vertex hinge, B into the base hinge
    zc = 0.5 * top
    anchor = np.array([fp.resultant_line(zc) if abs(F[1]) > 0 else vx, zc])
    _arrow(ax, anchor - 0.5 * F * scale, F * scale, cF)
    _arrow(ax, np.array([vx, vz]) - V * scale, V * scale, cV)
    _arrow(ax, np.array([hx, hz]) - B * scale, B * scale, cB)
    ax.plot([hx], [hz], marker="^", ms=11, color="k", zorder=7, ls="none", label="base hinge")
    ax.plot([vx], [vz], marker="o", ms=8, color="k", zorder=7, ls="none", label="vertex hinge")
    bz = fp.base_reaction[1]
    verdict = ("uplift suppressed (Base-Z ≥ 0)" if fp.uplift_suppressed
               else "uplift: the base must be held down (Base-Z < 0)")
    ax.set_title(f"Force polygon, hw = {fp.hw:.2f} m, θ1* = {math.degrees(panel.theta_star):.1f}°: {verdict}\n"
                 f"F = ({F[0] / 1e3:,.0f}, {F[1] / 1e3:,.0f}) kN, V = {V[1] / 1e3:,.0f} kN, "
                 f"B = ({B[0] / 1e3:,.0f}, {bz / 1e3:,.0f}) kN", fontsize=10)
    # leave the right part of the axes free for the force triangle
    width = x_right - x_left
    ax.set_xlim(x_left, x_left + 1.75 * width)
    ax.set_ylim(z_lo, z_hi)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3, fontsize=8, frameon=False)
    _triangle(ax.inset_axes((0.63, 0.06, 0.35, 0.86)), F, V, B, (cF, cV, cB))
    return ax
