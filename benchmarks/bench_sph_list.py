"""A neighbour list kept across steps against the cell scan of every step, in one process (issue 37).

    .venv/bin/python benchmarks/bench_sph_list.py [--case still|tank|late] [--skins 0.1,0] [--reps 30]

Issue 37 names, among the changes a profile might point to, a neighbour list reused across steps with a skin
(rebuilt only once some particle has moved half the skin). Before building one into the solver this benchmark
measures what it could save. It builds, on one sorted state, the pair-once pass's list: for each particle, in
the order the pass would find them, the partners of its half stencil (``symmetric._stencil_ranges``) within
2hs·(1 + skin), as the pair index with its boundary flag (at most ``MAXP`` a particle). Then it times, one
after the other in each round (the order swapped every round), the four colour launches of

* **the cell scan** (``symmetric.colour_pass``, the solver's pass): each step's ranges, the distance test on
  contiguous candidates, the append, then the batch's copy, physics and write-back;
* **the list at each skin**: the list's entries read, each partner's distance tested through its index (three
  gathered loads) and the pairs within 2hs appended; then the same batch functions (``symmetric._flush``,
  ``_store``);
* **the list with no test** (skin 0 only, where every entry is a pair): the entries appended as they are, so
  that only the copy, the physics and the write-back are left. That is the least a list's pass can cost: a list
  rebuilt at no cost every step. Two more runs of it price a particle's pairs: with each list cut to its first
  half, and with no entries at all (what the pass costs with no pairs: the units, each particle's own loads and
  sums).

The list is built on the solver's grid (cells 2hs in y and z), so at a skin above 0 it misses the few pairs
two cells apart that a real list's wider cells would hold: the list's figures flatter it slightly. The rebuild
(``build``) is timed once. Every variant's accelerations and density rates are compared with the cell scan's.
``--case still`` is ``bench_sph.py``'s still water (149,940 particles), ``tank`` the validation tank at dp = 0.1 m
after 5 steps from its lattice, ``late`` that tank from a finished ``bench_validate.py 0.1`` run's checkpoint
(t = 2.50 s, settled, off the lattice). Printed: each variant's median time, the median and quartiles of the
rounds' ratios cell scan / variant (> 1: the variant is faster), the list's entries a particle; one JSON line.
"""

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import taichi as ti

HERE = Path(__file__).resolve().parent
MAXP = 128  # list entries a particle (the still water's largest at skin 0.1: 94)
LCHUNK = 32  # entries tested before the batch may need flushing


