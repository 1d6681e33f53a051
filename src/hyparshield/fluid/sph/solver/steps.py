"""The SPH time-step kernels: the Verlet update, the symplectic predictor and corrector, the state of a fluid
or boundary particle after a step (Tait's equation of state, the out-of-bounds rule), the panel's force bins
and the flow statistics. :class:`~hyparshield.fluid.sph.solver.wcsph.Solver` launches them; the pair interactions
are in :mod:`~hyparshield.fluid.sph.solver.symmetric` (CPU) and the solver's gather pass (CUDA).

References:

- the Verlet scheme: Verlet L. (1967). Computer "experiments" on classical fluids. I. Thermodynamical properties
  of Lennard-Jones molecules. *Phys. Rev.* 159, 98–103, doi:10.1103/PhysRev.159.98;
- the symplectic scheme, as DualSPHysics cites it: Leimkuhler B.J., Reich S., Skeel R.D. (1996). Integration
  methods for molecular dynamics. IMA Volumes in Mathematics and its Applications, Springer,
  doi:10.1007/978-1-4612-4066-2_10; its density update ρⁿ⁺¹ = ρⁿ (2 − ε)/(2 + ε) as DualSPHysics' documentation
  takes it from Monaghan J.J. (2005). Smoothed particle hydrodynamics. *Rep. Prog. Phys.* 68, 1703–1759;
- Tait's equation of state in weakly compressible SPH: Monaghan J.J. (1994). Simulating free surface flows with
  SPH. *J. Comput. Phys.* 110, 399–406, doi:10.1006/jcph.1994.1034;
- the Shepard-corrected interpolation of :func:`probe_pressure`: Shepard D. (1968). A two-dimensional
  interpolation function for irregularly-spaced data. Proc. 23rd ACM National Conference, 517–524,
  doi:10.1145/800186.810616.

(No ``from __future__ import annotations``: Taichi reads the kernels' annotations as objects.)"""

import taichi as ti

from hyparshield.fluid.sph.solver import params as pm
from hyparshield.fluid.sph.solver.kernels import wendland
from hyparshield.fluid.sph.solver.neighbours import DEAD, FLUID


@ti.func
def press(rho, prm: ti.template()):
    """Tait's P = B((ρ/ρ0)^γ − 1) (Pa); the default γ = 7 by multiplication (a pow call per particle takes
    most of the update kernel's time)."""
    x = rho * prm[pm.I_INV_RHO0]
    xg = x
    if prm[pm.I_GAMMA] == 7.0:
        x2 = x * x
        xg = x2 * x2 * x2 * x
    else:
        xg = ti.pow(x, prm[pm.I_GAMMA])
    return prm[pm.I_BPRESS] * (xg - 1.0)



@ti.func
def _reset_counters(counters: ti.template()):
    """Zero the runaway and NaN counters of an update kernel (its first, one-iteration loop)."""
    for _ in range(1):
        counters[0] = 0
        counters[1] = 0


@ti.func
def _moved(posd: ti.template(), i, dx, dy, dz):
    """Particle i's position (float64, m) moved by (dx, dy, dz) (m): the sum taken in float64.

    Why float64: a step moves a slow particle far less than float32 resolves at its coordinate
    (at dp = 0.1 m, dt = 1.6e-4 s, a particle at 1 mm/s moves 1.6e-7 m a step; float32 spaces its numbers
    2.4e-7 m apart from z = 2 m, 4.8e-7 m from 4 m). Summed in float32 the step is rounded to a whole
    spacing: the particle does not move at all, or moves at up to twice its speed. In the 7.4 m column at
    0.5 s, 35 % of the fluid's coordinates did not move in a step and the median increment was 28 % wrong
    (``benchmarks/bench_sph_stability.py rounding``); in float64 none and 0 %. DualSPHysics keeps positions
    in double precision too. The pair passes read the positions rounded to float32 (posp)."""
    p = posd[i]
    return (p[0] + ti.cast(dx, ti.f64), p[1] + ti.cast(dy, ti.f64), p[2] + ti.cast(dz, ti.f64))


