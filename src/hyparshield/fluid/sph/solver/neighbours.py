"""Cell-linked list with a counting sort: neighbour search whose cost grows linearly with N.

The domain is cut into cells of size 2hs (``cell_mode`` 1: 3 × 3 rows of cells
are searched) or hs (``cell_mode`` 2: 5 × 5 rows) in y and z, and ``xsplit``
times finer in x. Every step the particles are sorted by cell with a counting
sort (a histogram, a prefix sum, a scatter), so that each cell's particles are
contiguous in memory and, for a fixed (y, z) row, any run of neighbouring x
cells forms one contiguous range: DualSPHysics' layout (Domínguez J.M., Crespo
A.J.C., Gómez-Gesteira M. (2013). Optimization strategies for CPU and GPU
implementations of a smoothed particle hydrodynamics method. *Comput. Phys.
Commun.* 184(3), 617–627, doi:10.1016/j.cpc.2012.10.015). The fine x cells let
:func:`row_range` scan, in each row, only the x cells that can hold a
neighbour given the row's distance in (y, z), which cuts the candidates per
particle from 729 (27 cubic cells of 2hs) to about 390 at hs = 1.5 dp. As in
DualSPHysics, boundary and fluid particles are kept apart: keys 0…ncells−1
hold the boundary particles of each cell, ncells…2·ncells−1 the fluid ones,
so a boundary particle scans only fluid ranges. Excluded (dead) particles get
the key 2·ncells and end up last.

On the CPU the sort is stable (one serial loop counts the keys in index order
and gives each particle its rank among its key's; the particles then move in
parallel), so the order inside each cell, and hence every floating-point sum
over neighbours, is the same from run to run (bitwise reproducible, including
after a resume). On CUDA the counts and the scatter use atomics: fast, but the
order inside a cell may vary between runs.
"""



import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import taichi as ti

from hyparshield.errors import InputError

FLUID = -1
WALL = -2
DEAD = -3
MOVING = -4  # boundary particles of a body whose motion is prescribed (the flume's piston paddle)
SCAN_BLOCK = 1024


@dataclass(frozen=True)
class CellGrid3:
    """The search grid: lower corner ``lo`` (m), cell size ``cs`` (m) in y and z and ``cs / xsplit`` in x,
    counts (nx, ny, nz), reach nd cells in y and z (nd·xsplit in x). With a period ``ly`` (m) in y the y cells
    tile it exactly: ny of size ``csy`` = ly/ny ≥ cs (otherwise csy = cs)."""

    lo: tuple[float, float, float]
    cs: float
    nx: int
    ny: int
    nz: int
    nd: int
    xsplit: int = 1
    ly: float = 0.0  # period in y (m); 0: none
    csy_: float = 0.0  # the y cell size when periodic (m)

    @property
    def csy(self) -> float:
        """Cell size in y (m): cs, or ly/ny when periodic."""
        return self.csy_ if self.ly > 0 else self.cs

    @property
    def periodic(self) -> bool:
        """Whether y is periodic."""
        return self.ly > 0

    @property
    def csx(self) -> float:
        """Cell size in x (m)."""
        return self.cs / self.xsplit

    @property
    def ndx(self) -> int:
        """Reach in x cells: a neighbour lies at most ndx x cells away."""
        return self.nd * self.xsplit

    @property
    def ncells(self) -> int:
        """Number of cells nx·ny·nz."""
        return self.nx * self.ny * self.nz

    @property
    def hi(self) -> tuple[float, float, float]:
        """Upper corner of the grid (m)."""
        return (self.lo[0] + self.nx * self.csx, self.lo[1] + self.ny * self.csy, self.lo[2] + self.nz * self.cs)


