"""Closed-form support reactions of the paper (METHOD §2.1–§2.3; Appendix II, III).

Every double integral over (λ1, λ2) is the midpoint rule (P31) with M × N
points. The functions broadcast over any number of geometries and water
heights at once: pass arrays for any of b1, b2, c, r, h, tpv, tpe, hw and get
a :class:`~hyparshield.reactions.Reactions` whose fields have the broadcast
shape. Every λ2 sum is taken in closed form on the midpoint grid (the
clipped pressure is linear in λ2 along each ruling), so the cost is O(M) per
geometry and water height while the result is the M × N midpoint rule.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from hyparshield.geometry import Panel, midpoints, theta_star
from hyparshield.reactions import ForceSet, Reactions

ArrayLike = Any


def col(a: np.ndarray) -> np.ndarray:
    """A flat array of geometries as a column, to broadcast against λ1."""
    return a[:, None]

def _pressure_moments_dense(a0: np.ndarray, slope: np.ndarray, lam2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Midpoint sums (1/N)Σ⟨a0 − slope·λ2n⟩ and (1/N)Σ λ2n⟨…⟩ on the full grid (reference form)."""
    p = np.subtract(a0[..., None], slope[..., None] * lam2)
    np.maximum(p, 0.0, out=p)
    n = lam2.size
    return p.sum(axis=-1) / n, (p @ lam2) / n