@ti.func
def wrap_y(py, prm: ti.template()):
    """A float64 y (m) back into the periodic period [lo1, lo1 + ly) when y is periodic (ly > 0), else y."""
    if prm[pm.I_LY] > 0.0:
        ly = ti.cast(prm[pm.I_LY], ti.f64)
        py -= ly * ti.floor((py - ti.cast(prm[pm.I_LO1], ti.f64)) / ly)
    return py


@ti.func
def _set_fluid_state(i, vx, vy, vz, rho_new, px, py, pz, velrho: ti.template(), posp: ti.template(),
                     posd: ti.template(), prm: ti.template(), counters: ti.template(), code: ti.template()):
    """Store fluid particle i's new velocity, density, position (float64 px, py, pz in posd, their rounding in
    posp) and pressure, then exclude it if the new state is NaN (counters[1]) or a runaway (counters[0])."""
    py = wrap_y(py, prm)
    velrho[i] = ti.Vector([vx, vy, vz, rho_new])
    posd[i] = ti.Vector([px, py, pz, 0.0])
    posp[i] = ti.Vector([px, py, pz, press(rho_new, prm)])
    if rho_new != rho_new or px != px or py != py or pz != pz:
        ti.atomic_add(counters[1], 1)
        code[i] = DEAD
    elif (rho_new < prm[pm.I_RHO_MIN] or rho_new > prm[pm.I_RHO_MAX] or px < prm[pm.I_LO0] or px > prm[pm.I_HI0]
          or py < prm[pm.I_LO1] or py > prm[pm.I_HI1] or pz < prm[pm.I_LO2] or pz > prm[pm.I_HI2]):
        ti.atomic_add(counters[0], 1)
        code[i] = DEAD


@ti.func
def _set_boundary_density(i, rho_new, velrho: ti.template(), posp: ti.template(), prm: ti.template(),
                          counters: ti.template()):
    """A boundary particle's new density, raised to ρ0 (DualSPHysics), and its pressure; NaN counted."""
    if rho_new != rho_new:
        ti.atomic_add(counters[1], 1)
    rho_b = ti.max(rho_new, prm[pm.I_RHO0])
    velrho[i][3] = rho_b
    posp[i][3] = press(rho_b, prm)


@ti.kernel
def update(posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
            velrhom1: ti.types.ndarray(ndim=1), acerho: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1),
            starts: ti.types.ndarray(ndim=1), prm: ti.types.ndarray(ndim=1), counters: ti.types.ndarray(ndim=1),
            ncells: ti.i32, dt: float, euler: ti.i32, damp: float, aux: ti.types.ndarray(ndim=1), use_delta: ti.i32,
            posd: ti.types.ndarray(ndim=1)):
    """The Verlet step (METHOD §4.1): ρⁿ⁺¹ = ρⁿ⁻¹ + 2dt dρ/dt, vⁿ⁺¹ = vⁿ⁻¹ + 2dt a, rⁿ⁺¹ = rⁿ + dt vⁿ + dt²a/2, or
    with ``euler`` the forward Euler step from n; ``damp`` multiplies the new velocities.

    With δ-SPH (``use_delta``: aux[i][0] holds fluid particle i's δ term D, already in dρ/dt) the diffusion
    is taken as a forward Euler step of dt on both leapfrog levels: ρⁿ⁺¹ = ρⁿ⁻¹ + 2dt (dρ/dt − D) + dt D and
    the ρⁿ kept for the next step + dt D. A leapfrog step of a diffusion grows its odd mode by about the
    diffusion's own rate (for the lattice's shortest density wave 2δ hs c0 (π/dp)², 2,300/s at dp = 0.1 m
    and δ = 0.1, which the Euler step every 200 steps cannot undo); split so, one mode decays as
    1 − dt·rate and the other is the leapfrog's neutral −1, which the Euler steps damp."""
    _reset_counters(counters)
    n = starts[2 * ncells]
    for i in range(n):
        a = acerho[i]
        v = velrho[i]
        vm = velrhom1[i]
        d = 0.0
        if use_delta and code[i] == FLUID and not euler:
            d = aux[i][0]
        rho_new = vm[3] + 2.0 * dt * a[3] - dt * d
        if euler:
            rho_new = v[3] + dt * a[3]
        if code[i] == FLUID:
            vn = ti.Vector([vm[0] + 2.0 * dt * a[0], vm[1] + 2.0 * dt * a[1], vm[2] + 2.0 * dt * a[2]])
            if euler:
                vn = ti.Vector([v[0] + dt * a[0], v[1] + dt * a[1], v[2] + dt * a[2]])
            hdt2 = 0.5 * dt * dt
            px, py, pz = _moved(posd, i, dt * v[0] + hdt2 * a[0], dt * v[1] + hdt2 * a[1], dt * v[2] + hdt2 * a[2])
            velrhom1[i] = ti.Vector([v[0] * damp, v[1] * damp, v[2] * damp, v[3] + dt * d])
            _set_fluid_state(i, vn[0] * damp, vn[1] * damp, vn[2] * damp, rho_new, px, py, pz, velrho, posp, posd,
                             prm, counters, code)
        else:
            velrhom1[i][3] = v[3]
            _set_boundary_density(i, rho_new, velrho, posp, prm, counters)


