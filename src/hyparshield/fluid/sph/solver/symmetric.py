"""The interaction pass with each particle pair computed once (the CPU default).

The gather kernel in :mod:`gather` visits every pair twice, once from each
side. Here each pair is visited once and its contributions go to both
particles: the pressure, viscosity and tensile term is antisymmetric
(aj += m Πij ∇iW, ai −= m Πij ∇iW), the continuity term symmetric, and the
delta-SPH term is evaluated for both sides. That halves both the distance
checks and the full pair evaluations.

Writes to the other particle of a pair would race between threads, and
float atomics would make the sums depend on thread timing. Instead the work
is cut into units (one z cell row × every y row × a block of 2·ndx x cells)
and the units are coloured. A particle scans a half stencil: the rows
dz = 1…nd with every dy, the rows dz = 0, dy = 1…nd, and in its own row the
x cells ahead of it (the pairs j > i inside its own x cell), so a unit's
writes stay within its own z row and the nd rows above, and within ndx x
cells either side of its block. Units whose (x block, z) agree modulo
(2, nd + 1) never write the same particle, so one colour's units run in
parallel with no atomics on the sums, and every particle receives its sums
colour by colour, the 4 (nd = 1) colours in a fixed order. The units go to
whichever thread asks next (an atomic counter: Taichi's static split of a
loop leaves a core idle), which changes no sum. On the CPU the four colours
run in one launch (version 0.17.3): the units are handed out colour after
colour, and a unit first waits until its neighbours of earlier colours (the
only units that write its particles) are done, so that a thread that runs
out of a colour's units starts on the next colour's where they are free
rather than idling at the colour's end: 1.01–1.03× the interaction's speed,
bitwise the same (benchmarks/RESULTS.md, "The colours in one launch"). On
CUDA, where a waiting thread may stall its warp, each colour is a launch of
its own. Every sum is thus accumulated in the same order on every run
(bitwise reproducible on the CPU, resume included). (Units of one y row each
would make 12 colours: benchmarks/RESULTS.md, "fewer launches, one compute
graph, units handed out dynamically".)

Inside a unit the work is laid out for the CPU's SIMD lanes, which LLVM
fills on its own when a loop is simple enough: the candidates' distances
are tested in a loop that reads one position array per axis and writes
0/1 flags, the flagged pairs are appended to a batch without a branch, the
batch's partner data are copied into contiguous local arrays, and the batch's
physics runs in one loop whose only loads are contiguous and whose only stores
are to local arrays (then a scalar loop adds each pair's share to its j
particle). The largest |v·r/(r² + η²)| is kept as integer bits, because a
float max reduction stops the vectoriser. Measured against a scalar
scan-and-evaluate loop in the same run: 1.3–1.6× the particle-steps per second
(benchmarks/RESULTS.md, the section "the pair-once pass on SIMD lanes; a
symplectic scheme").

Why the copy (issue 37): the physics loop used to load posp[j] and velrho[j]
through the pair's index. Where Taichi's LLVM knows the host CPU (the Intel
Xeon of 0.3.0) it vectorised that loop with gathered loads; on a CPU it does
not know (the AMD Zen 5 of these machines, CPU family 26, which LLVM 15 names
"generic"), the cost model is plain x86-64's, which has no gather, and the
loop stayed scalar. With the partners' data copied first, the physics loop's
loads are contiguous and it runs on SIMD lanes on any x86-64 (4 lanes of
SSE there): 1.22–1.34× the particle-steps per second on the AMD EPYC
(benchmarks/RESULTS.md, "The partners' data copied before the physics").
The batch is padded to a multiple of :data:`VPAD` pairs with i paired with
itself (exact zeros), and its physics is written on VPAD-vectors of pairs
(issue 37, version 0.17.0): compiled with Taichi's vector types
(:func:`~hyparshield.fluid.sph.solver._ti.vector_types`, which
:class:`~hyparshield.fluid.sph.solver.launch.LaunchPlan` applies to the plans
holding this kernel) it runs on 8 lanes of the AVX-512 registers that LLVM's
own vectoriser does not plan for on this CPU: 1.12–1.16× the interaction's
speed in one process (benchmarks/RESULTS.md, "The physics on Taichi's vector
types"). Each (y, z) row's x range is found once for both key sets. The sums
of i come in the lanes' order, so the results agree with a scalar loop's to
round-off, not bitwise; run to run they stay bitwise the same.
"""

import functools
from collections.abc import Callable

import taichi as ti

