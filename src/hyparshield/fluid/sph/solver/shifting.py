"""Particle shifting: fluid particles moved down the gradient of their concentration (Lind et al. 2012).

Every ``shift_every`` steps each fluid particle i with full kernel support is moved by

    δri = −D ∇Ci,   ∇Ci = Σj Vj ∇iWij,   Vj = mj/ρj (m³),   D = A · hs · U · Δt   (m²),

over all its neighbours, fluid and boundary. Δt is the time since the last shift (s), U = c0/coefsound =
sqrt(g·hswl) the case's reference speed (m/s) and A the ``[sph] shifting`` coefficient (dimensionless;
DualSPHysics' ``ShiftCoef`` is A with the particle's own speed in place of U, Skillen et al. 2013, which
leaves water at rest unshifted; Sun et al.'s (2017) δ+-SPH takes D = CFL·Ma·(2hs)² per step, the same
form with A = 4 and U the largest expected speed). Only the positions change: velocity and density are
kept, as in DualSPHysics.

Near the free surface the kernel is truncated and ∇C points into the water, so shifting would pull the
surface layer out of it; there Lind et al. keep only the shift along the surface, and the normal there
is ∇C's own direction, so nothing is left. Particles whose divergence of position
divri = −Σj Vj (ri − rj)·∇iWij falls short of :data:`SURFACE` times the full lattice's own
(:func:`lattice_divergence`: about 3 in 3-D, 2 in 2-D) are not moved. At hs = 1.386 dp in 3-D the cubic
lattice's layers under a free surface have 2.02, 2.86 and then the full 2.97, the threshold 2.92; in 2-D
at hs = 2 dp the flume's have 1.18, 1.63, 1.94 and then the full 2.00, the threshold 1.97.

Why (benchmarks/RESULTS.md "SPH — the start lattice: the candidates on the column"): the cubic start lattice under
the hydrostatic gradient grows a disturbance — lines of the lattice slipping along themselves — after
some seconds, whatever the smoothing length; shifting pulls a slipping particle back towards an even
concentration long before the slip grows.

References:

- Lind S.J., Xu R., Stansby P.K., Rogers B.D. (2012). Incompressible smoothed particle hydrodynamics for
  free-surface flows: a generalised diffusion-based algorithm for stability and validations for impulsive flows
  and propagating waves. *J. Comput. Phys.* 231(4), 1499–1523, doi:10.1016/j.jcp.2011.10.027 (the Fickian shift
  and its free-surface treatment);
- Skillen A., Lind S., Stansby P.K., Rogers B.D. (2013). Incompressible smoothed particle hydrodynamics (SPH)
  with reduced temporal noise and generalised Fickian smoothing applied to body–water slam and efficient
  wave–body interaction. *Comput. Methods Appl. Mech. Eng.* 265, 163–173, doi:10.1016/j.cma.2013.05.017
  (DualSPHysics' form of D);
- Sun P.N., Colagrossi A., Marrone S., Zhang A.M. (2017). The δplus-SPH model: simple procedures for a further
  improvement of the SPH scheme. *Comput. Methods Appl. Mech. Eng.* 315, 25–49, doi:10.1016/j.cma.2016.10.028;
- the divergence of position as the free-surface test, as DualSPHysics' documentation attributes it: Lee E.-S.,
  Moulinec C., Xu R., Violeau D., Laurence D., Stansby P. (2008). Comparisons of weakly compressible and truly
  incompressible algorithms for the SPH mesh free particle method. *J. Comput. Phys.* 227(18), 8417–8436.

(No ``from __future__ import annotations``: Taichi reads the kernels' annotations as objects.)
"""

import functools
from collections.abc import Callable

import numpy as np
import taichi as ti

from hyparshield.fluid.sph.solver import params as pm
from hyparshield.fluid.sph.solver.kernels import alpha_d, grad_factor
from hyparshield.fluid.sph.solver.neighbours import FLUID
from hyparshield.fluid.sph.solver.steps import wrap_y
from hyparshield.fluid.sph.solver.sums import fluid_sum_kernel

SURFACE = 0.985  # the fraction of the full lattice's divergence of position below which a particle is not shifted


def lattice_divergence(dp: float, hs: float, dim: int = 3) -> float:
    """divr = −Σj Vj (ri − rj)·∇iWij of a particle inside the full cubic lattice of spacing dp (m), Vj = dp^dim,
    with the Wendland kernel of smoothing length hs (m): the value that full kernel support gives
    (dimensionless; dim in 3-D and 2-D up to the lattice's quadrature error)."""
    k = int(np.ceil(2.0 * hs / dp))
    ax = np.arange(-k, k + 1) * dp
    r = np.stack(np.meshgrid(*([ax] * dim), indexing="ij"), axis=-1).reshape(-1, dim)
    r2 = (r * r).sum(axis=1)
    q = np.sqrt(r2) / hs
    m = (q < 2.0) & (r2 > 0)
    f = -5.0 * alpha_d(hs, dim) * (1.0 - 0.5 * q[m]) ** 3 / hs**2
    return float(-(dp**dim) * (f * r2[m]).sum())


@ti.func
def _gradient_pair(vi, vj, drx, dry, drz, r2, prm: ti.template()):
    """(Vj ∇iWij, −Vj (ri − rj)·∇iWij) of one pair: its share of ∇Ci and of divri."""
    fv = grad_factor(ti.sqrt(r2) / prm[pm.I_H], prm[pm.I_BWEN]) * prm[pm.I_MASS] / vj[3]
    return ti.Vector([fv * drx, fv * dry, fv * drz, -fv * r2])


@ti.func
def _shift_of(s, coef, surface):
    """(δx, δy, δz, divri): δ = −coef ∇Ci where divri ≥ surface, else 0."""
    g = ti.select(s[3] < surface, 0.0, -coef)
    return ti.Vector([g * s[0], g * s[1], g * s[2], s[3]])


@functools.cache
def shift_kernel(nd: int, periodic: bool = False) -> Callable:
    """The kernel ``shift(posp, velrho, code, starts, out, prm, nx, ny, nz, ndx, coef, surface)`` for reach
    ``nd`` (cells per 2 hs) and, with ``periodic``, y periodic: out[i] = (δx, δy, δz, divri) of each live
    fluid particle over all its neighbours (δ = −coef·∇Ci where divri ≥ surface, else 0; coef = D in m²), 0 for
    boundary particles (:func:`sums.fluid_sum_kernel`)."""
    return fluid_sum_kernel(nd, periodic, True, _gradient_pair, _shift_of)


@ti.kernel
def apply(posp: ti.types.ndarray(ndim=1), out: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1),
          starts: ti.types.ndarray(ndim=1), prm: ti.types.ndarray(ndim=1), ncells: ti.i32,
          posd: ti.types.ndarray(ndim=1)):
    """Add each live fluid particle's shift out[i][:3] (m) to its position, in float64 (posd; posp its rounding;
    y back into a periodic period)."""
    n = starts[2 * ncells]
    for i in range(n):
        if code[i] == FLUID:
            p = posd[i]
            s = out[i]
            q = ti.Vector([p[0] + ti.cast(s[0], ti.f64), wrap_y(p[1] + ti.cast(s[1], ti.f64), prm),
                           p[2] + ti.cast(s[2], ti.f64), 0.0])
            posd[i] = q
            posp[i] = ti.Vector([q[0], q[1], q[2], posp[i][3]])

