"""Exact hydrostatic integration over the true shield surface (METHOD §2.4).

Each quadrant of the shield is a bilinear (hypar) patch in (λ1, λ2):
Π = P00 + λ1 a + λ2 b + λ1 λ2 d (checked against P23 in the tests), so the
true area vector ∂Π/∂λ1 × ∂Π/∂λ2 = (a + λ2 d) × (b + λ1 d) is exact. The
pressure ρw g ⟨z_w − z⟩ is integrated on that surface with the waterline
resolved: along each ruling (fixed λ1) z is linear in λ2, so the wet part
of [λ2a, λ2b] is found in closed form and integrated by Gauss–Legendre
(exact: the integrand is a polynomial there); across λ1 the integration
interval is split where the waterline meets the cell's λ2 edges, and each
smooth piece is integrated by Gauss–Legendre, which converges exponentially.

Reactions follow from statics about the base hinge (the soffit base line),
with the vertex hinge giving a vertical force only. The self-weight is the
exact volume integral of the solid (P25), an independent check of the
printed closed forms (P38–P46).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from hyparshield._validate import check_int, check_range
from hyparshield.cells import QUADRANTS, CellForces, CellGrid, cell_grid
from hyparshield.geometry import Panel, bilinear_patch
from hyparshield.reactions import ForceSet, Reactions


def _gauss(order: int) -> tuple[np.ndarray, np.ndarray]:
    x, w = np.polynomial.legendre.leggauss(order)
    return 0.5 * (x + 1.0), 0.5 * w


def _cell_integrals(panel: Panel, grid: CellGrid, hw: float, rho_g: float, x0: Any,
                    order: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Force (E, 3) in N, moment about the base hinge line (E,) in N·m and the centre of pressure
    (E, 2) in λ coordinates (the |dF|-weighted mean of (λ1, λ2); the cell centre where dry) per cell.

    The moment is the y component of (X − H) × dF with H on the base hinge;
    positive when it tips the panel toward +x (about −y, so we return −M_y).
    """
    x0 = np.asarray(x0, float)
    z_w = x0[2] + panel.tpe * math.cos(panel.theta_star) + hw  # free surface (m)
    hinge = np.array([panel.base_hinge_x(x0), 0.0, x0[2]])
    patches = [bilinear_patch(panel, b, s, "shield", x0) for s, b in QUADRANTS]
    stack = lambda attr: np.stack([getattr(p, attr) for p in patches])[grid.quadrant]  # noqa: E731
    p00, a, b, d = stack("p00"), stack("a"), stack("b"), stack("d")
    orient = np.array([p.orient for p in patches])[grid.quadrant]
    l1a, l1b = grid.lam1[:, 0], grid.lam1[:, 1]
    l2a, l2b = grid.lam2[:, 0], grid.lam2[:, 1]
    Z0, Za, Zb, Zd = p00[:, 2], a[:, 2], b[:, 2], d[:, 2]
    # λ1 where the waterline crosses the cell's λ2 = l2a and λ2 = l2b edges (z is linear in λ1 there)
    breaks = [l1a, l1b]
    for l2 in (l2a, l2b):
        den = Za + l2 * Zd
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            t = np.where(np.abs(den) > 0, (z_w - Z0 - l2 * Zb) / np.where(den != 0, den, 1.0), l1a)
        breaks.append(np.clip(np.nan_to_num(t, nan=l1a), l1a, l1b))
    bk = np.sort(np.stack(breaks, axis=1), axis=1)  # (E, 4)
    g, w = _gauss(order)
    lo, width = bk[:, :-1, None], np.diff(bk, axis=1)[:, :, None]
    L1 = (lo + width * g).reshape(len(bk), -1)  # (E, 3·order)
    W1 = (width * w).reshape(len(bk), -1)
    zs = Zb[:, None] + L1 * Zd[:, None]
    z0 = Z0[:, None] + L1 * Za[:, None]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        t = (z_w - z0) / np.where(zs != 0, zs, 1.0)
    A2, B2 = l2a[:, None], l2b[:, None]
    wet_all = z0 + np.where(zs > 0, A2, B2) * zs < z_w  # flat case via the lower/upper edge
    lo2 = np.where(zs > 0, A2, np.where(zs < 0, np.clip(t, A2, B2), np.where(wet_all, A2, B2)))
    hi2 = np.where(zs > 0, np.clip(t, A2, B2), np.where(zs < 0, B2, np.where(wet_all, B2, A2)))
    lo2, hi2 = np.broadcast_to(lo2, L1.shape), np.broadcast_to(hi2, L1.shape)
    g2, w2 = _gauss(max(3, order // 2))
    L2 = lo2[..., None] + (hi2 - lo2)[..., None] * g2  # (E, 3·order, order2)
    W = W1[..., None] * (hi2 - lo2)[..., None] * w2
    L1b = np.broadcast_to(L1[..., None], L2.shape)
    e = (slice(None), None, None)
    X = p00[e] + L1b[..., None] * a[e] + L2[..., None] * b[e] + (L1b * L2)[..., None] * d[e]
    dA = np.cross(a[e] + L2[..., None] * d[e], b[e] + L1b[..., None] * d[e]) * orient[:, None, None, None]
    p = rho_g * np.maximum(z_w - X[..., 2], 0.0)
    dF = (W * p)[..., None] * dA
    F = dF.sum(axis=(1, 2))
    R = X - hinge
    moment = (R[..., 2] * dF[..., 0] - R[..., 0] * dF[..., 2]).sum(axis=(1, 2))
    wt = np.linalg.norm(dF, axis=-1)
    tot = wt.sum(axis=(1, 2))
    centre = np.stack([grid.lam1.mean(axis=1), grid.lam2.mean(axis=1)], axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        cp = np.stack([(wt * L1b).sum(axis=(1, 2)), (wt * L2).sum(axis=(1, 2))], axis=1) / tot[:, None]
    cp = np.where((tot > 0)[:, None], cp, centre)
    return F, moment, cp


def exact_cell_forces(panel: Panel, hw: float, n: int, rho_w: float = 1000.0, g: float = 9.81,
                      x0: Any = (0.0, 0.0, 0.0), order: int = 8) -> CellForces:
    """Exact hydrostatic force (N) on each of the n × n cells per quadrant, for water height hw (m).

    ``x0`` offsets the corner coordinates (m); ``order`` is the Gauss order per
    smooth piece of each cell in λ1.
    """
    check_range("water.hw", float(hw), lo=0.0, unit="m")
    check_range("water.rho", float(rho_w), lo=0.0, unit="kg/m³")
    check_range("water.g", float(g), lo=0.0, lo_inclusive=False, unit="m/s²")
    order = check_int("order", order, lo=2, hi=64)
    grid = cell_grid(panel, n, x0)
    F, _, cp = _cell_integrals(panel, grid, float(hw), rho_w * g, x0, order)
    return CellForces(grid, F, "exact", panel.to_dict(), tuple(float(v) for v in np.asarray(x0, float)),
                      {"hw": float(hw), "rho_w": float(rho_w), "g": float(g), "order": order}, lam_point=cp)


def self_weight_exact(panel: Panel, rho_s: float = 2400.0, g: float = 9.81, order: int = 4) -> tuple[float, float]:
    """Volume (m³) and vertex reaction of the self-weight (N) by exact integration of the solid (P25).

    The solid Ω = Πk + λ3(Πm − Πk) is polynomial in (λ1, λ2, λ3) in each
    quadrant, so Gauss–Legendre of ``order`` ≥ 4 is exact.
    """
    gx, gw = _gauss(order)
    L1, L2, L3 = np.meshgrid(gx, gx, gx, indexing="ij")
    W = gw[:, None, None] * gw[None, :, None] * gw[None, None, :]
    hinge_x = panel.base_hinge_x()
    vol = mom = 0.0
    for beta in (1, 2):
        k = bilinear_patch(panel, beta, 1, "shield")
        m = bilinear_patch(panel, beta, 1, "soffit")
        l1, l2, l3 = L1[..., None], L2[..., None], L3[..., None]
        dk1, dm1 = k.a + l2 * k.d, m.a + l2 * m.d
        dk2, dm2 = k.b + l1 * k.d, m.b + l1 * m.d
        j1 = dk1 + l3 * (dm1 - dk1)
        j2 = dk2 + l3 * (dm2 - dk2)
        j3 = m.point(L1, L2) - k.point(L1, L2)
        det = np.abs(np.einsum("...i,...i->...", j3, np.cross(j1, j2)))
        x = (k.point(L1, L2) + L3[..., None] * j3)[..., 0]
        vol += float((W * det).sum())
        mom += float((W * det * (x - hinge_x)).sum())
    vol, mom = 2.0 * vol, 2.0 * mom  # both halves
    return vol, rho_s * g * mom / panel.db


def exact_reactions(panel: Panel, hw: float, rho_w: float = 1000.0, rho_s: float = 2400.0, g: float = 9.81,
                    n: int = 1, order: int = 16) -> Reactions:
    """Reactions (N) of the full panel by exact integration (method "exact").

    Hydrostatic part: the pressure integrated over the true shield (any hw ≥ 0,
    also above the panel top), statics about the base hinge. Self-weight part:
    the exact solid volume integral. ``n`` cells per quadrant and Gauss
    ``order`` set the quadrature (defaults converge to ~1e-12).
    """
    check_range("water.hw", float(hw), lo=0.0, unit="m")
    check_range("material.rho", float(rho_s), lo=0.0, unit="kg/m³")
    cf = exact_cell_forces(panel, hw, n, rho_w, g, order=order)
    _, moment, _ = _cell_integrals(panel, cf.grid, float(hw), rho_w * g, (0.0, 0.0, 0.0), cf.settings["order"])
    return reactions_from_loads(panel, cf.force, moment.sum(), cf.half_total(1)[1], hw, rho_s, g)


def reactions_from_loads(panel: Panel, forces: np.ndarray, moment: float, half_y: float, hw: float,
                         rho_s: float, g: float, method: str = "exact") -> Reactions:
    """Support reactions from applied loads by statics (N): cell forces (E, 3), their tipping
    moment about the base hinge (N·m, positive toward +x), the half-panel y force."""
    F = np.asarray(forces).sum(axis=0)
    fv = moment / panel.db
    water = ForceSet(base_x=-float(F[0]), base_z=-float(F[2]) - fv, vertex_z=fv, half_y=float(half_y))
    vol, fvg = self_weight_exact(panel, rho_s, g)
    fg = rho_s * g * vol
    sw = ForceSet(base_x=0.0, base_z=fg - fvg, vertex_z=fvg, half_y=0.0)
    return Reactions.from_parts(water, sw, float(hw), method)