def list_kernels(nd: int, use_delta: bool, use_tensile: bool, periodic: bool, test: bool):
    """(build, list_pass) for the pair-once pass of reach nd (float32); ``test``: the list pass tests distances."""
    from hyparshield.fluid.sph.solver import params as pm
    from hyparshield.fluid.sph.solver.pair import min_image
    from hyparshield.fluid.sph.solver.symmetric import BATCH, _flush, _stencil_ranges, _store, n_ranges

    ity, fty, nr = ti.i32, ti.f32, n_ranges(nd)

    @ti.func
    def units(nx, ny, nz, ndx, cx, cz):
        """(units in x, units in z, x cells a block) of colour (cx, cz), as colour_pass lays them out."""
        bw = 2 * ndx
        kx = ((nx + bw - 1) // bw - cx + 1) // 2
        kz = (nz - cz + nd) // (nd + 1)
        return kx, kz, bw

    @ti.kernel
    def build(xs: ti.types.ndarray(ndim=1), ys: ti.types.ndarray(ndim=1), zs: ti.types.ndarray(ndim=1),
              posp: ti.types.ndarray(ndim=1), starts: ti.types.ndarray(ndim=1), prm: ti.types.ndarray(ndim=1),
              r2list: ti.f32, plist: ti.types.ndarray(ndim=1), pcount: ti.types.ndarray(ndim=1), nx: ti.i32,
              ny: ti.i32, nz: ti.i32, ndx: ti.i32, cx: ti.i32, cz: ti.i32):
        ncells = nx * ny * nz
        kx, kz, bw = units(nx, ny, nz, ndx, cx, cz)
        ly, inv_ly = prm[pm.I_LY], prm[pm.I_INV_LY]
        for k in range(kx * kz):
            rl = ti.Vector([0] * nr, dt=ti.i32)
            rh = ti.Vector([0] * nr, dt=ti.i32)
            rb = ti.Vector([0] * nr, dt=ti.i32)
            x0 = (cx + 2 * (k % kx)) * bw
            iz = cz + (nd + 1) * (k // kx)
            for iy in range(ny):
                for ix in range(x0, ti.min(x0 + bw, nx)):
                    own = (iz * ny + iy) * nx + ix
                    for kseti in ti.static(range(2)):
                        for i in range(starts[own + kseti * ncells], starts[own + 1 + kseti * ncells]):
                            pi = posp[i]
                            _stencil_ranges(rl, rh, rb, starts, prm, pi, i, own, ix, iy, iz, nx, ny, nz, ndx, nd,
                                            ti.static(kseti == 0), periodic)
                            cnt = 0
                            for r in range(nr):
                                for c in range(rl[r], rh[r]):
                                    dry = pi[1] - ys[c]
                                    if ti.static(periodic):
                                        dry = min_image(dry, ly, inv_ly)
                                    r2 = (pi[0] - xs[c]) ** 2 + dry * dry + (pi[2] - zs[c]) ** 2
                                    if r2 < r2list and r2 > 1e-18 and cnt < MAXP:
                                        plist[i * MAXP + cnt] = c | rb[r]
                                        cnt += 1
                            pcount[i] = cnt

    @ti.kernel
    def list_pass(xs: ti.types.ndarray(ndim=1), ys: ti.types.ndarray(ndim=1), zs: ti.types.ndarray(ndim=1),
                  posp: ti.types.ndarray(ndim=1), velrho: ti.types.ndarray(ndim=1),
                  starts: ti.types.ndarray(ndim=1), acerho: ti.types.ndarray(ndim=1),
                  aux: ti.types.ndarray(ndim=1), stats: ti.types.ndarray(ndim=1), prm: ti.types.ndarray(ndim=1),
                  work: ti.types.ndarray(ndim=1), nx: ti.i32, ny: ti.i32, nz: ti.i32, ndx: ti.i32, cx: ti.i32,
                  cz: ti.i32, workers: ti.i32, spacing: ti.i32, lam: ti.types.ndarray(ndim=1),
                  plist: ti.types.ndarray(ndim=1), pcount: ti.types.ndarray(ndim=1)):
        ncells = nx * ny * nz
        kx, kz, bw = units(nx, ny, nz, ndx, cx, cz)
        four_h2, ly, inv_ly = prm[pm.I_FOUR_H2], prm[pm.I_LY], prm[pm.I_INV_LY]
        for _ in range(1):
            work[0] = 0
        for kk in range(workers * spacing):
            if kk % spacing == 0:
                jb = ti.Vector([0] * BATCH, dt=ti.i32)
                ox = ti.Vector([0.0] * BATCH)
                oy = ti.Vector([0.0] * BATCH)
                oz = ti.Vector([0.0] * BATCH)
                oa = ti.Vector([0.0] * BATCH)
                od = ti.Vector([0.0] * (BATCH if ti.static(use_delta) else 1))
                lb = (ti.Vector([0.0]), ti.Vector([0.0]), ti.Vector([0.0]))
                gj = (ti.Vector([0.0] * BATCH), ti.Vector([0.0] * BATCH), ti.Vector([0.0] * BATCH),
                      ti.Vector([0.0] * BATCH), ti.Vector([0.0] * BATCH), ti.Vector([0.0] * BATCH),
                      ti.Vector([0.0] * BATCH), ti.Vector([0.0] * BATCH))  # the partners' x, y, z, P, vx, vy, vz, ρ
                fl = ti.Vector([0] * LCHUNK, dt=ti.i32)
                k = ti.atomic_add(work[0], 1)
                while k < kx * kz:
                    x0 = (cx + 2 * (k % kx)) * bw
                    iz = cz + (nd + 1) * (k // kx)
                    vdt_unit = ti.cast(0, ity)
                    for iy in range(ny):
                        for ix in range(x0, ti.min(x0 + bw, nx)):
                            own = (iz * ny + iy) * nx + ix
                            for kseti in ti.static(range(2)):
                                for i in range(starts[own + kseti * ncells], starts[own + 1 + kseti * ncells]):
                                    pi = posp[i]
                                    vi = velrho[i]
                                    sums = ti.Vector([0.0] * 9)  # ax, ay, az, ar, δ sum, near-boundary, laminar x, y, z
                                    vdt = ti.cast(0, ity)
                                    cnt = 0
                                    c = 0
                                    while c < pcount[i]:
                                        m = ti.min(LCHUNK, pcount[i] - c)
                                        if cnt > BATCH - LCHUNK:
                                            b = _flush(jb, cnt, ox, oy, oz, oa, od, lb, gj, posp, velrho, acerho,
                                                       aux, lam, prm, pi, vi, ity, use_tensile, use_delta,
                                                       periodic, False)
                                            sums += ti.Vector([b[0], b[1], b[2], b[3], b[4], b[5], b[7], b[8],
                                                               b[9]])
                                            vdt = ti.max(vdt, b[6])
                                            cnt = 0
                                        if ti.static(test):
                                            for q in range(m):
                                                j = plist[i * MAXP + c + q] & 2147483647
                                                dry = pi[1] - ys[j]
                                                if ti.static(periodic):
                                                    dry = min_image(dry, ly, inv_ly)
                                                r2 = (pi[0] - xs[j]) ** 2 + dry * dry + (pi[2] - zs[j]) ** 2
                                                fl[q] = ti.select(r2 < four_h2, 1, 0)
                                        for q in range(m):
                                            jb[cnt] = plist[i * MAXP + c + q]
                                            if ti.static(test):
                                                cnt += fl[q]
                                            else:
                                                cnt += 1
                                        c += m
                                    vdt = _store(jb, cnt, ox, oy, oz, oa, od, lb, gj, posp, velrho, acerho, aux,
                                                 lam, prm, i, pi, vi,
                                                 (sums[0], sums[1], sums[2], sums[3], sums[4], sums[5], vdt,
                                                  sums[6], sums[7], sums[8]),
                                                 ity, use_tensile, use_delta, ti.static(kseti == 0), periodic,
                                                 False)
                                    vdt_unit = ti.max(vdt_unit, vdt)
                    ti.atomic_max(stats[1], ti.cast(ti.bit_cast(vdt_unit, fty), ti.f64))
                    k = ti.atomic_add(work[0], 1)

    return build, list_pass


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", choices=("still", "tank", "late"), default="still")
    ap.add_argument("--skins", default="0.1,0", help="skins as fractions of 2hs, comma list")
    ap.add_argument("--reps", type=int, default=30)
    a = ap.parse_args()
    sys.path.insert(0, str(HERE))
    from hyparshield.fluid.sph.solver import _ti

    _ti.ensure_init("cpu", "f32", 2)
    import numpy as np

    from bench_sph import still_water
    from bench_sph_ab import ROOT, alternate, ratio_stats, validation_tank
    from hyparshield.fluid.sph.loop.checkpoint import load_checkpoint
    from hyparshield.fluid.sph.solver import symmetric
    from hyparshield.fluid.sph.solver.wcsph import Solver

    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    damping, nbins = 0.0, 0
    if a.case == "still":
        parts, phys = still_water(0.02, "cpu", 48)
    else:
        parts, phys, nbins, damping = validation_tank(0.1)
    sol = Solver(parts, phys, nbins)
    if a.case == "late":
        path = next(iter(sorted((ROOT / "results" / "bench_validate_dp0.1").rglob("checkpoint.npz"))), None)
        if path is None:
            sys.exit("no checkpoint: run benchmarks/bench_validate.py 0.1 first")
        sol.set_state(load_checkpoint(path)[0])
        damping = 0.0
    for _ in range(5):
        sol.step(damping)
    sol.interact()  # the sorted state the passes below share
    g, p, v = sol.grid, sol.phys, sol._launch_values()
    if p.nu > 0 and sol.fused:
        print("(the laminar viscosity's steps are left out: every pass below is the plain interaction)")
    nrow = [v[k] for k in ("xs", "ys", "zs")] + [v["a_posp"], v["a_velrho"], v["starts"], v["acerho"], v["aux"],
                                                 v["stats"], v["prm"], v["work"], g.nx, g.ny, g.nz, g.ndx]
    cell_pass = symmetric.colour_pass(g.nd, "f32", p.delta > 0, p.tensile, g.periodic, False)
    plist = ti.ndarray(ti.i32, shape=sol.ntot * MAXP)
    pcount = ti.ndarray(ti.i32, shape=sol.ntot)

    def colours(kernel, *extra) -> None:
        # one launch a colour, as the list's kernels run (the solver's pass runs all four in one on the CPU)
        for c, (cx, cz) in enumerate(symmetric.colours(g.nd)):
            if kernel is cell_pass:
                kernel(*nrow[:11], v["done"], *nrow[11:], c, c + 1, v["workers"], v["spacing"], v["lam"])
            else:
                kernel(*nrow, cx, cz, v["workers"], v["spacing"], v["lam"], *extra)

    def build_list(skin: float) -> float:
        build = list_kernels(g.nd, p.delta > 0, p.tensile, g.periodic, True)[0]
        r2l = (2.0 * p.hs * (1.0 + skin)) ** 2
        with _ti.vector_types():
            for _ in range(2):  # the first compiles
                ti.sync()
                t0 = time.perf_counter()
                for cx, cz in symmetric.colours(g.nd):
                    build(v["xs"], v["ys"], v["zs"], v["a_posp"], v["starts"], v["prm"], r2l, plist, pcount,
                          g.nx, g.ny, g.nz, g.ndx, cx, cz)
                ti.sync()
        counts = pcount.to_numpy()
        if counts.max() >= MAXP:
            sys.exit(f"a particle has {counts.max()} list entries at skin {skin}: raise MAXP")
        return time.perf_counter() - t0

    def acc(run) -> np.ndarray:
        v["acerho"].fill(0.0)
        with _ti.vector_types():
            run()
        ti.sync()
        return v["acerho"].to_numpy()[:sol.ntot].copy()

    ref = acc(lambda: colours(cell_pass))
    scale = np.abs(ref).max(axis=0)
    out = {"case": a.case, "particles": sol.ntot, "variants": {}}
    def vec(fn):
        def run() -> None:
            with _ti.vector_types():
                fn()
        return run

    cut = ti.ndarray(ti.i32, shape=sol.ntot)
    for skin in (float(s) for s in a.skins.split(",")):
        build_s = build_list(skin)
        # (name, the pass tests distances, its entries a particle: all, the first half, none)
        variants = [(f"list, skin {skin:g}", True, 1.0)]
        if skin == 0:
            variants += [("list, skin 0, no test", False, 1.0),
                         ("the same, each list cut to its first half", False, 0.5),
                         ("the same, no entries (the pass's floor)", False, 0.0)]
        full = pcount.to_numpy()
        for name, test, keep in variants:
            lp = list_kernels(g.nd, p.delta > 0, p.tensile, g.periodic, test)[1]
            counts = pcount
            if keep < 1.0:
                cut.from_numpy((full * keep).astype(np.int32))
                counts = cut
            diff = None  # a cut list's sums are not the cell scan's
            if keep == 1.0:
                diff = float((np.abs(acc(lambda lp=lp: colours(lp, plist, pcount)) - ref).max(axis=0) / scale).max())
            times = alternate([("cell scan", vec(lambda: colours(cell_pass))),
                               (name, vec(lambda lp=lp, c=counts: colours(lp, plist, c)))], a.reps, ti.sync)
            ratio, q1, q3 = ratio_stats(times, "cell scan", name)
            med = {k: statistics.median(t) for k, t in times.items()}
            n_entries = float((full * keep).astype(np.int32).mean())
            print(f"{name}: {n_entries:.1f} entries a particle, built in {build_s * 1e3:.1f} ms; the pass "
                  f"{med[name] * 1e3:.2f} ms against the cell scan's {med['cell scan'] * 1e3:.2f} ms: cell scan / "
                  f"list {ratio:.3f} (quartiles {q1:.3f}-{q3:.3f})"
                  + ("" if diff is None else f"; largest difference {diff:.1e}"))
            out["variants"][name] = {"entries_per_particle": n_entries, "build_s": build_s, "medians_s": med,
                                     "ratio": ratio, "quartiles": [q1, q3], "max_rel_diff": diff}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