from hyparshield.fluid.sph.solver import fused
from hyparshield.fluid.sph.solver import params as pm
from hyparshield.fluid.sph.solver.neighbours import FLUID, row_range
from hyparshield.fluid.sph.solver.pair import delta_term, min_image, pair_terms, tensile_coef


def colours(nd: int) -> list[tuple[int, int]]:
    """The colour offsets (x block, z row) of a grid with reach nd, in the fixed order they run."""
    return [(cx, cz) for cz in range(nd + 1) for cx in range(2)]


@ti.kernel
def zero(acerho: ti.types.ndarray(ndim=1), aux: ti.types.ndarray(ndim=1), stats: ti.types.ndarray(ndim=1),
         starts: ti.types.ndarray(ndim=1), ncells: ti.i32, use_delta: ti.i32):
    """Clear the accumulators of the live particles (and the δ-SPH ones when ``use_delta``) and the step
    statistics."""
    for _ in range(1):
        stats[0] = 0.0
        stats[1] = 0.0
        stats[2] = ti.cast(starts[2 * ncells], ti.f64)
    n = starts[2 * ncells]
    for i in range(n):
        acerho[i] = ti.Vector([0.0, 0.0, 0.0, 0.0])
        if use_delta:
            aux[i] = ti.Vector([0.0, 0.0])


BATCH = 128  # pairs gathered before their physics is evaluated in one loop
CHUNK = 64  # candidates whose distances are tested in one loop (a multiple of PAD)
# the distance loop runs to a multiple of PAD candidates (the extra ones masked off), so LLVM's vector
# loop, 8 lanes × 2, never falls back to its scalar remainder; the per-axis position arrays hold PAD
# entries more than there are particles (the same sums bitwise; measured about +5 % particle-steps/s,
# −11…+32 % run to run)
PAD = 16
VPAD = 8  # the physics loop's pairs are padded to a multiple of this (a divisor of BATCH)
assert BATCH % VPAD == 0, "a padded batch must fit the batch's local arrays"
BOUND_BIT = -2147483648  # 1 << 31 as i32: marks a pair index whose pair involves a boundary particle