def make_grid(lo: np.ndarray, hi: np.ndarray, hs: float, cell_mode: int = 1, xsplit: int = 1,
              ly: float = 0.0) -> CellGrid3:
    """A grid covering the box [lo, hi] (m) with cells of size 2hs/cell_mode (y, z), xsplit times finer in x.

    With a period ``ly`` (m) in y, from lo[1]: ny = floor(ly/cs) cells of size ly/ny, at least 2·nd + 1 of
    them (so that a cell's neighbours in y are distinct cells and every pair is found once).
    """
    cs = 2.0 * hs / cell_mode
    lo = np.asarray(lo, float)
    n = [max(1, math.ceil((float(b) - float(a)) / c)) for a, b, c in zip(lo, hi, (cs / xsplit, cs, cs), strict=True)]
    csy = 0.0
    if ly > 0:
        n[1] = math.floor(ly / cs * (1.0 + 1e-12))
        if n[1] < 2 * cell_mode + 1:
            raise InputError(f"a periodic width of {ly:g} m holds {n[1]} search cells of {cs:.4g} m; at least "
                             f"{2 * cell_mode + 1} are needed (width ≥ {(2 * cell_mode + 1) * cs:.4g} m = "
                             f"{2 * cell_mode + 1} × 2hs/cell_mode)")
        csy = ly / n[1]
    if n[0] * n[1] * n[2] > 2**31 - 4:
        raise InputError(f"the search grid would need {n[0] * n[1] * n[2]} cells; the domain is too large for dp")
    return CellGrid3((float(lo[0]), float(lo[1]), float(lo[2])), cs, n[0], n[1], n[2], cell_mode, xsplit,
                     float(ly), csy)


@ti.func
def cell_of(p, lo0, lo1, lo2, inv_csx, inv_csy, inv_cs, nx, ny, nz):
    """Integer cell coordinates of a position (may fall outside the grid)."""
    return (ti.cast(ti.floor((p[0] - lo0) * inv_csx), ti.i32), ti.cast(ti.floor((p[1] - lo1) * inv_csy), ti.i32),
            ti.cast(ti.floor((p[2] - lo2) * inv_cs), ti.i32))


@ti.func
def row_range(p, cy, cz, dy: ti.template(), dz: ti.template(), ix, lo0, lo1, lo2, cs, csy, inv_csx, four_h2, h,
              ndx, nx):
    """The x cells [xl, xh] of the (y, z) row (cy, cz) that can hold a neighbour of a particle at ``p`` in
    x cell ``ix`` of row (cy − dy, cz − dz); xl > xh when the row is out of reach. (With a periodic y, cy is
    the row's unwrapped index: the geometry of the image the particle sees.)

    The row's nearest (y, z) distance d gives the x half-width sqrt(4hs² − d²), padded by 1e-3 hs against
    round-off; the range never leaves [ix − ndx, ix + ndx] ∩ [0, nx − 1].
    """
    ddy = 0.0
    ddz = 0.0
    if ti.static(dy > 0):
        ddy = ti.max(lo1 + cy * csy - p[1], 0.0)
    if ti.static(dy < 0):
        ddy = ti.max(p[1] - (lo1 + (cy + 1) * csy), 0.0)
    if ti.static(dz > 0):
        ddz = ti.max(lo2 + cz * cs - p[2], 0.0)
    if ti.static(dz < 0):
        ddz = ti.max(p[2] - (lo2 + (cz + 1) * cs), 0.0)
    d2 = ddy * ddy + ddz * ddz
    xl = 0
    xh = -1
    if d2 < four_h2:
        w = ti.sqrt(four_h2 - d2) + 1e-3 * h
        xl = ti.max(ti.cast(ti.floor((p[0] - w - lo0) * inv_csx), ti.i32), ix - ndx, 0)
        xh = ti.min(ti.cast(ti.floor((p[0] + w - lo0) * inv_csx), ti.i32), ix + ndx, nx - 1)
    return xl, xh


@ti.func
def row_cells(p, iy, iz, dy: ti.template(), dz: ti.template(), ix, lo0, lo1, lo2, cs, csy, inv_csx, four_h2, h,
              ndx, nx, ny, nz, periodic: ti.template()):
    """The keys [c_lo, c_hi) of the (y, z) row (iy + dy, iz + dz) that can hold a neighbour of a particle at ``p``
    in cell (ix, iy, iz) (:func:`row_range`; with a periodic y the row's cell is wrapped, its geometry the
    image's); c_lo = c_hi = 0 (no keys) for a row outside the grid. Add k·ncells for key set k."""
    cz = iz + dz
    cy = iy + dy
    cym = cy
    if ti.static(periodic):
        cym = (cy + ny) % ny
    c_lo = 0
    c_hi = 0
    if 0 <= cz < nz and 0 <= cym < ny:
        row = (cz * ny + cym) * nx
        xl, xh = row_range(p, cy, cz, dy, dz, ix, lo0, lo1, lo2, cs, csy, inv_csx, four_h2, h, ndx, nx)
        c_lo = row + xl
        c_hi = row + ti.max(xh + 1, xl)
    return c_lo, c_hi