@ti.kernel
def sym_predict(posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
                 velrhom1: ti.types.ndarray(ndim=1), acerho: ti.types.ndarray(ndim=1),
                 code: ti.types.ndarray(ndim=1), starts: ti.types.ndarray(ndim=1), prm: ti.types.ndarray(ndim=1),
                 counters: ti.types.ndarray(ndim=1), ncells: ti.i32, dt: float, posd: ti.types.ndarray(ndim=1)):
    """Symplectic half step: keep (vⁿ, ρⁿ) in velrhom1, advance v, ρ and r by dt/2 with the forces at n."""
    _reset_counters(counters)
    n = starts[2 * ncells]
    for i in range(n):
        a = acerho[i]
        v = velrho[i]
        velrhom1[i] = v
        rho_h = v[3] + 0.5 * dt * a[3]
        if code[i] == FLUID:
            px, py, pz = _moved(posd, i, 0.5 * dt * v[0], 0.5 * dt * v[1], 0.5 * dt * v[2])
            _set_fluid_state(i, v[0] + 0.5 * dt * a[0], v[1] + 0.5 * dt * a[1], v[2] + 0.5 * dt * a[2], rho_h, px,
                             py, pz, velrho, posp, posd, prm, counters, code)
        else:
            _set_boundary_density(i, rho_h, velrho, posp, prm, counters)


@ti.kernel
def sym_correct(posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
                 velrhom1: ti.types.ndarray(ndim=1), acerho: ti.types.ndarray(ndim=1),
                 code: ti.types.ndarray(ndim=1), starts: ti.types.ndarray(ndim=1), prm: ti.types.ndarray(ndim=1),
                 counters: ti.types.ndarray(ndim=1), ncells: ti.i32, dt: float, damp: float,
                 posd: ti.types.ndarray(ndim=1)):
    """Symplectic full step with the forces at n + 1/2 (DualSPHysics' corrector).

    vⁿ⁺¹ = vⁿ + dt a, r from n + 1/2 on by dt/2 vⁿ⁺¹ (so rⁿ⁺¹ = rⁿ + dt (vⁿ + vⁿ⁺¹)/2), and
    ρⁿ⁺¹ = ρⁿ (2 − ε)/(2 + ε) with ε = −(dρ/dt) dt / ρⁿ⁺¹ᐟ².
    """
    _reset_counters(counters)
    n = starts[2 * ncells]
    for i in range(n):
        a = acerho[i]
        vh = velrho[i]
        vm = velrhom1[i]
        eps = -a[3] / vh[3] * dt
        rho_new = vm[3] * (2.0 - eps) / (2.0 + eps)
        if code[i] == FLUID:
            vx = (vm[0] + dt * a[0]) * damp
            vy = (vm[1] + dt * a[1]) * damp
            vz = (vm[2] + dt * a[2]) * damp
            px, py, pz = _moved(posd, i, 0.5 * dt * vx, 0.5 * dt * vy, 0.5 * dt * vz)
            _set_fluid_state(i, vx, vy, vz, rho_new, px, py, pz, velrho, posp, posd, prm, counters, code)
        else:
            _set_boundary_density(i, rho_new, velrho, posp, prm, counters)