def n_units(nx: int, nz: int, ndx: int) -> int:
    """The pair-once pass's units on an nx × · × nz grid with x reach ndx (its ``done`` flags): ⌈nx / 2ndx⌉ x blocks
    × nz z rows."""
    return -(-nx // (2 * ndx)) * nz


def _row_slot(nd: int, dy: int, dz: int) -> int:
    """Index of the half stencil's (y, z) row (dy, dz): dz = 0 rows first (dy = 0…nd), then dz = 1…nd."""
    return dy if dz == 0 else nd + 1 + (dz - 1) * (2 * nd + 1) + dy + nd


def n_ranges(nd: int) -> int:
    """Contiguous candidate ranges of a half stencil with reach nd: 2 key sets × its rows."""
    return 2 * (nd + 1 + nd * (2 * nd + 1))


@ti.kernel
def positions(posp: ti.types.ndarray(ndim=1), xs: ti.types.ndarray(ndim=1), ys: ti.types.ndarray(ndim=1),
              zs: ti.types.ndarray(ndim=1), starts: ti.types.ndarray(ndim=1), ncells: ti.i32):
    """Copy the sorted positions into one array per axis (m), which the candidate test reads (arrays of
    at least n + PAD entries: the test reads up to PAD − 1 entries past a range, and masks them off)."""
    for i in range(starts[2 * ncells]):
        p = posp[i]
        xs[i] = p[0]
        ys[i] = p[1]
        zs[i] = p[2]


@ti.func
def _lanes(a: ti.template(), k0):
    """Entries k0 … k0 + VPAD − 1 of the local array a as one VPAD-vector."""
    return ti.Vector([a[k0 + q] for q in ti.static(range(VPAD))])


@ti.func
def _put_lanes(a: ti.template(), k0, v):
    """The VPAD-vector v into entries k0 … k0 + VPAD − 1 of the local array a."""
    for q in ti.static(range(VPAD)):
        a[k0 + q] = v[q]


@ti.func
def _batch(jb: ti.template(), cnt, ox: ti.template(), oy: ti.template(), oz: ti.template(), oa: ti.template(),
           od: ti.template(), lb: ti.template(), gj: ti.template(), posp: ti.template(), velrho: ti.template(),
           prm: ti.template(), pi, vi, ity: ti.template(), use_tensile: ti.template(), use_delta: ti.template(),
           periodic: ti.template(), use_lam: ti.template()):
    """The physics of the first ``cnt`` gathered pairs of particle i (position·pressure pi, velocity·density vi)
    (the nearest periodic image in y when ``periodic``).

    Returns i's sums (ax, ay, az, ar, δ-SPH sum, boundary partners, max |v·r/(r² + η²)| as integer bits)
    and leaves j's share of each pair in ox, oy, oz, oa (and od, j's δ-SPH term). The partners' data are
    first copied into ``gj`` (eight local vectors: x, y, z, P, vx, vy, vz, ρ of each pair's j); the physics
    then takes VPAD pairs at a time as VPAD-vectors, whose loads and stores are contiguous (on the CPU,
    compiled with Taichi's vector types, it runs on SIMD lanes; see the module's docstring). With ``use_lam``
    it also sums the laminar viscosity's pair term (:func:`~hyparshield.fluid.sph.solver.fused.laminar_factor`)
    over fluid–fluid pairs, i's share last in the returned sums and j's (to be subtracted) in ``lb`` (three
    local vectors: x, y, z). Vector arithmetic here avoids ``-v``, ``abs(v)`` and ``-=``, which Taichi 1.7's
    vector types compile wrongly (:func:`~hyparshield.fluid.sph.solver._ti.vector_types`).
    """
    h, mass, c0 = prm[pm.I_H], prm[pm.I_MASS], prm[pm.I_C0]
    alpha, fvb, d2hc0, eta2 = prm[pm.I_ALPHA], prm[pm.I_FVB], prm[pm.I_DELTA2HC0], prm[pm.I_ETA2]
    awen, bwen, ovwdp, inv_rho0 = prm[pm.I_AWEN], prm[pm.I_BWEN], prm[pm.I_OVWDP], prm[pm.I_INV_RHO0]
    kx, ky, kz = prm[pm.I_DDT_KX], prm[pm.I_DDT_KY], prm[pm.I_DDT_KZ]
    inv_h = 1.0 / h
    rhoi = vi[3]
    prsi = pi[3] / (rhoi * rhoi)
    tensi = prsi * tensile_coef(pi[3])
    ri = rhoi * inv_rho0
    csi = c0 * ri * ri * ri
    zv = ti.Vector([0.0] * VPAD)
    vax = zv
    vay = zv
    vaz = zv
    var = zv
    vds = zv
    vnb = zv
    vqx = zv
    vqy = zv
    vqz = zv
    vmx = zv
    for k in range(cnt):  # the partners' data, gathered (scalar loads) into contiguous local arrays
        j = jb[k] & 2147483647
        pg = posp[j]
        vg = velrho[j]
        for c in ti.static(range(4)):
            gj[c][k] = pg[c]
            gj[4 + c][k] = vg[c]
    # the physics runs to a multiple of VPAD pairs; the extra lanes pair i with itself (jb 0: no boundary flag), whose
    # offset and velocity difference are exactly zero, so every term they add to i's sums is an exact zero (their
    # j shares, past cnt, are never flushed)
    npad = (cnt + VPAD - 1) // VPAD * VPAD
    for k in range(cnt, npad):
        jb[k] = 0
        for c in ti.static(range(4)):
            gj[c][k] = pi[c]
            gj[4 + c][k] = vi[c]
    for kb in range(npad // VPAD):  # the physics, VPAD pairs at a time as VPAD-vectors
        k0 = kb * VPAD
        withb = ti.Vector([jb[k0 + q] for q in ti.static(range(VPAD))], dt=ti.i32) < 0
        xj = _lanes(gj[0], k0)
        yj = _lanes(gj[1], k0)
        zj = _lanes(gj[2], k0)
        pjp = _lanes(gj[3], k0)
        uj = _lanes(gj[4], k0)
        vj = _lanes(gj[5], k0)
        wj = _lanes(gj[6], k0)
        rhoj = _lanes(gj[7], k0)
        drx = pi[0] - xj
        dry = pi[1] - yj
        if ti.static(periodic):
            dry = min_image(dry, prm[pm.I_LY], prm[pm.I_INV_LY])
        drz = pi[2] - zj
        r2 = drx * drx + dry * dry + drz * drz
        a_ij = ti.select(withb, alpha * fvb, alpha)
        dvx = vi[0] - uj
        dvy = vi[1] - vj
        dvz = vi[2] - wj
        mp, arc, frx, fry, frz, dot_rr2 = pair_terms(
            drx, dry, drz, r2, dvx, dvy, dvz, rhoi, rhoj, prsi, tensi, csi, pjp,
            a_ij, inv_h, h, mass, c0, eta2, awen, bwen, ovwdp, inv_rho0, use_tensile)
        # |v·r/(r² + η²)|, a NaN taken as +inf (so that the step's statistics still show it); abs and unary minus
        # of a vector are not available in Taichi's vector code, hence max(x, 0 − x)
        vmx = ti.max(vmx, ti.select(dot_rr2 == dot_rr2, ti.max(dot_rr2, 0.0 - dot_rr2), ti.math.inf))
        fx = mp * frx
        fy = mp * fry
        fz = mp * frz
        vax = vax - fx
        vay = vay - fy
        vaz = vaz - fz
        var = var + arc
        _put_lanes(ox, k0, fx)
        _put_lanes(oy, k0, fy)
        _put_lanes(oz, k0, fz)
        _put_lanes(oa, k0, arc)
        if ti.static(use_delta):
            # fluid–fluid pairs diffuse density both ways; a boundary partner marks the fluid particle
            # as near a boundary, where the term is left out (DualSPHysics' DDT 1)
            dh = kx * drx + ky * dry + kz * drz
            vds = vds + ti.select(withb, 0.0, delta_term(drx, dry, drz, frx, fry, frz, r2, rhoi, rhoj, d2hc0, eta2,
                                                    mass, dh))
            vnb = vnb + ti.select(withb, 1.0, 0.0)  # a count
            odv = ti.select(withb, 0.0, delta_term(drx, dry, drz, frx, fry, frz, r2, rhoj, rhoi, d2hc0, eta2,
                                                   mass, 0.0 - dh))
            _put_lanes(od, k0, odv)
        if ti.static(use_lam):
            f = ti.select(withb, 0.0, fused.laminar_factor(r2, rhoi, rhoj, prm))
            lx = f * dvx
            ly = f * dvy
            lz = f * dvz
            vqx = vqx + lx
            vqy = vqy + ly
            vqz = vqz + lz
            _put_lanes(lb[0], k0, lx)
            _put_lanes(lb[1], k0, ly)
            _put_lanes(lb[2], k0, lz)
    ax = vax.sum()
    ay = vay.sum()
    az = vaz.sum()
    ar = var.sum()
    dsum = vds.sum()
    nearb = vnb.sum()
    qx = vqx.sum()
    qy = vqy.sum()
    qz = vqz.sum()
    vdt = ti.bit_cast(vmx.max(), ity)
    return ax, ay, az, ar, dsum, nearb, vdt, qx, qy, qz


@ti.func
def _flush(jb: ti.template(), cnt, ox: ti.template(), oy: ti.template(), oz: ti.template(), oa: ti.template(),
           od: ti.template(), lb: ti.template(), gj: ti.template(), posp: ti.template(), velrho: ti.template(),
           acerho: ti.template(), aux: ti.template(), lam: ti.template(), prm: ti.template(), pi, vi,
           ity: ti.template(), use_tensile: ti.template(), use_delta: ti.template(), periodic: ti.template(),
           use_lam: ti.template()):
    """:func:`_batch`, then each pair's share added to its j particle, in the order the pairs were found."""
    sums = _batch(jb, cnt, ox, oy, oz, oa, od, lb, gj, posp, velrho, prm, pi, vi, ity, use_tensile, use_delta,
                  periodic, use_lam)
    for k in range(cnt):
        j = jb[k] & 2147483647
        acerho[j] = acerho[j] + ti.Vector([ox[k], oy[k], oz[k], oa[k]])
        if ti.static(use_delta):
            aux[j] = aux[j] + ti.Vector([od[k], ti.select(jb[k] < 0, 1.0, 0.0)])
        if ti.static(use_lam):
            lam[j] = lam[j] - ti.Vector([lb[0][k], lb[1][k], lb[2][k], 0.0])
    return sums


@ti.func
def _stencil_ranges(rl: ti.template(), rh: ti.template(), rb: ti.template(), starts: ti.template(),
                    prm: ti.template(), pi, i, own, ix, iy, iz, nx, ny, nz, ndx, nd: ti.template(),
                    boundi: ti.template(), periodic: ti.template()):
    """The half stencil's candidate ranges of particle i (position·pressure pi) in cell ``own`` = (ix, iy, iz)
    of an nx × ny × nz grid with reach nd, a boundary particle when ``boundi``.

    Slot 2 · :func:`_row_slot` (dy, dz) + key set (0 boundary, 1 fluid) gets the keys rl…rh − 1 and in rb
    BOUND_BIT where the pair involves a boundary particle (else 0). The rows are dz = 1…nd (every dy) and
    dz = 0, dy = 1…nd, and in i's own row the x cells ahead of it; a boundary i sees fluid keys only, and
    a skipped or out-of-grid row is an empty range. With ``periodic`` y the rows wrap (the unwrapped index
    gives row_range the image's geometry).
    """
    h = prm[pm.I_H]
    lo0, lo1, lo2 = prm[pm.I_LO0], prm[pm.I_LO1], prm[pm.I_LO2]
    four_h2, inv_csx, cs, csy = prm[pm.I_FOUR_H2], prm[pm.I_INV_CSX], prm[pm.I_CS], prm[pm.I_CSY]
    ncells = nx * ny * nz
    for dz in ti.static(range(0, nd + 1)):
        for dy in ti.static(range(-nd, nd + 1)):
            if ti.static(dz > 0 or dy >= 0):
                czz = iz + dz
                cyy = iy + dy
                cym = cyy
                if ti.static(periodic):
                    cym = (cyy + ny) % ny
                s0 = ti.static(2 * _row_slot(nd, dy, dz))
                for ksetj in ti.static(range(2)):
                    rl[s0 + ksetj] = 0
                    rh[s0 + ksetj] = 0
                    rb[s0 + ksetj] = BOUND_BIT if ti.static(boundi or ksetj == 0) else 0
                if czz < nz and 0 <= cym < ny:  # the row's x range once, for both key sets
                    row = (czz * ny + cym) * nx
                    xl, xh = row_range(pi, cyy, czz, dy, dz, ix, lo0, lo1, lo2, cs, csy, inv_csx, four_h2, h, ndx,
                                       nx)
                    if ti.static(dz == 0 and dy == 0):
                        xl = ix + 1  # own row: only the x cells ahead
                    c_lo = row + xl
                    c_hi = row + ti.max(xh + 1, xl)
                    for ksetj in ti.static(range(2)):
                        boundj = ti.static(ksetj == 0)
                        if ti.static(not (boundi and boundj)):
                            j0 = starts[c_lo + ksetj * ncells]
                            if ti.static(dz == 0 and dy == 0 and not boundj):
                                # own x cell's fluid: j > i (fluid i), all (boundary i)
                                j0 = i + 1
                                if ti.static(boundi):
                                    j0 = starts[own + ncells]
                            rl[s0 + ksetj] = j0
                            rh[s0 + ksetj] = starts[c_hi + ksetj * ncells]


@ti.func
def _scan(rl: ti.template(), rh: ti.template(), rb: ti.template(), fl: ti.template(), jb: ti.template(),
          ox: ti.template(), oy: ti.template(), oz: ti.template(), oa: ti.template(), od: ti.template(),
          lb: ti.template(), gj: ti.template(), xs: ti.template(), ys: ti.template(), zs: ti.template(),
          posp: ti.template(), velrho: ti.template(), acerho: ti.template(), aux: ti.template(), lam: ti.template(),
          prm: ti.template(), pi, vi, nd: ti.template(), ity: ti.template(), use_tensile: ti.template(),
          use_delta: ti.template(), periodic: ti.template(), use_lam: ti.template()):
    """The candidates of particle i's ranges (:func:`_stencil_ranges`) tested a chunk at a time, the pairs
    found appended to the batch jb, which :func:`_flush` evaluates whenever the next chunk may overflow it.

    Returns the number of pairs left in the batch and the sums of i's flushed batches (ax, ay, az, ar,
    δ-SPH sum, boundary partners, max |v·r/(r² + η²)| as integer bits, and the laminar sum's x, y, z).
    The test for r² < 4hs² only writes 0/1 flags to fl (it vectorises), and the append is branch-free (a
    branch taken about a third of the time mispredicts).
    """
    four_h2, ly, inv_ly = prm[pm.I_FOUR_H2], prm[pm.I_LY], prm[pm.I_INV_LY]
    sx = 0.0
    sy = 0.0
    sz = 0.0
    sr = 0.0
    dsum = 0.0
    nearb = 0.0
    vdt = ti.cast(0, ity)
    qx = 0.0
    qy = 0.0
    qz = 0.0
    cnt = 0
    for r in range(ti.static(n_ranges(nd))):
        c = rl[r]
        je = rh[r]
        flag = rb[r]
        while c < je:
            m = ti.min(CHUNK, je - c)
            if cnt > BATCH - CHUNK:
                bx, by, bz, br, bd, bn, bv, blx, bly, blz = _flush(jb, cnt, ox, oy, oz, oa, od, lb, gj, posp,
                                                                   velrho, acerho, aux, lam, prm, pi, vi, ity,
                                                                   use_tensile, use_delta, periodic, use_lam)
                sx += bx
                sy += by
                sz += bz
                sr += br
                dsum += bd
                nearb += bn
                vdt = ti.max(vdt, bv)
                qx += blx
                qy += bly
                qz += blz
                cnt = 0
            for q in range((m + PAD - 1) // PAD * PAD):
                drx = pi[0] - xs[c + q]
                dry = pi[1] - ys[c + q]
                if ti.static(periodic):
                    dry = min_image(dry, ly, inv_ly)
                drz = pi[2] - zs[c + q]
                r2 = drx * drx + dry * dry + drz * drz
                fl[q] = ti.select((r2 < four_h2) & (r2 > 1e-18) & (q < m), 1, 0)
            for q in range(m):
                jb[cnt] = (c + q) | flag
                cnt += fl[q]
            c += m
    return cnt, (sx, sy, sz, sr, dsum, nearb, vdt, qx, qy, qz)


@ti.func
def _store(jb: ti.template(), cnt, ox: ti.template(), oy: ti.template(), oz: ti.template(), oa: ti.template(),
           od: ti.template(), lb: ti.template(), gj: ti.template(), posp: ti.template(), velrho: ti.template(),
           acerho: ti.template(), aux: ti.template(), lam: ti.template(), prm: ti.template(), i, pi, vi,
           sums: ti.template(),
           ity: ti.template(), use_tensile: ti.template(), use_delta: ti.template(), boundi: ti.template(),
           periodic: ti.template(), use_lam: ti.template()):
    """The last batch of particle i flushed and i's sums (``sums``, from :func:`_scan`, plus that batch's)
    added to acerho[i] and, with δ-SPH and a fluid i, aux[i]; returns i's max |v·r/(r² + η²)| as integer bits.
    """
    sx, sy, sz, sr, dsum, nearb, vdt, qx, qy, qz = sums
    bx, by, bz, br, bd, bn, bv, blx, bly, blz = _flush(jb, cnt, ox, oy, oz, oa, od, lb, gj, posp, velrho, acerho, aux,
                                                       lam, prm, pi, vi, ity, use_tensile, use_delta, periodic,
                                                       use_lam)
    acerho[i] = acerho[i] + ti.Vector([sx + bx, sy + by, sz + bz, sr + br])
    if ti.static(use_delta and not boundi):
        aux[i] = aux[i] + ti.Vector([dsum + bd, nearb + bn])
    if ti.static(use_lam and not boundi):
        lam[i] = lam[i] + ti.Vector([qx + blx, qy + bly, qz + blz, 0.0])
    return ti.max(vdt, bv)


@functools.cache
def colour_pass(nd: int, precision: str, use_delta: bool, use_tensile: bool, periodic: bool = False,
                use_lam: bool = False) -> Callable:
    """The pair-once kernel for reach ``nd``, precision "f32" | "f64", with or without δ-SPH, the
    tensile correction and a periodic y; called as ``kernel(xs, ys, zs, posp, velrho, starts, acerho, aux,
    stats, prm, work, done, nx, ny, nz, ndx, c_first, c_last, workers, spacing, lam)`` for the colours c_first …
    c_last − 1 of :func:`colours` (numbered in its order): all of them in one launch, or one launch a colour in
    order (``work``: one i32, the units' counter; ``done``: :func:`n_units` i32 flags; ``workers`` × ``spacing``
    iterations, see the kernel).
    With ``use_lam`` it also sums the laminar viscosity's pair terms of the fluid–fluid pairs into ``lam``
    (:mod:`fused`; ``lam`` unused otherwise).

    The five settings are compile-time constants of the kernel (taken from this closure rather than
    template arguments, so that the kernel can be part of a compute graph, :mod:`launch`).
    """
    ity = ti.i32 if precision == "f32" else ti.i64  # the integer type of the float precision
    fty = ti.f32 if precision == "f32" else ti.f64

    @ti.kernel
    def colour_pass_kernel(xs: ti.types.ndarray(ndim=1), ys: ti.types.ndarray(ndim=1), zs: ti.types.ndarray(ndim=1),
                           posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
                           starts: ti.types.ndarray(ndim=1), acerho: ti.types.ndarray(ndim=1),
                           aux: ti.types.ndarray(ndim=1), stats: ti.types.ndarray(ndim=1),
                           prm: ti.types.ndarray(ndim=1), work: ti.types.ndarray(ndim=1),
                           done: ti.types.ndarray(ndim=1), nx: ti.i32, ny: ti.i32, nz: ti.i32, ndx: ti.i32,
                           c_first: ti.i32, c_last: ti.i32, workers: ti.i32, spacing: ti.i32,
                           lam: ti.types.ndarray(ndim=1)):
        """All pairs owned by the units of the colours c_first … c_last − 1 (in :func:`colours`' order); aux holds
        (δ-SPH sum, near-boundary count).

        For each particle i the half stencil's candidate ranges (at most :func:`n_ranges`) are found first
        (:func:`_stencil_ranges`), then their candidates are tested and the pairs found evaluated a batch
        at a time (:func:`_scan`), and the last batch is evaluated and i's sums stored (:func:`_store`).
        ``done`` holds a flag for each unit (:func:`n_units`), set when the unit is finished.
        """
        ncells = nx * ny * nz
        sz = nd + 1
        bw = 2 * ndx  # x cells per block
        nbx = (nx + bw - 1) // bw
        # the units of colour c = (cx, cz) (c = 2cz + cx) are the x blocks bx ≡ cx (mod 2) and the z rows
        # iz ≡ cz (mod nd + 1); the colours' units are numbered one after another, c_first's first
        total = 0
        for cc in ti.static(range(2 * (nd + 1))):
            if c_first <= cc < c_last:
                total += ((nbx - cc % 2 + 1) // 2) * ((nz - cc // 2 + sz - 1) // sz)
        # ``workers`` iterations, ``spacing`` apart (one per thread: Taichi's CPU backend gives each thread a block
        # of at least 512, and a static split of the units, which differ in work, would leave a core idle), take
        # the units one at a time from a shared counter. A unit shares particles only with the 3 × (2nd + 1) units
        # around it, all of other colours: it first waits for those of earlier colours in this launch (their
        # ``done`` flags), so each particle gets its sums colour by colour, bitwise as with a launch a colour (the
        # module's docstring). A unit waits only for units handed out before it: no wait can deadlock.
        for _ in range(1):  # one task: each of a kernel's top-level loops costs a hand-over to the threads
            work[0] = 0
            for u in range(nbx * nz):
                done[u] = 0
        for kk in range(workers * spacing):
            if kk % spacing == 0:
                jb = ti.Vector([0] * BATCH, dt=ti.i32)
                ox = ti.Vector([0.0] * BATCH)
                oy = ti.Vector([0.0] * BATCH)
                oz = ti.Vector([0.0] * BATCH)
                oa = ti.Vector([0.0] * BATCH)
                od = ti.Vector([0.0] * (BATCH if ti.static(use_delta) else 1))
                lbx = ti.Vector([0.0] * (BATCH if ti.static(use_lam) else 1))
                lby = ti.Vector([0.0] * (BATCH if ti.static(use_lam) else 1))
                lbz = ti.Vector([0.0] * (BATCH if ti.static(use_lam) else 1))
                lb = (lbx, lby, lbz)  # j's laminar shares (x, y, z) of the batch's pairs
                # the batch's partners, gathered: x, y, z, P (from posp) and vx, vy, vz, ρ (from velrho)
                gx = ti.Vector([0.0] * BATCH)
                gy = ti.Vector([0.0] * BATCH)
                gz = ti.Vector([0.0] * BATCH)
                gp = ti.Vector([0.0] * BATCH)
                gu = ti.Vector([0.0] * BATCH)
                gv = ti.Vector([0.0] * BATCH)
                gw = ti.Vector([0.0] * BATCH)
                gr = ti.Vector([0.0] * BATCH)
                gj = (gx, gy, gz, gp, gu, gv, gw, gr)
                fl = ti.Vector([0] * CHUNK, dt=ti.i32)
                rl = ti.Vector([0] * ti.static(n_ranges(nd)), dt=ti.i32)
                rh = ti.Vector([0] * ti.static(n_ranges(nd)), dt=ti.i32)
                rb = ti.Vector([0] * ti.static(n_ranges(nd)), dt=ti.i32)
                k = ti.atomic_add(work[0], 1)
                while k < total:
                    # the unit's colour ci = 2cz + cx and its place (bx, iz)
                    kc = k
                    ci = -1
                    kx = 1
                    for cc in ti.static(range(2 * (nd + 1))):
                        if ci < 0 and c_first <= cc < c_last:
                            kxc = (nbx - cc % 2 + 1) // 2
                            nc = kxc * ((nz - cc // 2 + sz - 1) // sz)
                            if kc < nc:
                                ci = cc
                                kx = kxc
                            else:
                                kc -= nc
                    bx = ci % 2 + 2 * (kc % kx)
                    iz = ci // 2 + sz * (kc // kx)
                    for dbx in ti.static(range(-1, 2)):
                        for dzu in ti.static(range(-nd, nd + 1)):
                            bx2 = bx + dbx
                            iz2 = iz + dzu
                            if 0 <= bx2 < nbx and 0 <= iz2 < nz:
                                c2 = 2 * (iz2 % sz) + bx2 % 2
                                if c_first <= c2 < ci:
                                    while ti.atomic_or(done[iz2 * nbx + bx2], 0) == 0:  # seq_cst: sees its sums
                                        pass
                    x0 = bx * bw
                    vdt_unit = ti.cast(0, ity)
                    for iy in range(ny):
                        orow = (iz * ny + iy) * nx
                        for ix in range(x0, ti.min(x0 + bw, nx)):
                            own = orow + ix
                            # own boundary particles, then own fluid particles: one contiguous range of keys each
                            for kseti in ti.static(range(2)):
                                boundi = ti.static(kseti == 0)
                                for i in range(starts[own + kseti * ncells], starts[own + 1 + kseti * ncells]):
                                    pi = posp[i]
                                    vi = velrho[i]
                                    _stencil_ranges(rl, rh, rb, starts, prm, pi, i, own, ix, iy, iz, nx, ny, nz, ndx,
                                                    nd, boundi, periodic)
                                    cnt, sums = _scan(rl, rh, rb, fl, jb, ox, oy, oz, oa, od, lb, gj, xs, ys, zs,
                                                      posp, velrho, acerho, aux, lam, prm, pi, vi, nd, ity,
                                                      use_tensile, use_delta, periodic, use_lam)
                                    vdt = _store(jb, cnt, ox, oy, oz, oa, od, lb, gj, posp, velrho, acerho, aux, lam,
                                                 prm, i, pi, vi, sums, ity, use_tensile, use_delta, boundi, periodic,
                                                 use_lam)
                                    vdt_unit = ti.max(vdt_unit, vdt)
                    # once per unit: one shared cache line
                    ti.atomic_max(stats[1], ti.cast(ti.bit_cast(vdt_unit, fty), ti.f64))
                    ti.atomic_add(done[iz * nbx + bx], 1)  # seq_cst, after the unit's sums
                    k = ti.atomic_add(work[0], 1)

    colour_pass_kernel.vector_types = True  # its physics is written on VPAD-vectors (launch.LaunchPlan)
    return colour_pass_kernel


@ti.kernel
def finish(acerho: ti.types.ndarray(ndim=1), aux: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1),
           starts: ti.types.ndarray(ndim=1), stats: ti.types.ndarray(ndim=1), prm: ti.types.ndarray(ndim=1),
           ncells: ti.i32, use_delta: ti.i32, block: ti.i32):
    """Gravity and the delta-SPH term (fluid away from boundaries) and max|a|² of the fluid.

    The maximum is reduced over ``block`` particles before one atomic per block: on the CPU one
    atomic per particle on one shared address costs more than the rest of the kernel (measured).
    """
    n = starts[2 * ncells]
    for b in range((n + block - 1) // block):
        amax = 0.0
        for i in range(b * block, ti.min(b * block + block, n)):
            if code[i] == FLUID:
                a = acerho[i]
                ax = a[0] + prm[pm.I_GX]
                ay = a[1] + prm[pm.I_GY]
                az = a[2] + prm[pm.I_GZ]
                ar = a[3]
                if use_delta:  # aux holds one entry only without δ-SPH
                    # DDT 1 leaves out fluid particles with a boundary neighbour; DDT 2 (ddt_all) does not
                    d = ti.select(aux[i][1] == 0.0 or prm[pm.I_DDT_ALL] > 0.0, aux[i][0], 0.0)
                    ar += d
                    aux[i][0] = d  # the δ term applied, for the Verlet update's split (steps.update)
                acerho[i] = ti.Vector([ax, ay, az, ar])
                amax = ti.max(amax, ax * ax + ay * ay + az * az)
        ti.atomic_max(stats[0], ti.cast(amax, ti.f64))