@ti.kernel
def _hash(posp: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1), hashes: ti.types.ndarray(ndim=1),
          counts: ti.types.ndarray(ndim=1), rank: ti.types.ndarray(ndim=1), ntot: ti.i32, lo0: float, lo1: float,
          lo2: float, inv_csx: float, inv_csy: float, inv_cs: float, nx: ti.i32, ny: ti.i32, nz: ti.i32,
          stable: ti.i32):
    """Key = cell (boundary) or ncells + cell (fluid); 2·ncells for excluded particles; counts per key.

    ``stable`` = 1: the keys in parallel, then one serial loop in index order counts them and gives each particle
    its rank among its key's (``rank``, which :func:`_scatter` adds to the key's start); 0: counted with atomics."""
    ncells = nx * ny * nz
    for c in range(2 * ncells + 1):
        counts[c] = 0
    for i in range(ntot):
        h = 2 * ncells
        ci = code[i]
        if ci != DEAD:
            ix, iy, iz = cell_of(posp[i], lo0, lo1, lo2, inv_csx, inv_csy, inv_cs, nx, ny, nz)
            if 0 <= ix < nx and 0 <= iy < ny and 0 <= iz < nz:
                h = (iz * ny + iy) * nx + ix
                if ci == FLUID:
                    h += ncells
            else:
                code[i] = DEAD
        hashes[i] = h
        if stable == 0:
            ti.atomic_add(counts[h], 1)
    for _ in range(stable):
        for i in range(ntot):
            h = hashes[i]
            r = counts[h]
            rank[i] = r
            counts[h] = r + 1


@ti.kernel
def _scan(counts: ti.types.ndarray(ndim=1), starts: ti.types.ndarray(ndim=1), blocks: ti.types.ndarray(ndim=1),
          n: ti.i32, nblocks: ti.i32):
    """Exclusive prefix sum of counts[0:n] into starts[0:n+1] (blocked, so it also runs in parallel on a GPU)."""
    for b in range(nblocks):
        s = 0
        for k in range(b * SCAN_BLOCK, ti.min((b + 1) * SCAN_BLOCK, n)):
            starts[k] = s
            s += counts[k]
        blocks[b] = s
    for _ in range(1):
        acc = 0
        for b in range(nblocks):
            t = blocks[b]
            blocks[b] = acc
            acc += t
        starts[n] = acc
    for k in range(n):
        starts[k] += blocks[k // SCAN_BLOCK]


@ti.func
def _copy(i, d, posp: ti.template(), velrho: ti.template(), velrhom1: ti.template(), code: ti.template(),
          idp: ti.template(), posd: ti.template(), posp2: ti.template(), velrho2: ti.template(),
          velrhom12: ti.template(), code2: ti.template(), idp2: ti.template(), posd2: ti.template()):
    posp2[d] = posp[i]
    velrho2[d] = velrho[i]
    velrhom12[d] = velrhom1[i]
    code2[d] = code[i]
    idp2[d] = idp[i]
    posd2[d] = posd[i]


@ti.kernel
def _scatter(hashes: ti.types.ndarray(ndim=1), starts: ti.types.ndarray(ndim=1), offs: ti.types.ndarray(ndim=1),
             rank: ti.types.ndarray(ndim=1), posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
             velrhom1: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1), idp: ti.types.ndarray(ndim=1),
             posd: ti.types.ndarray(ndim=1), posp2: ti.types.ndarray(ndim=1), velrho2: ti.types.ndarray(ndim=1),
             velrhom12: ti.types.ndarray(ndim=1), code2: ti.types.ndarray(ndim=1), idp2: ti.types.ndarray(ndim=1),
             posd2: ti.types.ndarray(ndim=1), ntot: ti.i32, ncells1: ti.i32, stable: ti.i32):
    """Move each particle to its slot. ``stable`` = 1: the slot is its key's start plus its rank (from
    :func:`_hash`, in index order: the same order every run), the particles moved in parallel; 0: one parallel loop
    with atomics (the order inside a cell may vary)."""
    for i in range(ntot * stable):
        _copy(i, starts[hashes[i]] + rank[i], posp, velrho, velrhom1, code, idp, posd, posp2, velrho2, velrhom12,
              code2, idp2, posd2)
    for c in range(ncells1 * (1 - stable)):
        offs[c] = starts[c]
    for i in range(ntot * (1 - stable)):
        d = ti.atomic_add(offs[hashes[i]], 1)
        _copy(i, d, posp, velrho, velrhom1, code, idp, posd, posp2, velrho2, velrhom12, code2, idp2, posd2)


