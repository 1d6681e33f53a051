"""The shield's loads as the integral of the SPH pressure over its true surface (``[sph] loads = "pressure"``).

METHOD §4.2 takes a cell's force as the sum of mb·dv/dt over the boundary particles of its face. Those
sums carry the water's load where the pair forces land, not where the water presses: in the corners
between the shield and the tank's side walls the side walls' particles take part of the shield's load,
at the crease along the shield's centre line the pair forces run across it, and on a plinth (the shield
base dp/2 or less above the floor) the lowest row takes the plinth's. At dp = 0.25 m those are errors of
1 to 2 % in the reactions (the edge strip of cells 9 to 14 % low; benchmarks/RESULTS.md "SPH — the shield's
loads by pressure: the 1 % at dp = 0.25 m").

This module measures the load where it acts. The shield is sampled on a grid of points at most dp/2
apart in each quadrant (the midpoints of an m1 × m2 grid in (λ1, λ2)), each with its true area vector
∂Π/∂λ1 × ∂Π/∂λ2 / (m1 m2) (m², into the panel). The pressure at a point is the moving-least-squares
fit p(x) ≈ a + b·(xj − x) to the fluid particles within 2 hs, weighted by Vj W (Vj = m/ρj): it
reproduces a linear field exactly, so the hydrostatic pressure on the face is found although the
kernel holds water on one side only (a Shepard average there gives the pressure about a quarter of hs
into the water: the reactions 0.9 % low at dp = 0.25 m). A point where the fluid's kernel sum ΣVjW is below
``DRY`` is dry (p = 0), and the pressure is not allowed below 0: the water at rest pushes, and a fit
reaching across the free surface would otherwise pull on the shield's dry strip above it.

The fluid's own pressure is not quite the water's. On the particles' lattice the momentum equation
holds the water up with M·∇p, where M = −Σj Vj xj² F(rj) is the lattice's first moment of the kernel
gradient (1 for a perfect kernel sum; :func:`lattice_moment`), so at rest the SPH pressure is ρg·depth/M.
The force the particles exert across any face is M times their pressure (the same sums, so the floor
carries the water's weight exactly), and each point's force is therefore M·p·A. With coefh = 0.8
(hs = 1.386 dp) M = 0.9893, and the measured pressure in the tank's interior is 1.4 to 1.8 % above ρg·depth;
with coefh = 0.866 M = 1.0006 (the same section of benchmarks/RESULTS.md). M is the start lattice's, and the
tank at rest keeps that lattice: at the end of the 15 s recipe the moment measured on the fluid particles with a
whole kernel of fluid (:func:`fluid_moment`) is 0.9884 at dp = 0.25 m and at dp = 0.1 m, and the lattice
jittered by random offsets of 0.02 to 0.3 dp keeps it within 0.5 % (−0.05 to +0.49 %; tests/test_probes.py),
not toward the kernel's integral, 1. A run records the moment its fluid particles have at the end
(``fluid_moment`` in summary.json) beside the M it used.

The points are bins of a :class:`~hyparshield.fluid.sph.loads.forces.BinMap` whose share is their own grid
square, so any n × n cells are made from them exactly as from the particle bins.

Reference of the Shepard average (the fallback of :func:`mls_pressure`): Shepard D. (1968). A two-dimensional
interpolation function for irregularly-spaced data. Proc. 23rd ACM National Conference, 517–524,
doi:10.1145/800186.810616.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from hyparshield.cells import QUADRANTS, CellForces
from hyparshield.fluid.sph.loads.forces import BinMap, cell_forces
from hyparshield.fluid.sph.solver.kernels import alpha_d, w_numpy
from hyparshield.geometry import Panel, bilinear_patch, shield_points

#: A point whose fluid kernel sum ΣVjW is below this is dry (on a wall's face under water the sum is about 0.5).
DRY = 0.05
#: A fluid particle whose fluid kernel sum ΣVjW is at least this has a whole kernel of fluid (the cubic lattice's sum
#: is 1.0018 to 1.0050 for coefh 1 to 0.8; a particle 2 hs below the free surface, just inside it, has less).
WHOLE = 0.999
#: Fewer fluid particles than this within 2 hs: the point takes the Shepard average instead of the linear fit.
MIN_FIT = 8


def _grad_over_r(r: np.ndarray, hs: float, dim: int = 3) -> np.ndarray:
    """F = (dW/dr)/r of the Wendland kernel (1/m⁵ in 3-D) at distances r < 2 hs (m): −5 αD (1 − q/2)³ / hs²."""
    q = np.asarray(r, float) / hs
    return -5.0 * alpha_d(hs, dim) * (1.0 - 0.5 * q) ** 3 / hs**2


def _neighbours(hs: float, vol: np.ndarray, n: int) -> int:
    """How many neighbours to ask a k-d tree for: the particles of median volume (m³) in a sphere of radius 2 hs
    (m), plus 8, at most the n there are."""
    return min(n, math.ceil(4.0 / 3.0 * math.pi * (2.0 * hs) ** 3 / float(np.median(vol))) + 8)


def lattice_moment(coefh: float, dim: int = 3) -> float:
    """M = −Σj Vj xj² F(rj) over the cubic lattice of spacing dp around a particle, hs = coefh·sqrt(dim)·dp
    (dimensionless; independent of dp). F = (dW/dr)/r of the Wendland kernel; Vj = dp^dim. A perfect
    kernel gives 1; 0.9893 at coefh = 0.8 and 1.0006 at coefh = 0.866025 in 3-D."""
    hs = coefh * math.sqrt(dim)  # in units of dp
    k = math.ceil(2.0 * hs) + 1
    axis = np.arange(-k, k + 1, dtype=float)
    grid = np.stack(np.meshgrid(*([axis] * dim), indexing="ij"), axis=-1).reshape(-1, dim)
    r = np.linalg.norm(grid, axis=1)
    m = (r > 0) & (r < 2.0 * hs)
    return float(-(grid[m, 0] ** 2 * _grad_over_r(r[m], hs, dim)).sum())


def fluid_moment(pos: np.ndarray, vol: np.ndarray, boundary: np.ndarray, hs: float, most: int = 4000) -> float:
    """The first moment of the kernel gradient as the particles now stand (dimensionless): the mean over up to
    ``most`` fluid particles (positions (N, 3) m, volumes (N,) m³) of trace(−Σj Vj F rj ⊗ rj)/3 over their fluid
    neighbours, taking only particles with a whole kernel of fluid (no ``boundary`` particle (B, 3) m within
    2 hs, fluid kernel sum ≥ :data:`WHOLE`). On the start lattice it is :func:`lattice_moment`. NaN where no particle
    qualifies."""
    from scipy.spatial import cKDTree

    if len(pos) == 0:
        return math.nan
    reach = 2.0 * hs
    pick = np.arange(0, len(pos), max(1, len(pos) // most))
    if len(boundary):
        gap = cKDTree(boundary).query(pos[pick], k=1, distance_upper_bound=reach)[0]
        pick = pick[~np.isfinite(gap)]  # no boundary particle within 2 hs
    if not len(pick):
        return math.nan
    dist, idx = cKDTree(pos).query(pos[pick], k=_neighbours(hs, vol, len(pos)), distance_upper_bound=reach)
    near = np.isfinite(dist) & (dist > 0)
    j = np.where(near, idx, 0)
    d = np.where(near, dist, reach)
    f = np.where(near, _grad_over_r(d, hs), 0.0)
    ksum = (np.where(near, w_numpy(d, hs), 0.0) * vol[j]).sum(axis=1) + vol[pick] * float(w_numpy(np.zeros(1), hs)[0])
    tr = -(vol[j] * f * d**2).sum(axis=1) / 3.0  # trace of −Σ V F r⊗r is −Σ V F r²
    whole = ksum >= WHOLE
    return float(tr[whole].mean()) if whole.any() else math.nan


def fluid_moment_now(solver: Any) -> float | None:
    """:func:`fluid_moment` of a solver's particles as they stand (its ``fluid_state``, ``boundary_positions``
    and ``phys.hs``); None where no particle qualifies. What a run records at its end beside the M it used."""
    pos, _, vol = solver.fluid_state()
    m = fluid_moment(pos, vol, solver.boundary_positions(), solver.phys.hs)
    return m if math.isfinite(m) else None


@dataclass(frozen=True)
class ShieldProbes:
    """Sample points on the shield: positions (K, 3) m in the particles' frame, area vectors (K, 3) m² into
    the panel, and their bins (quadrant, λ and each point's share of the grid)."""

    pos: np.ndarray
    area: np.ndarray
    bins: BinMap

    @property
    def size(self) -> int:
        """Number of points."""
        return len(self.pos)

    def arrays(self, pressure: np.ndarray, factor: float) -> dict[str, np.ndarray]:
        """The points and their mean pressure (Pa) as a run folder's ``shield_pressure.npz`` holds them."""
        return {**self.bins.arrays(), "pos": self.pos, "area": self.area, "pressure": np.asarray(pressure, float),
                "factor": np.array(float(factor))}

    def forces(self, pressure: np.ndarray, factor: float) -> np.ndarray:
        """Force (K, 3) N of the pressures (K,) Pa at the points: factor·p·A (``factor``: :func:`lattice_moment`)."""
        return float(factor) * np.asarray(pressure, float)[:, None] * self.area

    def cell_forces(self, pressure: np.ndarray, factor: float, panel: Panel, n: int, x0: Any,
                    settings: dict[str, Any]) -> CellForces:
        """CellForces (N) for n × n cells per quadrant from the points' pressures (Pa) and the factor M
        (:func:`hyparshield.fluid.sph.loads.forces.cell_forces` on the points' bins)."""
        return cell_forces(self.bins, self.forces(pressure, factor), panel, n, x0, settings)


def shield_probes(panel: Panel, x0: Any, spacing: float) -> ShieldProbes:
    """The midpoints of an m1 × m2 grid in (λ1, λ2) on each quadrant of the shield placed at ``x0`` (m), at
    most ``spacing`` (m) apart along the shield (at least 4 per side)."""
    pos, area, q, l1s, l2s, h1, h2 = [], [], [], [], [], [], []
    for k, (side, beta) in enumerate(QUADRANTS):
        ends = (panel.angles(0.0), panel.angles(1.0))
        lens = (panel.c, max(float(a.k1 if beta == 1 else a.k2) for a in ends))
        m1, m2 = (max(4, math.ceil(v / spacing - 1e-9)) for v in lens)
        l1, l2 = (a.ravel() for a in np.meshgrid((np.arange(m1) + 0.5) / m1, (np.arange(m2) + 0.5) / m2,
                                                 indexing="ij"))
        pos.append(shield_points(panel, l1, l2, beta=beta, side=side, x0=x0))
        area.append(bilinear_patch(panel, beta, side, "shield").area_vector(l1, l2) / (m1 * m2))
        q.append(np.full(l1.size, k))
        l1s.append(l1)
        l2s.append(l2)
        h1.append(np.full(l1.size, 0.5 / m1))
        h2.append(np.full(l1.size, 0.5 / m2))
    cat = np.concatenate
    return ShieldProbes(cat(pos), cat(area), BinMap(cat(q).astype(np.int64), cat(l1s), cat(l2s), cat(h1), cat(h2)))


def mls_pressure(points: np.ndarray, pos: np.ndarray, press: np.ndarray, vol: np.ndarray, hs: float,
                 chunk: int = 4096) -> np.ndarray:
    """Pressure (Pa) at ``points`` (K, 3) m from fluid particles at ``pos`` (N, 3) m with pressures (N,) Pa and
    volumes (N,) m³: the linear moving-least-squares fit weighted by Vj W within 2 hs (m), the Shepard
    average where fewer than :data:`MIN_FIT` particles are in reach, 0 where the kernel sum is below
    :data:`DRY`; never below 0 (module docstring). ``chunk`` points at a time bound the memory."""
    from scipy.spatial import cKDTree

    points = np.atleast_2d(np.asarray(points, float))
    out = np.zeros(len(points))
    if len(pos) and len(points):  # only the particles within 2 hs of the points' box can reach them
        near = np.all((pos >= points.min(axis=0) - 2.0 * hs) & (pos <= points.max(axis=0) + 2.0 * hs), axis=1)
        pos, press, vol = pos[near], press[near], vol[near]
    if not len(pos) or not len(points):
        return out
    tree = cKDTree(pos)
    k = _neighbours(hs, vol, len(pos))
    for lo in range(0, len(points), chunk):
        out[lo:lo + chunk] = _fit(points[lo:lo + chunk], tree, k, pos, press, vol, hs)
    return np.clip(out, 0.0, None)


def _fit(points: np.ndarray, tree: Any, k: int, pos: np.ndarray, press: np.ndarray, vol: np.ndarray,
         hs: float) -> np.ndarray:
    """:func:`mls_pressure` at a block of points, given the particles' k-d tree and k neighbours to ask for."""
    # every core: the sample runs between two steps, with the solver's threads asleep (the same neighbours)
    dist, idx = tree.query(points, k=k, distance_upper_bound=2.0 * hs, workers=-1)
    dist, idx = dist.reshape(len(points), -1), idx.reshape(len(points), -1)
    near = np.isfinite(dist)
    j = np.where(near, idx, 0)
    w = np.where(near, w_numpy(np.where(near, dist, 2.0 * hs), hs) * vol[j], 0.0)  # (K, k)
    wsum = w.sum(axis=1)
    wet = wsum >= DRY
    pj = press[j]
    out = np.where(wet, (w * pj).sum(axis=1) / np.maximum(wsum, 1e-300), 0.0)  # Shepard
    fit = np.flatnonzero(wet & (near.sum(axis=1) >= MIN_FIT))
    if not fit.size:
        return out
    w, pj = w[fit], pj[fit]
    r = (pos[j[fit]] - points[fit, None, :]) / hs  # scaled offsets, (F, k, 3)
    # the normal equations of the basis (1, r): Σ w b bᵀ and Σ w p b, from the sums of w, w r and w r rᵀ (a batched
    # product; a three-operand einsum took most of a sample's time)
    wr = w[..., None] * r
    gram = np.empty((len(fit), 4, 4))
    gram[:, 0, 0] = w.sum(axis=1)
    gram[:, 0, 1:] = gram[:, 1:, 0] = wr.sum(axis=1)
    gram[:, 1:, 1:] = np.matmul(wr.transpose(0, 2, 1), r)
    rhs = np.empty((len(fit), 4))
    wp = w * pj
    rhs[:, 0] = wp.sum(axis=1)
    rhs[:, 1:] = np.matmul(wp[:, None, :], r)[:, 0]
    good = np.abs(np.linalg.det(gram)) > 1e-12 * np.maximum(gram[:, 0, 0], 1e-300) ** 4
    if good.any():
        out[fit[good]] = np.linalg.solve(gram[good], rhs[good][..., None])[:, 0, 0]
    return out


class ProbeAverage:
    """Time-weighted mean of the pressure at the shield's points over the averaging window (Pa), sampled
    every ``every`` s of physical time from ``t_start`` (s); each sample weighs the time since the one before
    it (in the window), as the bin forces do. :meth:`state` and :meth:`load` put it in a checkpoint."""

    def __init__(self, npoints: int, t_start: float, every: float) -> None:
        self.t_start, self.every = float(t_start), float(every)
        self.sum_p = np.zeros(npoints)
        self.sum_w = 0.0
        self.t_last = -math.inf
        self.samples = 0

    def due(self, t: float) -> bool:
        """Whether a sample is due at time t (s): in the window and ``every`` s after the last one."""
        return t >= self.t_start and t - self.t_last >= self.every * (1.0 - 1e-9)

    def add(self, t: float, pressure: np.ndarray) -> None:
        """Add the pressures (Pa) at time t (s)."""
        w = t - max(self.t_last, self.t_start)
        if w > 0:
            self.sum_p += w * np.asarray(pressure, float)
            self.sum_w += w
        self.t_last = t
        self.samples += 1

    def mean(self) -> np.ndarray:
        """The mean pressure (Pa) so far (zeros before the window holds a sample interval)."""
        return self.sum_p / self.sum_w if self.sum_w > 0 else np.zeros_like(self.sum_p)

    def state(self) -> dict[str, Any]:
        """The accumulator as arrays (checkpoint keys)."""
        return {"p_sum": self.sum_p, "p_w": self.sum_w, "p_t_last": self.t_last, "p_samples": self.samples}

    def load(self, a: dict[str, Any]) -> None:
        """Restore :meth:`state` (from a checkpoint)."""
        self.sum_p, self.sum_w = np.array(a["p_sum"], float), float(a["p_w"])
        self.t_last, self.samples = float(a["p_t_last"]), int(a["p_samples"])


class PressureLoads:
    """The pressure loads of a run: the shield's points, their running mean and the traction factor M.

    ``sample(t, pressure_at)`` takes a sample when one is due (or always with ``force``)."""

    def __init__(self, probes: ShieldProbes, t_start: float, every: float, coefh: float, hs: float) -> None:
        self.probes = probes
        self.average = ProbeAverage(probes.size, t_start, every)
        self.factor = lattice_moment(coefh)
        self.hs = float(hs)

    def sample(self, t: float, pressure_at: Any, force: bool = False) -> bool:
        """Sample the pressure at the points at time t (s) if due; whether it did. ``pressure_at(points)`` gives
        the pressure (Pa) at points (P, 3) m: :meth:`Solver.mls_pressures` on the device (the tank), or
        :func:`mls_pressure` on the fluid's state."""
        if not (self.average.due(t) or (force and t > self.average.t_last and t >= self.average.t_start)):
            return False
        self.average.add(t, pressure_at(self.probes.pos))
        return True
