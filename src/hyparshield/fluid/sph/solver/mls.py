"""The shield's pressure by moving least squares on the solver's own cell list (3-D; issue 37, version 0.17.3).

:func:`hyparshield.fluid.sph.loads.probes.mls_pressure` fits p(x) ≈ a + b·(xj − x) to the fluid particles within
2 hs of each point, weighted by Vj W, in numpy and SciPy: the fluid's state copied to the host, a k-d tree, the fit
in blocks (0.58 s a sample at the validation tank's 28,480 points at dp = 0.1 m, 31 samples in its converging
run). :func:`mls_fit` is the same fit as one parallel loop over the points on the solver's buffers: each point
gathers its candidates from the rows of the cell grid within ``reach`` of it, in cell order, and sums the normal
equations in float64 from the float64 positions (``posd``). Its rules are :func:`mls_pressure`'s: the Shepard
average where fewer than ``min_fit`` particles are within 2 hs, 0 where the kernel sum ΣVjW is below ``dry``, the
fit only where its Gram matrix's determinant exceeds 1e-12 (ΣVjW)⁴, never below 0. The sums come in another order
than the k-d tree's (by distance), so the pressures agree with it to round-off (tests/test_probes.py).

The cell list is the last interaction's: the particles have moved once since (the update, and any shift), by far
less than hs (a CFL step moves a particle by CFL·hs·|v|/(c0 + …) plus dt²|a|/2 ≤ CFL² hs/2), so a ``reach`` of
3 hs finds every particle now within 2 hs. Only fluid particles count, and y is not taken periodic (as
:func:`mls_pressure`). (No ``from __future__ import annotations``: Taichi reads the kernels' annotations as
objects.)
"""

import taichi as ti

from hyparshield.fluid.sph.solver.kernels import wendland
from hyparshield.fluid.sph.solver.neighbours import FLUID


@ti.kernel
def mls_fit(posd: ti.types.ndarray(ndim=1), posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
            code: ti.types.ndarray(ndim=1), starts: ti.types.ndarray(ndim=1), points: ti.types.ndarray(ndim=2),
            npts: ti.i32, out: ti.types.ndarray(ndim=1), lo0: ti.f64, lo1: ti.f64, lo2: ti.f64, csx: ti.f64,
            csy: ti.f64, cs: ti.f64, nx: ti.i32, ny: ti.i32, nz: ti.i32, hs: ti.f64, awen: ti.f64, mass: ti.f64,
            reach: ti.f64, dry: ti.f64, min_fit: ti.i32, rows: ti.template()):
    """Pressure (Pa) at each of the ``npts`` points (``points`` (P, 3) m) into ``out``: the linear MLS fit of the
    fluid particles within 2 hs (m), weighted by Vj W (Vj = m/ρj, W the Wendland kernel of normalisation
    ``awen``), on a grid of lower corner (lo0, lo1, lo2) m, cells csx × csy × cs m, nx × ny × nz cells; the
    candidates are the fluid keys of the (y, z) rows within ``rows`` cells of the point's whose nearest distance is
    below ``reach`` (m), in the x cells within ``reach``."""
    ncells = nx * ny * nz
    for k in range(npts):
        px = points[k, 0]
        py = points[k, 1]
        pz = points[k, 2]
        iy = ti.cast(ti.floor((py - lo1) / csy), ti.i32)
        iz = ti.cast(ti.floor((pz - lo2) / cs), ti.i32)
        s0 = ti.f64(0.0)  # (a bare 0.0 is the default float, f32 on the solver's precision)
        s1 = ti.Vector([0.0, 0.0, 0.0], dt=ti.f64)
        s2 = ti.Matrix.zero(ti.f64, 3, 3)
        b0 = ti.f64(0.0)
        b1 = ti.Vector([0.0, 0.0, 0.0], dt=ti.f64)
        near = 0
        for dz in ti.static(range(-rows, rows + 1)):
            for dy in ti.static(range(-rows, rows + 1)):
                cy = iy + dy
                cz = iz + dz
                if 0 <= cy < ny and 0 <= cz < nz:
                    ddy = ti.max(lo1 + cy * csy - py, ti.f64(0.0), py - (lo1 + (cy + 1) * csy))
                    ddz = ti.max(lo2 + cz * cs - pz, ti.f64(0.0), pz - (lo2 + (cz + 1) * cs))
                    d2 = ddy * ddy + ddz * ddz
                    if d2 < reach * reach:
                        w = ti.sqrt(reach * reach - d2)
                        xl = ti.max(ti.cast(ti.floor((px - w - lo0) / csx), ti.i32), 0)
                        xh = ti.min(ti.cast(ti.floor((px + w - lo0) / csx), ti.i32), nx - 1)
                        if xl <= xh:
                            row = (cz * ny + cy) * nx
                            for j in range(starts[ncells + row + xl], starts[ncells + row + xh + 1]):
                                if code[j] == FLUID:
                                    q = posd[j]
                                    r = ti.Vector([q[0] - px, q[1] - py, q[2] - pz], dt=ti.f64) / hs
                                    qq = r.norm()
                                    if qq < 2.0:
                                        wgt = mass / ti.cast(velrho[j][3], ti.f64) * wendland(qq, awen)
                                        pj = ti.cast(posp[j][3], ti.f64)
                                        s0 += wgt
                                        s1 += wgt * r
                                        s2 += wgt * r.outer_product(r)
                                        b0 += wgt * pj
                                        b1 += wgt * pj * r
                                        near += 1
        p = ti.f64(0.0)
        if s0 >= dry:
            p = b0 / s0  # the Shepard average
            if near >= min_fit:
                gram = ti.Matrix([[s0, s1[0], s1[1], s1[2]],
                                  [s1[0], s2[0, 0], s2[0, 1], s2[0, 2]],
                                  [s1[1], s2[1, 0], s2[1, 1], s2[1, 2]],
                                  [s1[2], s2[2, 0], s2[2, 1], s2[2, 2]]], dt=ti.f64)
                if ti.abs(gram.determinant()) > 1e-12 * s0 * s0 * s0 * s0:
                    p = (gram.inverse() @ ti.Vector([b0, b1[0], b1[1], b1[2]], dt=ti.f64))[0]
        out[k] = ti.max(p, ti.f64(0.0))