# the arrays the sort moves, in this order; posd is the positions in float64 (the master copy: posp's x, y, z are
# its rounding, which the pair passes read; see steps.update)
PARTICLE_BUFFERS = ("posp", "velrho", "velrhom1", "code", "idp", "posd")


class CellList:
    """Device buffers of the cell-linked list for ``ntot`` particles on ``grid``."""

    def __init__(self, grid: CellGrid3, ntot: int, stable: bool) -> None:
        self.grid = grid
        self.ntot = ntot
        self.stable = stable
        nc1 = 2 * grid.ncells + 1
        self.nblocks = (nc1 + SCAN_BLOCK - 1) // SCAN_BLOCK
        self.hashes = ti.ndarray(ti.i32, shape=ntot)
        self.nrank = ntot if stable else 1
        self.rank = ti.ndarray(ti.i32, shape=self.nrank)  # each particle's rank in its key (the stable sort)
        self.counts = ti.ndarray(ti.i32, shape=nc1)
        self.starts = ti.ndarray(ti.i32, shape=nc1 + 1)
        self.offs = ti.ndarray(ti.i32, shape=nc1)
        self.blocks = ti.ndarray(ti.i32, shape=self.nblocks)

    @property
    def nbytes(self) -> int:
        """Bytes held by the grid and sort buffers."""
        return 4 * (self.ntot + self.nrank + 3 * (2 * self.grid.ncells + 1) + 1 + self.nblocks)

    def steps(self) -> list[tuple[Callable, tuple[str, ...]]]:
        """The sort's launches for a :class:`~hyparshield.fluid.sph.solver.launch.LaunchPlan`: it reads the particle
        buffers named ``a_posp`` … ``a_idp`` (:data:`PARTICLE_BUFFERS`) and writes them sorted by cell into
        ``b_posp`` … ``b_idp``; the other names are those of :meth:`values`."""
        a = tuple(f"a_{k}" for k in PARTICLE_BUFFERS)
        b = tuple(f"b_{k}" for k in PARTICLE_BUFFERS)
        return [(_hash, ("a_posp", "a_code", "hashes", "counts", "rank", "ntot", "lo0", "lo1", "lo2", "inv_csx",
                         "inv_csy", "inv_cs", "nx", "ny", "nz", "stable")),
                (_scan, ("counts", "starts", "blocks", "nkeys", "nblocks")),
                (_scatter, ("hashes", "starts", "offs", "rank", *a, *b, "ntot", "nkeys", "stable"))]

    def values(self) -> dict[str, Any]:
        """The sort's launch arguments other than the particle buffers, by name."""
        g = self.grid
        return {"hashes": self.hashes, "rank": self.rank, "counts": self.counts, "starts": self.starts,
                "offs": self.offs, "blocks": self.blocks, "ntot": self.ntot, "lo0": g.lo[0], "lo1": g.lo[1],
                "lo2": g.lo[2], "inv_csx": 1.0 / g.csx, "inv_csy": 1.0 / g.csy, "inv_cs": 1.0 / g.cs,
                "nx": g.nx, "ny": g.ny, "nz": g.nz,
                "nkeys": 2 * g.ncells + 1, "nblocks": self.nblocks, "stable": int(self.stable)}