def _pressure_moments(a0: np.ndarray, slope: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The same midpoint sums as :func:`_pressure_moments_dense`, in O(1) per λ1 point.

    ⟨a0 − s λ2⟩ is positive on a contiguous run of midpoints n ∈ [K1, K2), so
    the sums follow from the prefix sums Σ_{n<K} 1 = K, Σ λn = K²/(2N) and
    Σ λn² = (4K³ − K)/(12N²) of λn = (2n + 1)/(2N). The result is the
    midpoint rule of (P31) itself (equal to the dense sum to rounding), at a
    cost independent of N: the sweeps over thousands of geometries rely on it.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        x = np.where(slope != 0.0, a0 * n / np.where(slope != 0.0, slope, 1.0) - 0.5, 0.0)
    pos, neg = slope > 0.0, slope < 0.0
    k_cross_hi = np.clip(np.ceil(x), 0, n)  # s > 0: wet for n < x
    k_cross_lo = np.clip(np.floor(x) + 1.0, 0, n)  # s < 0: wet for n > x
    flat_wet = a0 > 0.0
    k1 = np.where(neg, k_cross_lo, 0.0)
    k2 = np.where(pos, k_cross_hi, np.where(neg, float(n), np.where(flat_wet, float(n), 0.0)))

    def s0(k: np.ndarray) -> np.ndarray:
        return k

    def s1(k: np.ndarray) -> np.ndarray:
        return k * k / (2.0 * n)

    def s2(k: np.ndarray) -> np.ndarray:
        return (4.0 * k**3 - k) / (12.0 * n * n)

    c0, c1, c2 = s0(k2) - s0(k1), s1(k2) - s1(k1), s2(k2) - s2(k1)
    return (a0 * c0 - slope * c1) / n, (a0 * c1 - slope * c2) / n


@dataclass(frozen=True)
class _Trig:
    """λ1-dependent lengths and the products kβ sin θβ, kβ cos θβ, ... (m), without trig calls.

    With rl = r{λ1}, ql = r{λ1} + Δtp{λ1}: k1 sin θ1 = b1 sin θ1* − rl cos θ1*,
    k1 cos θ1 = b1 cos θ1* + rl sin θ1*, k2 sin θ2 = b2 sin θ1* + rl cos θ1*,
    k2 cos θ2 = b2 cos θ1* − rl sin θ1*, and likewise for mβ, ϕβ with ql (P19–P20).
    """

    rl: np.ndarray
    ql: np.ndarray
    k1: np.ndarray
    k2: np.ndarray
    m1: np.ndarray
    m2: np.ndarray
    k1s: np.ndarray
    k1c: np.ndarray
    k2s: np.ndarray
    k2c: np.ndarray
    m1s: np.ndarray
    m2s: np.ndarray


def _trig(b1, b2, r, tpv, tpe, th, lam1) -> _Trig:
    b1, b2, sin_t, cos_t = col(b1), col(b2), col(np.sin(th)), col(np.cos(th))
    one_l1 = 1.0 - lam1[None, :]
    rl = col(r) * one_l1
    ql = rl + col(tpv - tpe) * one_l1
    return _Trig(rl, ql, np.hypot(b1, rl), np.hypot(b2, rl), np.hypot(b1, ql), np.hypot(b2, ql),
                 b1 * sin_t - rl * cos_t, b1 * cos_t + rl * sin_t,
                 b2 * sin_t + rl * cos_t, b2 * cos_t - rl * sin_t,
                 b1 * sin_t - ql * cos_t, b2 * sin_t + ql * cos_t)


def _hydrostatic(t: _Trig, b1, b2, c, r, h, tpv, tpe, th, db, hw, rho_g, lam1, lam2,
                 dense: bool = False) -> dict[str, np.ndarray]:
    """Hydrostatic part (P26–P37) for flat arrays of geometries (shape (n,)); forces in N."""

    def moments(a0, slope):
        if dense:
            return _pressure_moments_dense(a0, slope, lam2)
        return _pressure_moments(a0, slope, lam2.size)

    hv = (col(tpv - tpe) + col(r) * lam1) * col(np.cos(th)) + col(h)  # (P27)
    hw_col = np.broadcast_to(col(hw), t.k1.shape)
    # (P26): p1 = ρg⟨hw − k1 λ2 sin θ1⟩, p2 = ρg⟨hw − (hv + k2 λ2 sin θ2)⟩, summed over λ2
    p0_1, p1_1 = moments(hw_col, t.k1s)
    p0_2, p1_2 = moments(hw_col - hv, t.k2s)
    # lever arms (P30) from the base hinge along each segment:
    # d1 = k1 λ2 − tpe sin α1, d2 = k2 λ2 + k1 cos θ + tpe sin(θ − α1), with sin α1 = rl/k1,
    # cos θ = cos(α1 + α2) = (b1 b2 − rl²)/(k1 k2) and sin(θ − α1) = sin α2 = rl/k2
    off1 = -col(tpe) * t.rl / t.k1
    with np.errstate(invalid="ignore", divide="ignore"):
        off2 = np.where(t.k2 > 0, (col(b1) * col(b2) - t.rl**2) / t.k2 + col(tpe) * t.rl / t.k2, 0.0)
    moment = (t.k1 * (t.k1 * p1_1 + off1 * p0_1) + t.k2 * (t.k2 * p1_2 + off2 * p0_2)).mean(axis=-1)
    two_c_rg = 2.0 * c * rho_g
    return {
        "vertex": two_c_rg * moment / db,  # (P29)
        "fx": two_c_rg * (p0_1 * t.k1s + p0_2 * t.k2s).mean(axis=-1),  # (P33)
        "fz": two_c_rg * (p0_1 * t.k1c + p0_2 * t.k2c).mean(axis=-1),
        # (P36, P37): r{λ2}β = r λ2 (β = 1), r (1 − λ2) (β = 2)
        "half_y": rho_g * r * (b1 * p1_1.mean(axis=-1) + b2 * (p0_2 - p1_2).mean(axis=-1)),
    }


def _self_weight(t: _Trig, b1, b2, c, r, h, tpv, tpe, th, db, rho_g_s, lam1, lam2) -> np.ndarray:
    """Vertex reaction of the self-weight (P38–P44), in N, for flat arrays of geometries.

    Uses the paper's printed forms: sβ with tpe/2 inside (P41) and hβ with
    tpt/2 (P42), and ηβ = asin(hβ/sβ) so that sβ cos ηβ = sqrt(sβ² − hβ²) ≥ 0,
    so that the published numbers are reproduced (the difference from the
    exact mid-surface is below 0.2 %; :mod:`hyparshield.fluid.exact` integrates the
    true solid as the independent check).
    """
    dtp = col(tpv - tpe)
    one_l1 = 1.0 - lam1[None, :]
    tpt = col(tpv) - dtp * lam1  # (P38)
    cos_t, sin_t = col(np.cos(th)), col(np.sin(th))
    mid = t.rl + (dtp * one_l1 + col(tpe)) / 2.0
    s1sq, s2sq = col(b1) ** 2 + mid**2, col(b2) ** 2 + mid**2  # (P41)
    h1 = t.m1s + tpt / 2.0 * cos_t  # (P42), β = 1: m1 sin ϕ1 + tpt/2 cos θ1*
    h2 = t.m2s - tpt / 2.0 * cos_t  # β = 2
    c1 = np.sqrt(np.maximum(s1sq - h1**2, 0.0))  # s1 cos η1 (P40)
    c2 = np.sqrt(np.maximum(s2sq - h2**2, 0.0))
    # midpoint moments of λ2 (the integrands are polynomials in λ2)
    mu0, mu1, mu2 = 1.0, lam2.mean(), (lam2**2).mean()
    g = dtp * one_l1  # Δtp{λ1}
    e_off = -col(tpe) / 2.0 * sin_t  # (P43) constant part
    # β = 1: tp = λ2 g + tpe,  e = s1 λ2 cos η1 + e_off
    i1 = (g * mu2 + col(tpe) * mu1) * c1 + (g * mu1 + col(tpe) * mu0) * e_off
    # β = 2: tp = tpt − λ2 g,  e = s2 λ2 cos η2 + s1 cos η1 + e_off
    i2 = (tpt * mu1 - g * mu2) * c2 + (tpt * mu0 - g * mu1) * (c1 + e_off)
    integral = (col(b1) * i1 + col(b2) * i2).mean(axis=-1)
    return 2.0 * c * rho_g_s * integral / db  # (P44)


def closed_form(b1: ArrayLike, b2: ArrayLike, c: ArrayLike, r: ArrayLike, h: ArrayLike,
                tpv: ArrayLike = 0.0, tpe: ArrayLike = 0.0, hw: ArrayLike = 0.0, rho_w: ArrayLike = 1000.0,
                rho_s: ArrayLike = 2400.0, g: ArrayLike = 9.81, M: int = 100, N: int = 100,
                dense: bool = False) -> Reactions:
    """Closed-form reactions (N) for any broadcastable arrays of geometries and water heights.

    Lengths in m (hw above the shield base), densities in kg/m³, g in m/s².
    Inputs are not validated here beyond shape, so that sweeps stay fast: use
    :func:`reactions` for one validated :class:`Panel`, or validate the grid
    before the call (as :class:`hyparshield.checks.uplift.study.UpliftStudy` does). Set
    rho_s = 0 for the hydrostatic part only. ``dense=True`` evaluates the clipped pressure on
    the full M × N grid instead of the equivalent O(M) prefix-sum form
    (a reference for tests).
    """
    lam1, lam2 = midpoints(M), midpoints(N)
    arrs = np.broadcast_arrays(*(np.asarray(v, float) for v in (b1, b2, c, r, h, tpv, tpe, hw, rho_w, rho_s, g)))
    shape = arrs[0].shape
    fb1, fb2, fc, fr, fh, ftpv, ftpe, fhw, frw, frs, fg = (np.ravel(v) for v in arrs)
    th = theta_star(fb1, fr, fh, ftpv, ftpe)
    db = np.sqrt(fb1**2 + (fr + ftpv - ftpe) ** 2 - fh**2)  # (P32)
    t = _trig(fb1, fb2, fr, ftpv, ftpe, th, lam1)
    geo = (fb1, fb2, fc, fr, fh, ftpv, ftpe, th, db)
    w = _hydrostatic(t, *geo, fhw, frw * fg, lam1, lam2, dense)
    vg = _self_weight(t, *geo, frs * fg, lam1, lam2)
    weight = fc * (ftpv + 3.0 * ftpe) * (fb1 + fb2) / 2.0 * frs * fg  # (P46)

    def shaped(v: np.ndarray) -> Any:
        v = v.reshape(shape)
        return float(v) if v.ndim == 0 else v

    water = ForceSet(base_x=shaped(-w["fx"]), base_z=shaped(w["fz"] - w["vertex"]),
                     vertex_z=shaped(w["vertex"]), half_y=shaped(w["half_y"]))
    zero = shaped(np.zeros_like(vg))
    sw = ForceSet(base_x=zero, base_z=shaped(weight - vg), vertex_z=shaped(vg), half_y=zero)  # (P45)
    return Reactions.from_parts(water, sw, shaped(fhw), "analytic")


def reactions(panel: Panel, hw: float, rho_w: float = 1000.0, rho_s: float = 2400.0, g: float = 9.81,
              M: int = 100, N: int = 100) -> Reactions:
    """Closed-form reactions (N) of one validated panel under water height hw (m) (METHOD §2)."""
    from hyparshield._validate import check_range

    check_range("water.hw", float(hw), lo=0.0, unit="m")
    check_range("water.rho", float(rho_w), lo=0.0, unit="kg/m³")
    check_range("material.rho", float(rho_s), lo=0.0, unit="kg/m³")
    check_range("water.g", float(g), lo=0.0, lo_inclusive=False, unit="m/s²")
    p = panel
    return closed_form(p.b1, p.b2, p.c, p.r, p.h, p.tpv, p.tpe, hw, rho_w, rho_s, g, M, N)
