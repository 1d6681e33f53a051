"""Where an SPH step's time goes, and the pair pass against the machine's peaks (issue 37).

    .venv/bin/python benchmarks/bench_sph_profile.py [--n-sides 48,57] [--steps 20] [--threads 2]
        [--fma-units 2] [--stream-mib 256] [--fused default|on|off]

For each fluid cube side (48: 149,940 particles; 57: 240,300) the closed box of still water that
``bench_sph.py throughput`` runs (the default settings: Wendland, hs = 1.386 dp, cells of 2hs, xsplit 4,
the laminar viscosity every 10 steps, the pair-once pass, the sort and the interaction as one compute
graph) is stepped in a child process with Taichi's kernel profiler on (``TI_KERNEL_PROFILER=1``, which is
``ti.init(kernel_profiler=True)``), and in another with it off. Printed per step:

* the kernel time by part: neighbour binning and sort (``_hash``, ``_scan``, ``_scatter``), the pair
  pass (``colour_pass_kernel``: the four colours in one launch since 0.17.3) and its set-up and finish (``zero``,
  ``positions``, ``finish``), the update, the laminar viscosity's sum and apply (every 10th step), the
  copies of the step's statistics to the host, and the probes (none in this case);
* the wall time with the profiler on, the overhead (wall − kernels: Python, launches and the profiler's
  own timing), and the wall time with the profiler off.

The roofline of the pair pass (each pair once; the default: no δ-SPH, no tensile term, y not periodic):

* floating-point operations counted by reading the kernel's arithmetic (``solver/symmetric.py``
  ``_batch``/``_flush``/``_scan``, ``solver/pair.py`` ``offset``/``pair_terms``, ``solver/kernels.py``
  ``grad_factor``), each add, subtract, multiply, divide and square root 1, comparisons, selects and
  integer work 0, loop-invariant products 0 (:data:`PAIR_FLOPS`, :data:`CANDIDATE_FLOPS`);
* the pairs (r < 2hs, boundary–boundary pairs excluded: the pass skips them) counted from the particles'
  positions with scipy's k-d tree, and the candidates the pass tests counted by replaying its half
  stencil's ranges on the positions (:func:`candidates`), also padded as its distance loop runs them (to a
  multiple of 16 in chunks of 64);
* the bytes the pass loads: per pair posp[j] and velrho[j] (16 B each) and acerho[j] read and written
  (16 + 16 B), per candidate x, y, z (4 B each), per particle its own posp, velrho, acerho (read and
  written) and the two cell starts of each of its ranges; and the compulsory traffic (every array the
  pass touches once a step);
* against the peaks: the floating-point peak from ``lscpu`` (cores × clock × SIMD lanes × 2 for FMA ×
  ``--fma-units`` FMA pipes per core; the clock is lscpu's "CPU max MHz" or, in a VM that does not give
  it, BogoMIPS / 2, the TSC's rate) for AVX-512, AVX2 and scalar code, and the memory bandwidth measured
  here by a numpy copy and triad (STREAM-like, on 1 and 2 threads).

The script prints a table per size, the roofline, and one JSON line with every figure.
(Run by hand; ``benchmarks/RESULTS.md`` "SPH speed and peers" records its output.)
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent

# floating-point operations of one pair in the pair-once pass's physics loop (solver/symmetric.py _batch and
# _flush with solver/pair.py pair_terms), each +, −, ×, ÷ and sqrt counted 1, read off the kernel source:
PAIR_FLOPS = {
    "offset: drx, dry, drz and r² (3 −, 3 ×, 2 +)": 8,
    "velocity difference vi − vj (3 −)": 3,
    "q = sqrt(r²)/hs (sqrt, ×)": 2,
    "F = bwen (1 − q/2)³ (×, −, 3 ×)": 5,
    "∇W = F r (3 ×)": 3,
    "v·r (3 ×, 2 +)": 5,
    "ρi + ρj (+)": 1,
    "1/((r² + η²)(ρi + ρj)) (+, ×, ÷)": 3,
    "v·r/(r² + η²) (2 ×)": 2,
    "continuity m v·∇W (4 ×, 2 +)": 6,
    "Pj/ρj² (×, ÷)": 2,
    "Pi/ρi² + Pj/ρj² (+)": 1,
    "ρj/ρ0, c̄ = (ci + c0 (ρj/ρ0)³)/2 (4 ×, +, ×)": 6,
    "viscosity 2 α c̄ hs (v·r)/... (5 ×)": 5,
    "Π −= viscosity, m Π (−, ×)": 2,
    "i's sums: m Π ∇W, ax/ay/az −=, ar += (3 ×, 4 ±)": 7,
    "j's share added to acerho[j] (4 +)": 4,
}
# the candidate test (solver/symmetric.py _scan): ri − rj (3 −), r² (3 ×, 2 +)
CANDIDATE_FLOPS = 8
PAIR_BYTES = 16 + 16 + 16 + 16  # posp[j], velrho[j]; acerho[j] read and written
CANDIDATE_BYTES = 12  # xs, ys, zs (float32)
PARTICLE_BYTES = 16 + 16 + 16 + 16  # posp[i], velrho[i]; acerho[i] read and written (plus 8 B of starts a range)
COMPULSORY_BYTES = 16 + 16 + 16 + 16 + 12  # every particle's posp, velrho, acerho (r + w), xs, ys, zs once a pass
PAD, CHUNK = 16, 64  # the distance loop's padding and chunk (solver/symmetric.py)

PARTS = (("sort", ("_hash", "_scan", "_scatter")), ("pair pass", ("colour_pass_kernel",)),
         ("pair set-up/finish", ("zero", "positions", "finish")), ("update", ("update",)),
         ("laminar viscosity", ("kernel", "apply")), ("host copies", ("ndarray_to_ext_arr",)),
         ("probes", ("probe_pressure",)))


def lscpu() -> dict[str, str]:
    out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    return {k.strip(): v.strip() for k, v in (ln.split(":", 1) for ln in out.splitlines() if ":" in ln)}


def peaks(fma_units: int) -> dict:
    """Floating-point peaks (GFLOP/s, float32) of the cores from lscpu, with the assumptions spelt out."""
    info = lscpu()
    cores = int(info.get("Core(s) per socket", "1")) * int(info.get("Socket(s)", "1"))
    if "CPU max MHz" in info:
        ghz, source = float(info["CPU max MHz"]) / 1e3, "lscpu CPU max MHz"
    else:
        ghz, source = float(info["BogoMIPS"]) / 2e3, "BogoMIPS / 2 (the TSC rate; no MHz in this VM)"
    flags = info.get("Flags", "").split()
    fma = 2 if "fma" in flags else 1
    out = {"model": info.get("Model name", "?"), "cores": cores, "ghz": ghz, "clock_source": source,
           "fma_units_assumed": fma_units, "fma": fma == 2}
    for name, lanes, flag in (("avx512", 16, "avx512f"), ("avx2", 8, "avx2"), ("scalar", 1, None)):
        if flag is None or flag in flags:
            out[f"peak_{name}_gflops"] = cores * ghz * lanes * fma * fma_units
    return out


def stream(mib: int, repeat: int = 5) -> dict:
    """Memory bandwidth (GB/s) of a numpy copy (b = a: 2 × 8 B an element) and a triad (a = b + s·c as two
    numpy passes: 5 × 8 B an element), best of ``repeat``, on 1 thread and on 2 (each thread half the arrays;
    numpy releases the GIL inside its loops)."""
    n = mib * 2**20 // 8
    a, b, c = (np.full(n, v) for v in (1.0, 2.0, 3.0))

    def copy(sl):
        np.copyto(b[sl], a[sl])

    def triad(sl):
        np.multiply(c[sl], 3.0, out=a[sl])
        np.add(a[sl], b[sl], out=a[sl])

    out = {}
    for threads in (1, 2):
        cut = [slice(k * n // threads, (k + 1) * n // threads) for k in range(threads)]
        with ThreadPoolExecutor(threads) as pool:
            for name, fn, nbytes in (("copy", copy, 16 * n), ("triad", triad, 40 * n)):
                best = math.inf
                for _ in range(repeat):
                    t0 = time.perf_counter()
                    list(pool.map(fn, cut))
                    best = min(best, time.perf_counter() - t0)
                out[f"{name}_{threads}t_gbs"] = nbytes / best / 1e9
    out["array_mib"] = mib
    return out


def candidates(pos: np.ndarray, code: np.ndarray, grid) -> tuple[int, int, int]:
    """(candidates, candidate lanes tested, ranges) of the pair-once pass over these particles: its half
    stencil replayed in numpy (solver/symmetric.py _stencil_ranges with neighbours.row_range, reach 1, y not
    periodic): per particle the rows (dz, dy) = (0, 0), (0, 1), (1, −1), (1, 0), (1, 1), in each the x cells
    within sqrt(4hs² − d²) (its own row: the cells ahead, and in its own cell the fluid after it), fluid keys
    only for a boundary particle; the lanes are each range's chunks of 64 rounded up to 16."""
    from hyparshield.fluid.sph.solver.neighbours import DEAD, FLUID

    if grid.nd != 1 or grid.periodic:
        raise ValueError("the candidate replay covers cells of 2hs (cell_mode 1) without a periodic y only")
    live = code != DEAD
    pos, code = pos[live].astype(float), code[live]
    lo, cs, csx, nx, ny, nz, ndx = np.asarray(grid.lo), grid.cs, grid.csx, grid.nx, grid.ny, grid.nz, grid.ndx
    h = cs / 2.0
    four_h2 = cs * cs
    ix = np.floor((pos[:, 0] - lo[0]) / csx).astype(np.int64)
    iy = np.floor((pos[:, 1] - lo[1]) / cs).astype(np.int64)
    iz = np.floor((pos[:, 2] - lo[2]) / cs).astype(np.int64)
    fluid = code == FLUID
    ncells = nx * ny * nz
    key = (iz * ny + iy) * nx + ix + np.where(fluid, ncells, 0)
    counts = np.bincount(key, minlength=2 * ncells)
    starts = np.concatenate([[0], np.cumsum(counts)])
    order = np.argsort(key, kind="stable")
    rank = np.empty(len(key), np.int64)
    rank[order] = np.arange(len(key)) - starts[key[order]]  # place of each particle inside its key's range
    total = lanes = nranges = 0
    for dz, dy in ((0, 0), (0, 1), (1, -1), (1, 0), (1, 1)):
        cz, cy = iz + dz, iy + dy
        ok = (cz < nz) & (cy >= 0) & (cy < ny)
        ddy = (np.maximum(lo[1] + cy * cs - pos[:, 1], 0.0) if dy > 0 else
               np.maximum(pos[:, 1] - (lo[1] + (cy + 1) * cs), 0.0) if dy < 0 else 0.0)
        ddz = np.maximum(lo[2] + cz * cs - pos[:, 2], 0.0) if dz > 0 else 0.0
        d2 = ddy * ddy + ddz * ddz
        ok &= d2 < four_h2
        w = np.sqrt(np.maximum(four_h2 - d2, 0.0)) + 1e-3 * h
        xl = np.maximum.reduce([np.floor((pos[:, 0] - w - lo[0]) / csx).astype(np.int64), ix - ndx,
                                np.zeros_like(ix)])
        xh = np.minimum.reduce([np.floor((pos[:, 0] + w - lo[0]) / csx).astype(np.int64), ix + ndx,
                                np.full_like(ix, nx - 1)])
        if dz == 0 and dy == 0:
            xl = ix + 1
        row = (np.clip(cz, 0, nz - 1) * ny + np.clip(cy, 0, ny - 1)) * nx
        c_lo, c_hi = row + xl, row + np.maximum(xh + 1, xl)
        for kset in (0, 1):
            use = ok & fluid if kset == 0 else ok  # a boundary particle sees fluid keys only
            j0 = starts[np.clip(c_lo + kset * ncells, 0, 2 * ncells)]
            if dz == 0 and dy == 0 and kset == 1:  # own x cell's fluid: after i (fluid i), all (boundary i)
                own = (iz * ny + iy) * nx + ix + ncells
                j0 = np.where(fluid, starts[own] + rank + 1, starts[own])
            m = np.where(use, starts[np.clip(c_hi + kset * ncells, 0, 2 * ncells)] - j0, 0)
            m = np.maximum(m, 0)
            total += int(m.sum())
            full, rest = np.divmod(m, CHUNK)
            lanes += int((full * CHUNK + (rest + PAD - 1) // PAD * PAD).sum())
            nranges += int(use.sum())
    return total, lanes, nranges


def pairs(pos: np.ndarray, code: np.ndarray, hs: float) -> tuple[int, float]:
    """(pairs the pass evaluates: fluid–fluid and fluid–boundary within 2hs, each once; mean neighbours of a
    fluid particle within 2hs, fluid and boundary)."""
    from scipy.spatial import cKDTree

    from hyparshield.fluid.sph.solver.neighbours import DEAD, FLUID

    r = 2.0 * hs * (1.0 - 1e-7)
    f = pos[code == FLUID].astype(float)
    b = pos[(code != FLUID) & (code != DEAD)].astype(float)
    tf, tb = cKDTree(f), cKDTree(b)
    ff = int(tf.count_neighbors(tf, r)) - len(f)  # ordered fluid–fluid pairs
    fb = int(tf.count_neighbors(tb, r))
    return ff // 2 + fb, (ff + fb) / len(f)


def worker(n_side: int, steps: int, threads: int, profiler: bool, fused: bool | None = None) -> dict:
    """One size in this process: warm up 10 steps, then ``steps`` steps timed (and profiled)."""
    if profiler:
        os.environ["TI_KERNEL_PROFILER"] = "1"  # what ti.init(kernel_profiler=True) sets
    sys.path.insert(0, str(HERE))
    from bench_sph import still_water
    from hyparshield.fluid.sph.solver import _ti

    _ti.ensure_init("cpu", "f32", threads)
    import taichi as ti

    from hyparshield.fluid.sph.solver.wcsph import Solver

    parts, phys = still_water(0.02, "cpu", n_side)
    sol = Solver(parts, phys, fused=fused)
    for _ in range(10):  # compile and warm up (the laminar pass runs on the 10th)
        sol.step()
    ti.sync()
    if profiler:
        ti.profiler.clear_kernel_profiler_info()
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(steps):
        sol.step()
    ti.sync()
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    out = {"n_side": n_side, "particles": parts.n, "fluid": parts.n_fluid, "steps": steps, "wall_s": wall,
           "cpu_s": cpu, "profiler": profiler, "hs_over_dp": phys.hs / phys.dp, "fused": sol.fused}
    if profiler:
        total = ti.profiler.get_kernel_profiler_total_time()
        from taichi.profiler.kernel_profiler import get_default_kernel_profiler

        names = list(get_default_kernel_profiler()._statistical_results)  # the kernels' task names
        tasks = {}
        for name in names:
            base = re.sub(r"_c\d+_\d+_kernel_\d+_\w+$", "", name)
            res = ti.profiler.query_kernel_profiler_info(name)
            tasks[base] = tasks.get(base, 0.0) + res.counter * res.avg / 1e3  # ms → s
        out.update(kernel_s=total, kernels=tasks)
        s = sol._host("posp", "code")
        npairs, nbr = pairs(s["posp"][:, :3], s["code"], phys.hs)
        ncand, nlanes, nranges = candidates(s["posp"][:, :3], s["code"], sol.grid)
        out.update(pairs=npairs, neighbours_per_fluid=nbr, candidates=ncand, lanes=nlanes, ranges=nranges,
                   live=int(np.count_nonzero(s["code"] != -3)), ncells=sol.grid.ncells)
    return out


def run_worker(n_side: int, steps: int, threads: int, profiler: bool, fused: str = "default") -> dict:
    cmd = [sys.executable, __file__, "--worker", str(n_side), "--steps", str(steps), "--threads", str(threads),
           "--fused", fused]
    if profiler:
        cmd.append("--profiler")
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode:
        raise SystemExit(f"worker failed:\n{res.stderr[-3000:]}")
    return json.loads(res.stdout.strip().splitlines()[-1])


def roofline(prof: dict, plain: dict, pk: dict, bw: dict) -> dict:
    """The pair pass's flop rate and traffic against the peaks."""
    steps = prof["steps"]
    t_pass = prof["kernels"].get("colour_pass_kernel", 0.0) / steps  # s a step
    pair_flops = sum(PAIR_FLOPS.values())
    flops = prof["pairs"] * pair_flops + prof["lanes"] * CANDIDATE_FLOPS
    loaded = (prof["pairs"] * PAIR_BYTES + prof["candidates"] * CANDIDATE_BYTES + prof["live"] * PARTICLE_BYTES
              + prof["ranges"] * 8)
    compulsory = prof["live"] * COMPULSORY_BYTES + (2 * prof["ncells"] + 2) * 4
    gflops = flops / t_pass / 1e9
    stream_best = max(bw["copy_2t_gbs"], bw["triad_2t_gbs"], bw["copy_1t_gbs"], bw["triad_1t_gbs"])
    n = prof["live"]
    out = {"particles": prof["particles"], "pass_ms": 1e3 * t_pass, "pair_flops": pair_flops,
           "candidate_flops": CANDIDATE_FLOPS, "pairs_per_particle": prof["pairs"] / n,
           "neighbours_per_fluid": prof["neighbours_per_fluid"], "candidates_per_particle": prof["candidates"] / n,
           "lanes_per_particle": prof["lanes"] / n, "flops_per_particle": flops / n,
           "pair_share_of_flops": prof["pairs"] * pair_flops / flops, "gflops": gflops,
           "bytes_loaded_per_particle": loaded / n, "bytes_loaded_per_pair": loaded / prof["pairs"],
           "loaded_gbs": loaded / t_pass / 1e9, "compulsory_bytes_per_particle": compulsory / n,
           "compulsory_gbs": compulsory / t_pass / 1e9, "arithmetic_intensity_loaded": flops / loaded,
           "arithmetic_intensity_compulsory": flops / compulsory,
           "cycles_per_pair": pk["cores"] * pk["ghz"] * 1e9 * t_pass / prof["pairs"],
           # the cores the run got (its CPU time over its wall time: other jobs share the machine)
           "cores_obtained": prof["cpu_s"] / prof["wall_s"],
           "cycles_per_pair_obtained": prof["cpu_s"] / prof["wall_s"] * pk["ghz"] * 1e9 * t_pass / prof["pairs"],
           "pass_particle_steps_per_s": prof["particles"] / t_pass,
           "step_particle_steps_per_s": plain["particles"] * plain["steps"] / plain["wall_s"]}
    for k in ("avx512", "avx2", "scalar"):
        if f"peak_{k}_gflops" in pk:
            out[f"frac_peak_{k}"] = gflops / pk[f"peak_{k}_gflops"]
    out["frac_stream_compulsory"] = out["compulsory_gbs"] / stream_best
    out["frac_stream_loaded"] = out["loaded_gbs"] / stream_best
    # the ridge: the intensity above which the SIMD peak, not the bandwidth, caps a kernel
    top = pk.get("peak_avx512_gflops", pk.get("peak_avx2_gflops", pk["peak_scalar_gflops"]))
    out["ridge_flops_per_byte"] = top / stream_best
    frac_compute, frac_mem = out.get("frac_peak_avx512", out.get("frac_peak_avx2", 0.0)), out["frac_stream_compulsory"]
    out["bound"] = ("compute" if frac_compute > 0.5 else "memory" if frac_mem > 0.5 else
                    "latency (neither the SIMD peak nor the memory bandwidth is near)")
    return out


def table(prof: dict, plain: dict) -> list[str]:
    steps = prof["steps"]
    wall = prof["wall_s"] / steps
    kern = prof["kernel_s"] / steps
    rows = [f"{prof['particles']:,} particles ({prof['fluid']:,} fluid), {steps} steps, fused {prof['fused']}, "
            "ms a step:",
            f"  {'part':<34s} {'ms':>8s} {'of wall':>8s}"]
    known = set()
    for name, bases in PARTS:
        t = sum(prof["kernels"].get(b, 0.0) for b in bases) / steps
        known.update(bases)
        rows.append(f"  {name:<34s} {1e3 * t:8.2f} {t / wall:8.1%}")
    other = sum(v for k, v in prof["kernels"].items() if k not in known) / steps
    rows.append(f"  {'other kernels':<34s} {1e3 * other:8.2f} {other / wall:8.1%}")
    rows.append(f"  {'kernels, all':<34s} {1e3 * kern:8.2f} {kern / wall:8.1%}")
    rows.append(f"  {'Python, launches (wall − kernels)':<34s} {1e3 * (wall - kern):8.2f} {(wall - kern) / wall:8.1%}")
    rows.append(f"  {'wall, profiler on':<34s} {1e3 * wall:8.2f}")
    pw = plain["wall_s"] / plain["steps"]
    rows.append(f"  {'wall, profiler off':<34s} {1e3 * pw:8.2f}   {plain['particles'] / pw / 1e6:.3f} M "
                f"particle-steps/s, CPU/wall {plain['cpu_s'] / plain['wall_s']:.2f}")
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n-sides", default="48,57", help="fluid cube sides (48: 149,940 particles, 57: 240,300)")
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--fma-units", type=int, default=2, help="FMA pipes per core assumed for the peak")
    ap.add_argument("--stream-mib", type=int, default=256, help="size of each STREAM array (MiB)")
    ap.add_argument("--fused", default="default", help="on, off, default: the laminar viscosity inside the pair "
                    "pass (Solver(fused=...))")
    ap.add_argument("--worker", type=int, default=0, help=argparse.SUPPRESS)
    ap.add_argument("--profiler", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        print(json.dumps(worker(a.worker, a.steps, a.threads, a.profiler,
                                {"on": True, "off": False, "default": None}[a.fused])))
        return
    load0 = Path("/proc/loadavg").read_text().split()[:3]
    pk = peaks(a.fma_units)
    print(f"machine: {pk['model']}, {pk['cores']} cores at {pk['ghz']:.3f} GHz ({pk['clock_source']}); "
          f"load average before {' '.join(load0)}", flush=True)
    bw = stream(a.stream_mib)
    print("memory (numpy, GB/s): " + ", ".join(f"{k[:-4]} {v:.1f}" for k, v in bw.items() if k.endswith("_gbs")))
    print("float32 peaks (GFLOP/s; cores × GHz × lanes × 2 (FMA) × " f"{a.fma_units} FMA units): "
          + ", ".join(f"{k[5:-7]} {v:.1f}" for k, v in pk.items() if k.startswith("peak_")), flush=True)
    sizes = []
    for n in (int(v) for v in a.n_sides.split(",")):
        prof = run_worker(n, a.steps, a.threads, True, a.fused)
        plain = run_worker(n, a.steps, a.threads, False, a.fused)
        rf = roofline(prof, plain, pk, bw)
        print("\n".join(table(prof, plain)))
        print(f"  pair pass: {rf['pass_ms']:.2f} ms; {rf['pairs_per_particle']:.1f} pairs a particle (each once; "
              f"{rf['neighbours_per_fluid']:.1f} neighbours of a fluid particle within 2hs), "
              f"{rf['candidates_per_particle']:.1f} candidates ({rf['lanes_per_particle']:.1f} lanes tested); "
              f"{rf['pair_flops']} flops a pair, {rf['candidate_flops']} a candidate lane: "
              f"{rf['flops_per_particle']:.0f} flops a particle-step")
        print(f"  achieved {rf['gflops']:.2f} GFLOP/s = {rf.get('frac_peak_avx512', float('nan')):.1%} of the "
              f"AVX-512 peak, {rf.get('frac_peak_avx2', float('nan')):.1%} of AVX2's, "
              f"{rf['frac_peak_scalar']:.1%} of scalar FMA's; {rf['cycles_per_pair']:.1f} core-cycles a pair on "
              f"{pk['cores']} cores, {rf['cycles_per_pair_obtained']:.1f} on the {rf['cores_obtained']:.2f} "
              "the run got")
        print(f"  loaded {rf['bytes_loaded_per_particle']:.0f} B a particle ({rf['bytes_loaded_per_pair']:.1f} B a "
              f"pair): {rf['loaded_gbs']:.1f} GB/s; compulsory {rf['compulsory_bytes_per_particle']:.0f} B a "
              f"particle: {rf['compulsory_gbs']:.2f} GB/s = {rf['frac_stream_compulsory']:.1%} of the measured "
              f"bandwidth; intensity {rf['arithmetic_intensity_compulsory']:.1f} flop/B against a ridge of "
              f"{rf['ridge_flops_per_byte']:.1f}: {rf['bound']}-bound", flush=True)
        sizes.append({"profile": prof, "plain": plain, "roofline": rf})
    load1 = Path("/proc/loadavg").read_text().split()[:3]
    print(f"load average after {' '.join(load1)}")
    print(json.dumps({"load_before": load0, "load_after": load1, "peaks": pk, "stream": bw, "sizes": sizes,
                      "pair_flops_by_term": PAIR_FLOPS}))


if __name__ == "__main__":
    main()
