"""The validation tank of METHOD §4.2 with the panel at its end: the set-up the tank scenario runs and the panel
flume builds on (its front wall made a paddle). The lattice, the walls and the physics are :mod:`.lattice`'s.

The tank is the box [0, Lx] × [−W/2, W/2] × [0, Lz] (inner faces, m); walls and
floor are three layers of boundary particles beyond those faces (DualSPHysics'
convention: boundary particles sit dp/2 outside the face and the fluid
lattice starts dp/2 inside it, so the faces lie half-way). Every particle,
fluid, wall or panel, stands on that one lattice of spacing dp, as
DualSPHysics' GenCase lays a case out: the panel's boundary particles are the
lattice points on and behind the shield (P23, offset x0), to a depth of at
least 2hs along its normal, so no fluid passes; the water is the lattice
points in front of it up to the still-water level. No two particles start
closer than dp. Fluid and boundary start from hydrostatic density and
pressure.

The free surface lies exactly hw above the shield base at every dp: the water
fills whole lattice layers from the floor (its surface is nz·dp with nz =
ceil(hw/dp), the top layer dp/2 below it), and the panel is set so that the
shield base stands zb = nz·dp − hw above the floor face (``Tank.panel_shift``
from x0; 0 ≤ zb < dp, and zb = 0 whenever dp divides hw). Lattice points
under the shield base that are neither water nor panel become wall particles
(a plinth whose face is the shield's plane continued), so no gap opens under
the panel. The loads on the shield depend on the depth below the free surface,
which is exact.

The corner at the shield's base: where the base stands on the floor face
(zb = 0), the floor particles behind the shield's plane are force bins as well
as the panel's own, and their horizontal force is the shield's
(:mod:`hyparshield.fluid.sph.loads.forces`). On a plinth (zb > 0) the floor meets the
plinth's face, not the shield, and the floor's share is the plinth's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from hyparshield.cells import QUADRANTS
from hyparshield.errors import InputError
from hyparshield.fluid.sph.loads.forces import BinMap
from hyparshield.fluid.sph.loop.budget import RunEstimate
from hyparshield.fluid.sph.settings import SphSettings
from hyparshield.fluid.sph.setups.lattice import (
    WALL_LAYERS,
    box_walls,
    hydrostatic_density,
    lattice,
    physics_from,
    width_lattice,
)
from hyparshield.fluid.sph.solver.neighbours import FLUID, WALL
from hyparshield.fluid.sph.solver.wcsph import ParticleSet, Physics
from hyparshield.geometry import Panel, bilinear_patch, shield_area_vector, shield_points


@dataclass(frozen=True)
class Tank:
    """A built tank: particles, physics, the panel bins and what the set-up decided (SI units)."""

    parts: ParticleSet
    phys: Physics
    bins: BinMap
    z_surface: float  # still-water level of the particles (m above the floor)
    hw_particles: float  # that level above the shield base (m): hw, to round-off
    panel_shift: float  # how far the panel was set up (+) or down (−) from x0 so that it is (m)
    n_fluid: int
    n_wall: int  # wall and floor particles, the floor bins among them
    n_panel: int
    n_floor_bins: int  # floor particles behind the shield's plane that are force bins (0 on a plinth)
    panel_layers: int  # lattice spacings behind the shield that the panel's particles fill


# ---- the validation tank ---------------------------------------------------------
def shield_corners(panel: Panel, x0: Any) -> np.ndarray:
    """The corners of the four shield quadrants (16, 3) m."""
    return np.concatenate([shield_points(panel, np.array([0.0, 1.0, 0.0, 1.0]), np.array([0.0, 0.0, 1.0, 1.0]),
                                         beta=b, side=sd, x0=x0) for sd, b in QUADRANTS])


def check_tank(panel: Panel, hw: float, s: SphSettings) -> tuple[float, float, float]:
    """Validate the tank for ``panel`` and water height ``hw`` (m); return the box (Lx, W, Lz) in m."""
    lx, w, lz = s.box
    w = 2.0 * panel.c if w is None else w
    n, dp = s.cells, s.dp
    if not hw > 0:
        raise InputError(f"water hw = {hw:g} m must be > 0 for an SPH tank")
    zb = s.x0[2] + panel.tpe * math.cos(panel.theta_star)
    if hw > panel.h_star:
        raise InputError(f"water hw = {hw:g} m is above the top of the panel h* = {panel.h_star:g} m: the "
                         "validation tank holds water in front of the shield only")
    if zb + hw >= lz:
        raise InputError(f"water hw = {hw:g} m reaches z = {zb + hw:g} m, above the tank height {lz:g} m")
    if abs(w - 2.0 * panel.c) > 1e-9 * max(1.0, w):
        raise InputError(f"[sph] box width = {w:g} m must equal the panel width 2c = {2 * panel.c:g} m: "
                         "the panel spans the tank, or water flows around it")
    if abs(s.x0[1]) > 1e-12 or abs(s.x0[2]) > 1e-12:
        raise InputError(f"[sph] x0 = {list(s.x0)}: the panel must stand on the floor, centred in y "
                         "(x0 = (x, 0, 0))")
    min_side = min(panel.c, panel.b1, panel.b2) / n
    if dp > min_side:
        raise InputError(f"[sph] dp = {dp:g} m is larger than a cell ({n} × {n} per quadrant: the shortest "
                         f"cell side is {min_side:.4g} m); use dp ≤ {min_side:.4g} m or fewer cells")
    resolve = min(panel.c, panel.b1, panel.b2, hw) / 4.0
    if dp > resolve:
        raise InputError(f"[sph] dp = {dp:g} m cannot resolve the panel and water (needs ≥ 4 particles "
                         f"across min(c, b1, b2, hw)): use dp ≤ {resolve:.4g} m")
    corners = shield_corners(panel, s.x0)
    back = 2.0 * s.hs + dp
    if corners[:, 0].min() < dp or corners[:, 0].max() + back > lx or corners[:, 2].max() > lz:
        raise InputError(
            f"the tank [0, {lx:g}] × [{-w / 2:g}, {w / 2:g}] × [0, {lz:g}] m does not contain the panel "
            f"(shield x from {corners[:, 0].min():.3f} to {corners[:, 0].max():.3f} m, at least dp = {dp:g} m "
            f"from the front wall, plus a {back:.3f} m backing layer; top z = {corners[:, 2].max():.3f} m): "
            "move x0 or enlarge [sph] box")
    return lx, w, lz


def _shield_samples(panel: Panel, s: SphSettings, spacing: float) -> dict[str, np.ndarray]:
    """Points on the shield about ``spacing`` (m) apart: positions, unit normals (into the panel),
    quadrant, (λ1, λ2) and whether the point lies on an outer edge of the shield (not a seam)."""
    out: dict[str, list[np.ndarray]] = {k: [] for k in ("pos", "nrm", "q", "l1", "l2", "outer")}
    for q, (side, beta) in enumerate(QUADRANTS):
        lens = (panel.c, float(panel.angles(0.0).k1 if beta == 1 else panel.angles(0.0).k2))
        m1, m2 = (max(4, math.ceil(v / spacing)) for v in lens)
        l1, l2 = (a.ravel() for a in np.meshgrid((np.arange(m1) + 0.5) / m1, (np.arange(m2) + 0.5) / m2,
                                                 indexing="ij"))
        v = shield_area_vector(panel, l1, l2, beta=beta, side=side)
        out["pos"].append(shield_points(panel, l1, l2, beta=beta, side=side, x0=s.x0))
        out["nrm"].append(v / np.linalg.norm(v, axis=1, keepdims=True))
        out["q"].append(np.full(l1.size, q))
        out["l1"].append(l1)
        out["l2"].append(l2)
        # outer edges: λ1 = 1 (the side walls), the base (β = 1, λ2 = 0) and the top (β = 2, λ2 = 1)
        far2 = (l2 < 1.0 / m2) if beta == 1 else (l2 > 1.0 - 1.0 / m2)
        out["outer"].append((l1 > 1.0 - 1.0 / m1) | far2)
    return {k: np.concatenate(v) for k, v in out.items()}


@dataclass(frozen=True)
class _Foot:
    """Nearest shield sample of each point: its index into the samples and the signed normal distance (m,
    negative on the water side) and the distance along the shield (m)."""

    idx: np.ndarray
    d: np.ndarray
    tang: np.ndarray


def _nearest(samples: dict[str, np.ndarray], pts: np.ndarray) -> _Foot:
    from scipy.spatial import cKDTree

    _, idx = cKDTree(samples["pos"]).query(pts, workers=-1)  # every core: the same neighbours
    off = pts - samples["pos"][idx]
    nrm = samples["nrm"][idx]
    d = np.einsum("ij,ij->i", off, nrm)
    return _Foot(idx, d, np.linalg.norm(off - d[:, None] * nrm, axis=1))


#: Points more than this many dp behind the shield (by the coarse sample) keep the coarse sample's distance: the
#: thickest use of the distance is the panel's layers, ceil(2 hs/dp) + 1 dp (5 dp at hs = 2 dp).
FAR_BEHIND = 8.0


def _shield_foot(panel: Panel, s: SphSettings, pts: np.ndarray) -> tuple[dict[str, np.ndarray], _Foot]:
    """Signed distance of points from the shield and their feet on it.

    A coarse sample (4 dp apart) gives the side of far points; points from 3 dp in front of the shield to
    ``FAR_BEHIND`` dp behind it are measured again against a sample dp/6 apart, whose index the result
    holds (0 for the far points, which are water in front, or nothing behind, whatever their foot). A
    nearest-neighbour query against the fine sample costs about a millisecond per point far from the shield
    (77 s for the validation tank's lattice at dp = 0.1 m when every point behind is measured again).
    """
    coarse = _shield_samples(panel, s, max(4.0 * s.dp, 0.2))
    fine = _shield_samples(panel, s, s.dp / 6.0)
    f0 = _nearest(coarse, pts)
    near = (f0.d > -3.0 * s.dp) & (f0.d < FAR_BEHIND * s.dp)
    f1 = _nearest(fine, pts[near])
    idx = np.zeros(len(pts), dtype=np.int64)
    d, tang = f0.d.copy(), f0.tang.copy()
    idx[near], d[near], tang[near] = f1.idx, f1.d, f1.tang
    return fine, _Foot(idx, d, tang)


def shield_distance(panel: Panel, s: SphSettings, pts: np.ndarray) -> np.ndarray:
    """Signed distance (m) of points (N, 3) from the shield placed at ``s.x0``, negative on the water side."""
    return _shield_foot(panel, s, pts)[1].d


_shield_distance = shield_distance  # the name the benchmarks use


def _panel_bins(panel: Panel, s: SphSettings, samples: dict[str, np.ndarray], idx: np.ndarray) -> BinMap:
    """One bin per panel particle from its foot (sample index): quadrant, λ and its dp × dp share in λ."""
    q, l1, l2 = samples["q"][idx], samples["l1"][idx], samples["l2"][idx]
    h1, h2 = np.empty(idx.size), np.empty(idx.size)
    for k, (side, beta) in enumerate(QUADRANTS):
        m = q == k
        if np.any(m):
            pa = bilinear_patch(panel, beta, side, "shield")
            t1 = pa.a + l2[m][:, None] * pa.d  # ∂Π/∂λ1
            t2 = pa.b + l1[m][:, None] * pa.d  # ∂Π/∂λ2
            h1[m] = 0.5 * s.dp / np.linalg.norm(t1, axis=-1)
            h2[m] = 0.5 * s.dp / np.linalg.norm(t2, axis=-1)
    return BinMap(q.astype(np.int64), l1, l2, h1, h2)


def _base_distance(panel: Panel, s: SphSettings, pts: np.ndarray) -> np.ndarray:
    """Distance (m) of points (N, 3) from the shield's base edge (λ2 = 0 of the β = 1 quadrants, straight)."""
    out = np.full(len(pts), np.inf)
    for side in (1, -1):
        pa = bilinear_patch(panel, 1, side, "shield", s.x0)
        t = np.clip((pts - pa.p00) @ pa.a / (pa.a @ pa.a), 0.0, 1.0)
        out = np.minimum(out, np.linalg.norm(pts - pa.p00 - t[:, None] * pa.a, axis=1))
    return out


def level(panel: Panel, hw: float, s: SphSettings) -> tuple[int, float]:
    """Water layers nz = ceil(hw/dp) and the panel's vertical shift (m) that put the free surface hw above
    the shield base: the base then stands zb = nz·dp − hw above the floor face (0 ≤ zb < dp)."""
    nz = max(1, math.ceil(hw / s.dp - 1e-9))
    zb = max(0.0, nz * s.dp - hw)
    return nz, zb - (s.x0[2] + panel.tpe * math.cos(panel.theta_star))


def tank_estimate(panel: Panel, hw: float, s: SphSettings, g: float = 9.81) -> RunEstimate:
    """The tank's cost from its inputs alone (:mod:`~hyparshield.fluid.sph.loop.budget`): the box to the water
    level, its walls, the steps to ``s.t_end`` at the at-rest time step."""
    from hyparshield.fluid.sph.loop.budget import box_particles, estimate_run

    lx, w, lz = check_tank(panel, hw, s)
    zb = s.x0[2] + panel.tpe * math.cos(panel.theta_star)
    n = box_particles((lx, w, lz), zb + hw, s.dp, WALL_LAYERS)
    c0 = s.coefsound * math.sqrt(g * hw)
    return estimate_run(n, s.dp, s.hs, s.cfl, c0, s.t_end)


def build_tank(panel: Panel, hw: float, s: SphSettings, rho0: float = 1000.0, g: float = 9.81) -> Tank:
    """The validation tank of METHOD §4.2 for ``panel`` with water ``hw`` (m above the shield base)."""
    from dataclasses import replace

    lx, w, lz = check_tank(panel, hw, s)
    from hyparshield.fluid.sph.loop.budget import check_run

    check_run(tank_estimate(panel, hw, s, g), f"dp = {s.dp:g} m ([sph] dp or --dp)")  # before the lattice
    dp = s.dp
    nz, shift = level(panel, hw, s)
    s = replace(s, x0=(s.x0[0], s.x0[1], s.x0[2] + shift))  # the panel where the water level wants it
    zb = s.x0[2] + panel.tpe * math.cos(panel.theta_star)
    z_surface = nz * dp
    layers = math.ceil(2.0 * s.hs / dp) + 1
    thick = layers * dp
    # the lattice over the water and the panel; each point is water (in front of the shield), panel
    # (behind it, within `thick` along its normal, not beyond an outer edge) or nothing
    shield_x = shield_corners(panel, s.x0)[:, 0].max()
    ylo, ny = width_lattice(w, dp, -w / 2)
    nzt = max(nz, math.ceil(min(lz, panel.h_star + thick) / dp))
    pts = lattice((0.0, ylo, 0.0), (min(round(lx / dp), math.ceil((shield_x + thick) / dp)), ny, nzt), dp)
    samples, foot = _shield_foot(panel, s, pts)
    behind = (foot.d >= 0.0) & (foot.d < thick) & ((foot.tang < 0.5 * dp) | ~samples["outer"][foot.idx])
    ppos = pts[behind]
    water = (foot.d < 0.0) & (pts[:, 2] < z_surface)
    fl = pts[water]
    x_max = float(ppos[:, 0].max())
    plinth = pts[~water & ~behind & (pts[:, 2] < zb) & (pts[:, 0] >= s.x0[0] - 1e-9)
                 & (pts[:, 0] <= x_max + dp)]
    walls = box_walls((lx, w, lz), dp, WALL_LAYERS, y0=-w / 2)
    walls = np.concatenate([walls[(walls[:, 0] <= x_max + 2.0 * s.hs) & (walls[:, 2] <= lz)], plinth])
    # with the base on the floor face (no plinth), the floor particles behind the shield's plane within the
    # kernel's reach of its base edge are bins whose horizontal force is the shield's
    on_floor = zb < 1e-9 * max(1.0, dp)
    under = np.flatnonzero((walls[:, 2] < 0.0) & (np.abs(walls[:, 1]) < 0.5 * w) & (walls[:, 0] > 0.0)
                           & on_floor)
    fsamp, ffoot = _shield_foot(panel, s, walls[under])
    fmask = (ffoot.d >= 0.0) & (_base_distance(panel, s, walls[under]) < 2.0 * s.hs)  # within the kernel's reach
    fidx = under[fmask]
    pbins = _panel_bins(panel, s, samples, foot.idx[behind])
    fbins = _panel_bins(panel, s, fsamp, ffoot.idx[fmask])
    fbins = replace(fbins, lam2=np.zeros(fbins.size))  # they stand for the bottom strip: on the base edge
    bins = BinMap(*(np.concatenate([getattr(pbins, k), getattr(fbins, k)])
                  for k in ("quadrant", "lam1", "lam2", "half1", "half2")),
                  np.arange(pbins.size + fbins.size) >= pbins.size)
    wcode = np.full(len(walls), WALL, dtype=np.int32)
    wcode[fidx] = len(ppos) + np.arange(fidx.size, dtype=np.int32)
    phys = physics_from(s, rho0, g, z_surface)
    pos = np.concatenate([fl, walls, ppos])
    code = np.concatenate([np.full(len(fl), FLUID), wcode, np.arange(len(ppos), dtype=np.int32)])
    rho = hydrostatic_density(phys, pos[:, 2], z_surface, g)
    margin = 2.0 * s.hs
    lo = pos.min(axis=0) - margin
    hi = pos.max(axis=0) + margin
    hi[2] = max(hi[2], lz + margin)
    parts = ParticleSet(pos, np.zeros_like(pos), rho, code.astype(np.int32), lo, hi)
    return Tank(parts, phys, bins, z_surface, z_surface - zb, shift, len(fl), len(walls), len(ppos), fidx.size,
                layers)


# ---- small set-ups for tests and benchmarks ---------------------------------------
