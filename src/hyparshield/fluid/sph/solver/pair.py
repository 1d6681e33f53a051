"""The physics of one particle pair, shared by both interaction passes (METHOD §4.1).

For particles i and j at offset r = ri − rj (r² < 4hs²) with velocity
difference v = vi − vj, :func:`pair_terms` returns

* ``mp`` = mj (Pi/ρi² + Pj/ρj² + Rij fij⁴ + Γij): ai −= mp ∇iW, aj += mp ∇iW;
* ``arc`` = mj v·∇iW: the continuity term of both particles;
* ``fr`` = ∇iW = F(q) r (1/m⁴);
* ``dot_rr2`` = v·r/(r² + η²) (1/s), whose largest magnitude sets the CFL step.

Monaghan's viscosity Γij = −αij c̄ij hs (v·r)/(r² + η²)/ρ̄ij acts only where
v·r < 0 (a select, not a branch: a branch taken half the time mispredicts);
the tensile term uses DualSPHysics' coefficients (0.01 for P > 0, −0.2 for
P < 0). All arguments are scalars or small vectors, so the function inlines
into either pass without memory traffic.

References:

- the artificial viscosity: Monaghan J.J. (1992). Smoothed particle hydrodynamics. *Annu. Rev. Astron.
  Astrophys.* 30, 543–574, doi:10.1146/annurev.aa.30.090192.002551;
- the tensile correction: Monaghan J.J. (2000). SPH without a tensile instability. *J. Comput. Phys.* 159,
  290–311, doi:10.1006/jcph.2000.6439;
- δ-SPH's density diffusion (:func:`delta_term`): Molteni D., Colagrossi A. (2009). A simple procedure to improve
  the pressure evaluation in hydrodynamic context using the SPH. *Comput. Phys. Commun.* 180(6), 861–872,
  doi:10.1016/j.cpc.2008.12.004; its hydrostatic correction: Fourtakas G., Domínguez J.M., Vacondio R.,
  Rogers B.D. (2019). Local uniform stencil (LUST) boundary condition for arbitrary 3-D boundaries in parallel
  smoothed particle hydrodynamics (SPH) models. *Comput. Fluids* 190, 346–361, doi:10.1016/j.compfluid.2019.06.009.
"""

import taichi as ti

from hyparshield.fluid.sph.solver.kernels import grad_factor, wendland


@ti.func
def offset(pi, pj):
    """(dx, dy, dz, r²) of ri − rj for position vectors whose first three entries are x, y, z (m, m²)."""
    drx = pi[0] - pj[0]
    dry = pi[1] - pj[1]
    drz = pi[2] - pj[2]
    return drx, dry, drz, drx * drx + dry * dry + drz * drz


@ti.func
def min_image(d, period, inv_period):
    """An offset d (m; a scalar or a vector) brought to its nearest image along an axis of this period (m),
    given 1/period (written without ``-=``, which Taichi's vector types compile wrongly)."""
    return d - period * ti.round(d * inv_period)


@ti.func
def offset_periodic(pi, pj, ly, inv_ly):
    """:func:`offset` with y periodic of period ly (m): the nearest image (minimum image convention)."""
    drx = pi[0] - pj[0]
    dry = min_image(pi[1] - pj[1], ly, inv_ly)
    drz = pi[2] - pj[2]
    return drx, dry, drz, drx * drx + dry * dry + drz * drz


@ti.func
def tensile_coef(press):
    """Monaghan's (2000) tensile coefficient R/(P/ρ²): 0.01 for P > 0, −0.2 otherwise."""
    return ti.select(press > 0, 0.01, -0.2)


@ti.func
def pair_terms(drx, dry, drz, r2, dvx, dvy, dvz, rhoi, rhoj, prsi, tensi, csi, pj, a_ij, inv_h, h, mass,
               c0, eta2, awen, bwen, ovwdp, inv_rho0, use_tensile: ti.template()):
    """(mp, arc, frx, fry, frz, dot_rr2) of a pair; ``prsi`` = Pi/ρi², ``tensi`` = Ri, ``csi`` = ci, ``pj`` = Pj."""
    q = ti.sqrt(r2) * inv_h
    fac = grad_factor(q, bwen)
    frx = fac * drx
    fry = fac * dry
    frz = fac * drz
    dot = dvx * drx + dvy * dry + dvz * drz
    rsum = rhoi + rhoj
    inv = 1.0 / ((r2 + eta2) * rsum)  # one division for the CFL term and the viscosity
    dot_rr2 = dot * rsum * inv
    arc = mass * (dvx * frx + dvy * fry + dvz * frz)
    prsj = pj / (rhoj * rhoj)
    pij = prsi + prsj
    if ti.static(use_tensile):
        wab = wendland(q, awen) * ovwdp
        wab *= wab
        wab *= wab
        pij += wab * (tensi + prsj * tensile_coef(pj))
    rj = rhoj * inv_rho0
    cbar = 0.5 * (csi + c0 * rj * rj * rj)
    visc = 2.0 * a_ij * cbar * h * dot * inv  # α c̄ hs (v·r)/(r² + η²)/ρ̄
    pij = pij - ti.select(dot < 0, visc, 0.0)  # not -=: in Taichi's vector types, a -= b negates b as an integer
    return mass * pij, arc, frx, fry, frz, dot_rr2


@ti.func
def delta_term(drx, dry, drz, frx, fry, frz, r2, rhoi, rhoj, d2hc0, eta2, mass, dh):
    """δ-SPH density diffusion of i from j (kg/m³/s): 2δ hs c0 ((ρi − ρj) − dh) (r·∇W)/(r² + η²) mj/ρj.

    dh = 0 is Molteni & Colagrossi's (2009) term as DualSPHysics writes it (DDT 1); dh = ρ0 g·(ri − rj)/c0²,
    the hydrostatic part of ρi − ρj, is Fourtakas et al.'s (2019) (DDT 2), which diffuses only the density's
    departure from hydrostatic and so leaves water at rest alone (its ρ0[(1 + ρ0 g·r/B)^(1/γ) − 1] to first
    order, within 1e-3 of it at the kernel's reach)."""
    return d2hc0 * ((rhoi - rhoj) - dh) / rhoj * (drx * frx + dry * fry + drz * frz) / (r2 + eta2) * mass
