"""A laminar viscosity between fluid particles (Lo & Shao 2002; DualSPHysics' laminar term), split off the step.

Every :data:`EVERY` steps each fluid particle's velocity changes by

    Δvi = Δt Σj 4 ν mj (ri − rj)·∇iWij / ((ρi + ρj)(|ri − rj|² + η²)) (vi − vj)      (m/s)

over its fluid neighbours j, where Δt is the time since the last application (s) and ν the kinematic
viscosity (m²/s). Both of the Verlet scheme's velocity levels get the same Δv (as the settling damping
does), so the split adds no leapfrog mode. The term is antisymmetric in i and j, so momentum is kept, and
(r·∇W < 0) it only takes kinetic energy out of relative motion. As an explicit diffusion it is stable for
ν Δt Σj 4 mj |r·∇W|/((ρi + ρj)(r² + η²)) ≪ 1, about 4 ν Δt d/hs² (d the dimension): 0.005 at dp = 0.1 m with
the default ν, every 10 steps.

Why (issue 15, benchmarks/RESULTS.md "the start lattice: a laminar viscosity"): under the hydrostatic
gradient the cubic start lattice grows a disturbance in which lines of particles slide along themselves.
Between neighbours side by side such a slide has v·r = 0, so Monaghan's artificial viscosity, which acts
on v·r alone, does not see it, and neither does shifting (the concentration does not change). A laminar
term acts on v itself.

(No ``from __future__ import annotations``: Taichi reads the kernels' annotations as objects.)
"""

from collections.abc import Callable

import taichi as ti

from hyparshield.fluid.sph import params as pm
from hyparshield.fluid.sph.kernels import grad_factor
from hyparshield.fluid.sph.neighbours import FLUID, cell_of, row_range
from hyparshield.fluid.sph.pair import offset, offset_periodic

EVERY = 10  # steps between applications


def laminar_kernel(nd: int, periodic: bool = False) -> Callable:
    """The kernel ``laminar(posp, velrho, code, starts, out, prm, nx, ny, nz, ndx, coef)`` for reach ``nd`` (cells
    per 2 hs) and, with ``periodic``, y periodic: out[i][:3] = Δvi (m/s) of each live fluid particle for
    coef = ν Δt (m²), zero for boundary particles. It reads the sorted buffers and the cell starts of the
    last sort."""

    @ti.kernel
    def laminar(posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1),
                starts: ti.types.ndarray(ndim=1), out: ti.types.ndarray(ndim=1), prm: ti.types.ndarray(ndim=1),
                nx: ti.i32, ny: ti.i32, nz: ti.i32, ndx: ti.i32, coef: float):
        h, mass, bwen, eta2 = prm[pm.I_H], prm[pm.I_MASS], prm[pm.I_BWEN], prm[pm.I_ETA2]
        lo0, lo1, lo2, inv_cs = prm[pm.I_LO0], prm[pm.I_LO1], prm[pm.I_LO2], prm[pm.I_INV_CS]
        four_h2, inv_csx, cs = prm[pm.I_FOUR_H2], prm[pm.I_INV_CSX], prm[pm.I_CS]
        ly, inv_ly, csy, inv_csy = prm[pm.I_LY], prm[pm.I_INV_LY], prm[pm.I_CSY], prm[pm.I_INV_CSY]
        inv_h = 1.0 / h
        ncells = nx * ny * nz
        n = starts[2 * ncells]
        for i in range(n):
            gx = 0.0
            gy = 0.0
            gz = 0.0
            if code[i] == FLUID:
                pi = posp[i]
                vi = velrho[i]
                ix, iy, iz = cell_of(pi, lo0, lo1, lo2, inv_csx, inv_csy, inv_cs, nx, ny, nz)
                for dz in ti.static(range(-nd, nd + 1)):
                    cz = iz + dz
                    for dy in ti.static(range(-nd, nd + 1)):
                        cy = iy + dy
                        cym = cy
                        if ti.static(periodic):
                            cym = (cy + ny) % ny
                        if 0 <= cz < nz and 0 <= cym < ny:
                            row = (cz * ny + cym) * nx
                            xl, xh = row_range(pi, cy, cz, dy, dz, ix, lo0, lo1, lo2, cs, csy, inv_csx, four_h2,
                                               h, ndx, nx)
                            c_lo = row + xl
                            c_hi = row + ti.max(xh + 1, xl)
                            for j in range(starts[c_lo + ncells], starts[c_hi + ncells]):  # fluid keys only
                                _, _, _, r2 = offset(pi, posp[j])
                                if ti.static(periodic):
                                    _, _, _, r2 = offset_periodic(pi, posp[j], ly, inv_ly)
                                if r2 < four_h2 and r2 > 1e-18:
                                    vj = velrho[j]
                                    f = grad_factor(ti.sqrt(r2) * inv_h, bwen) * r2 * 4.0 * mass / (
                                        (vi[3] + vj[3]) * (r2 + eta2))
                                    gx += f * (vi[0] - vj[0])
                                    gy += f * (vi[1] - vj[1])
                                    gz += f * (vi[2] - vj[2])
            out[i] = ti.Vector([coef * gx, coef * gy, coef * gz, 0.0])

    return laminar


@ti.kernel
def apply(velrho: ti.types.ndarray(ndim=1), velrhom1: ti.types.ndarray(ndim=1), out: ti.types.ndarray(ndim=1),
          code: ti.types.ndarray(ndim=1), starts: ti.types.ndarray(ndim=1), ncells: ti.i32):
    """Add out[i][:3] (m/s) to the velocity of each live fluid particle, at both of the Verlet scheme's levels."""
    n = starts[2 * ncells]
    for i in range(n):
        if code[i] == FLUID:
            s = out[i]
            v = velrho[i]
            velrho[i] = ti.Vector([v[0] + s[0], v[1] + s[1], v[2] + s[2], v[3]])
            w = velrhom1[i]
            velrhom1[i] = ti.Vector([w[0] + s[0], w[1] + s[1], w[2] + s[2], w[3]])