@ti.kernel
def panel_forces(acerho: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1),
                 starts: ti.types.ndarray(ndim=1), bins: ti.types.ndarray(ndim=2), mass: ti.f64, ncells: ti.i32,
                 mode: ti.template()):
    """bins[b] = the force (N) of the fluid on the particles whose code is bin b: m·(du/dt, dv/dt) summed, into
    ``bins`` zeroed by the caller (a host array's fill costs 0.03 ms, a loop of the kernel's own about 0.3: a task's
    hand-over to the threads; bench_sph_recorder.py).

    ``mode`` 0: one particle at most a bin (every panel particle its own bin), assigned in parallel on either
    backend; for bins of several particles, 1: summed in one serial loop (the same order every run, the CPU) or 2:
    summed with atomics (CUDA). Modes 0 and 1 give the same bits where each bin has one particle."""
    n = starts[2 * ncells]
    if ti.static(mode == 0):
        for i in range(n):
            c = code[i]
            if c >= 0:
                a = acerho[i]
                for k in ti.static(range(3)):
                    bins[c, k] = mass * ti.cast(a[k], ti.f64)
    elif ti.static(mode == 1):
        for _ in range(1):
            for i in range(n):
                c = code[i]
                if c >= 0:
                    a = acerho[i]
                    for k in ti.static(range(3)):
                        bins[c, k] += mass * ti.cast(a[k], ti.f64)
    else:
        for i in range(n):
            c = code[i]
            if c >= 0:
                a = acerho[i]
                for k in ti.static(range(3)):
                    ti.atomic_add(bins[c, k], mass * ti.cast(a[k], ti.f64))


@ti.kernel
def flow_stats(velrho: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1), starts: ti.types.ndarray(ndim=1),
                out: ti.types.ndarray(ndim=1), ncells: ti.i32, block: ti.template()):
    """out = [Σ |v|², max |v|²] over the live fluid particles (m²/s²), reduced per ``block`` particles."""
    for _ in range(1):
        out[0] = 0.0
        out[1] = 0.0
    n = starts[2 * ncells]
    for b in range((n + block - 1) // block):
        s = 0.0
        m = 0.0
        for i in range(b * block, ti.min(b * block + block, n)):
            if code[i] == FLUID:
                v = velrho[i]
                v2 = ti.cast(v[0] * v[0] + v[1] * v[1] + v[2] * v[2], ti.f64)
                s += v2
                m = ti.max(m, v2)
        ti.atomic_add(out[0], s)
        ti.atomic_max(out[1], m)


@ti.kernel
def move_boundary(posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
                  code: ti.types.ndarray(ndim=1), n: ti.i32, which: ti.i32, dx: float, vx: float,
                  posd: ti.types.ndarray(ndim=1)):
    """Translate the boundary particles of code ``which`` by dx (m) along x and give them the velocity vx (m/s)
    (a prescribed motion: their pair forces then see the moving wall). It visits all n particles, not the
    live count of the last sort, which a solver just loaded from a checkpoint has not made yet."""
    for i in range(n):
        if code[i] == which:
            x = posd[i][0] + ti.cast(dx, ti.f64)
            posd[i][0] = x
            posp[i][0] = x
            velrho[i][0] = vx


@ti.kernel
def damp_zone(posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
              velrhom1: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1), n: ti.i32, x0: float, x1: float,
              rate_dt: float):
    """A damping (sponge) zone from x0 to x1 (m; x1 < x0 for one that faces −x): fluid velocities are
    multiplied by exp(−rate·dt·f²), f the fraction of the way from x0 to x1 (1 beyond x1), so the damping
    grows smoothly from nothing and reflects little itself."""
    inv = 1.0 / (x1 - x0)
    for i in range(n):
        if code[i] == FLUID:
            f = (posp[i][0] - x0) * inv
            if f > 0.0:
                f = ti.min(f, 1.0)
                d = ti.exp(-rate_dt * f * f)
                v = velrho[i]
                velrho[i] = ti.Vector([v[0] * d, v[1] * d, v[2] * d, v[3]])
                vm = velrhom1[i]
                velrhom1[i] = ti.Vector([vm[0] * d, vm[1] * d, vm[2] * d, vm[3]])


