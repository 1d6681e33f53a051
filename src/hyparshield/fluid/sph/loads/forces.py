"""Panel force bins and their mapping to shield cells (METHOD §4.2, §4.3).

Every panel boundary particle is its own *bin*. It stands on the fluid's
lattice behind the shield (DualSPHysics' GenCase convention), and its *foot*
is the nearest point of the shield: quadrant q and (λ1, λ2). The solver sums
mb·dv/dt per bin; any cell grid n is then made from the bins by splitting
each bin's force over the cells that its share of the shield overlaps: a
dp × dp square around the foot (in λ: dp/|∂Π/∂λ1| by dp/|∂Π/∂λ2|), clipped to
its quadrant. Each bin's weights add up to one, so the cells keep the total
force exactly, and a cell edge does not count whole lattice columns on one
side or the other (which would make cells a few dp across lumpy by ±1 column).
The cells are never narrower than dp (the tank checks it), so a bin meets
at most 2 × 2 cells.

Floor particles behind the shield's plane at its base are bins too. The
kernel reaches them from the water in the corner between floor and shield,
and the pair forces there run diagonally: the panel's lowest particles take
some of the floor's vertical load and the floor particles behind the plane
some of the shield's horizontal load. A floor carries no horizontal force, so
the horizontal (x) force of those floor bins is the shield's (``floor``;
:meth:`BinMap.shield_force`) and their vertical force the floor's. Measured
on the validation tank at dp = 0.1 m (benchmarks/RESULTS.md "SPH — the shield's
base corner: floor particles as force bins"): the floor bins add 0.87 % to the
shield's horizontal force, which comes out 1.38 % low without them, and the
bottom row's force then points as the exact pressure's does (Fz/Fx −0.726
against −0.709; adding their whole force, or their horizontal force along the
shield's normal, tilts it to −0.79 and −0.77).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from hyparshield.cells import CellForces, cell_grid
from hyparshield.geometry import Panel


def _split(lam: np.ndarray, half: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """The (≤ 2) cells of n along one λ that [lam − half, lam + half] ∩ [0, 1] meets, and their weights."""
    a = np.clip(lam - half, 0.0, 1.0)
    b = np.clip(lam + half, 0.0, 1.0)
    i0 = np.minimum((a * n).astype(int), n - 1)
    i1 = np.minimum(i0 + 1, n - 1)
    edge = np.minimum((i0 + 1) / n, b)
    span = np.maximum(b - a, 1e-300)
    w0 = np.where(b > a, (edge - a) / span, 1.0)
    return np.stack([i0, i1], axis=1), np.stack([w0, 1.0 - w0], axis=1)


@dataclass(frozen=True)
class BinMap:
    """The panel bins: each one's quadrant q, foot (λ1, λ2) and share of the shield (half-widths in λ)."""

    quadrant: np.ndarray  # (B,) int
    lam1: np.ndarray  # (B,) λ1 of the foot
    lam2: np.ndarray  # (B,) λ2 of the foot
    half1: np.ndarray  # (B,) half the share's width along λ1 (dp / 2 / |∂Π/∂λ1|)
    half2: np.ndarray  # (B,) half the share's width along λ2
    floor: np.ndarray | None = None  # (B,) bool: floor particles, whose horizontal force only is the shield's

    @property
    def size(self) -> int:
        """Number of bins."""
        return int(self.quadrant.size)

    @property
    def on_floor(self) -> np.ndarray:
        """(B,) bool: the bins that are floor particles (all False when ``floor`` is None)."""
        return np.zeros(self.size, dtype=bool) if self.floor is None else np.asarray(self.floor, bool)

    def shield_force(self, bin_force: np.ndarray) -> np.ndarray:
        """The shield's part of each bin's force (B, 3) N: all of it for panel bins, (f_x, 0, 0) for floor bins."""
        f = np.asarray(bin_force, float)
        m = self.on_floor
        if not m.any():
            return f
        out = f.copy()
        out[m, 1:] = 0.0
        return out

    def arrays(self) -> dict[str, np.ndarray]:
        """The bins as named arrays, as a run folder's ``panel_bins.npz`` holds them (:meth:`from_arrays`)."""
        return {"quadrant": self.quadrant, "lam1": self.lam1, "lam2": self.lam2, "half1": self.half1,
                "half2": self.half2, "floor": self.on_floor}

    @classmethod
    def from_arrays(cls, z: Any) -> BinMap:
        """The bins from :meth:`arrays`' names (an open ``.npz`` or a dict; ``floor`` may be absent)."""
        names = z.files if hasattr(z, "files") else list(z)
        return cls(z["quadrant"], z["lam1"], z["lam2"], z["half1"], z["half2"],
                   z["floor"] if "floor" in names else None)

    def weights(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """(cell ids (B, 4), weights (B, 4)) of each bin for n × n cells per quadrant; rows sum to 1."""
        i1, w1 = _split(self.lam1, self.half1, n)
        i2, w2 = _split(self.lam2, self.half2, n)
        q = self.quadrant[:, None, None]
        idx = (q * n + i1[:, :, None]) * n + i2[:, None, :]
        return idx.reshape(-1, 4), (w1[:, :, None] * w2[:, None, :]).reshape(-1, 4)

    def matrix(self, n: int) -> Any:
        """The (4n², B) sparse matrix that sums bin forces into the cells of n."""
        from scipy.sparse import csr_matrix

        idx, w = self.weights(n)
        cols = np.repeat(np.arange(self.size), 4)
        return csr_matrix((w.ravel(), (idx.ravel(), cols)), shape=(4 * n * n, self.size))

    def cell_sum(self, n: int) -> Callable[[np.ndarray], np.ndarray]:
        """:meth:`to_cells` for n as a function of the bin forces (B, 3) N → (4n², 3) N, its matrices built once:
        the floor bins' columns left out of the y and z sums, one sparse product an axis (a run's force recorder
        calls it every step). Each cell sums the same products in the same order as :meth:`to_cells`, less the
        floor bins' zeros."""
        m = self.matrix(n)
        myz = m.copy()
        myz.data[self.on_floor[myz.indices]] = 0.0
        myz.eliminate_zeros()

        def cells(bin_force: np.ndarray) -> np.ndarray:
            f = np.ascontiguousarray(np.asarray(bin_force, float).T)
            return np.stack([m @ f[0], myz @ f[1], myz @ f[2]], axis=1)

        return cells

    def to_cells(self, bin_force: np.ndarray, n: int) -> np.ndarray:
        """Sum the shield's part of bin forces (B, 3) N into the 4n² cells, (4n², 3) N."""
        return np.asarray(self.matrix(n) @ self.shield_force(bin_force))


def cell_forces(binmap: BinMap, bin_force: np.ndarray, panel: Panel, n: int, x0: Any,
                settings: dict[str, Any]) -> CellForces:
    """CellForces (model "sph") for n × n cells per quadrant from averaged bin forces (N, raw: the shield's
    part is taken here, :meth:`BinMap.shield_force`).

    Each cell's centre of pressure (``lam_point``) is the |f|-weighted mean of its bins' feet (λ1, λ2).
    """
    grid = cell_grid(panel, n, x0)
    mat = binmap.matrix(n)
    bin_force = binmap.shield_force(bin_force)
    w = np.linalg.norm(bin_force, axis=1)
    tot = mat @ w
    centre = np.stack([grid.lam1.mean(axis=1), grid.lam2.mean(axis=1)], axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        lp = np.stack([mat @ (w * binmap.lam1), mat @ (w * binmap.lam2)], 1)
        lp = lp / tot[:, None]
    lp = np.where((tot > 0)[:, None], lp, centre)
    lp = np.clip(lp, np.stack([grid.lam1[:, 0], grid.lam2[:, 0]], 1), np.stack([grid.lam1[:, 1], grid.lam2[:, 1]], 1))
    return CellForces(grid, np.asarray(mat @ np.asarray(bin_force, float)), "sph", panel.to_dict(),
                      tuple(float(v) for v in np.asarray(x0, float)), {**settings, "cells": n},
                      lam_point=lp)