@ti.kernel
def column_volume(posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
                  code: ti.types.ndarray(ndim=1), n: ti.i32, x: float, hs: float, mass: float,
                  out: ti.types.ndarray(ndim=1)):
    """out[0] = Σj (m/ρj) W1(xj − x) over the fluid particles (m³/m: the water's volume per metre along x at x,
    with the 1-D Wendland kernel α (1 − q/2)⁴ (2q + 1), α = 3/(4 hs)); divided by the wetted width it is the
    depth there (the device-side twin of :func:`hyparshield.fluid.sph.flume.gauges.water_depth`)."""
    for _ in range(1):
        out[0] = 0.0
    a = 3.0 / (4.0 * hs)
    for i in range(n):
        if code[i] == FLUID:
            q = ti.abs(posp[i][0] - x) / hs
            if q < 2.0:
                ti.atomic_add(out[0], ti.cast(mass / velrho[i][3] * wendland(q, a), ti.f64))


@ti.kernel
def probe_pressure(posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
                   code: ti.types.ndarray(ndim=1), n: ti.i32, probes: ti.types.ndarray(ndim=2), nprobe: ti.i32,
                   hs: float, awen: float, mass: float, ly: float, out: ti.types.ndarray(ndim=2)):
    """Kernel sums at each probe point j (``probes`` (P, 3) m) over the fluid particles within 2 hs:
    out[j] = (Σ Pj Vj W, Σ Vj W), Vj = m/ρj, W the Wendland kernel of normalisation ``awen``; y taken to the
    nearest image over a period ``ly`` (m, 0: none). The Shepard-corrected pressure is out[j, 0] / out[j, 1],
    as DualSPHysics' MeasureTool interpolates. Only the fluid counts: a DBC boundary particle's pressure is no
    measure of the wall's (where a wave runs up a wall, the wall particles' pressure spikes to several times
    the water's while the fluid keeps about 1.5 hs away: a one-off diagnostic on the 2-D standing wave of
    benchmarks/bench_flume.py wall, not kept as a script)."""
    for j in range(nprobe):
        out[j, 0] = 0.0
        out[j, 1] = 0.0
    for i in range(n):
        if code[i] == FLUID:
            p = posp[i]
            vol = mass / velrho[i][3]
            for j in range(nprobe):
                dx = p[0] - probes[j, 0]
                dy = p[1] - probes[j, 1]
                dz = p[2] - probes[j, 2]
                if ly > 0.0:
                    dy -= ly * ti.round(dy / ly)
                q = ti.sqrt(dx * dx + dy * dy + dz * dz) / hs
                if q < 2.0:
                    w = ti.cast(vol * wendland(q, awen), ti.f64)
                    ti.atomic_add(out[j, 0], w * ti.cast(p[3], ti.f64))
                    ti.atomic_add(out[j, 1], w)
