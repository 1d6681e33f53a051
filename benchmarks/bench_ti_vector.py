"""How wide Taichi's CPU code runs on this machine: a scalar loop against VW-vectors (issue 37).

    .venv/bin/python benchmarks/bench_ti_vector.py [--repeat 3] [--width 16]

Taichi 1.7 optimises a kernel for the host CPU by its name only, and LLVM 15 names the AMD Zen 5 of these
machines "generic" (benchmarks/RESULTS.md, "The partners' data copied before the physics"), so its loop
vectoriser plans for plain x86-64: 4 float32 lanes of SSE. The code generator itself sees the CPU's
features (AVX-512). Code written with Taichi vectors and compiled with ``real_matrix_scalarize=False``
reaches the code generator as LLVM vector types, which it lowers to the widest registers it has.

Each child process (one thread) runs one kernel over 4,096 float32 pairs (x, y) a few thousand times, the
arithmetic of a kernel gradient (r² = x² + y² + ε, q = √r², w = (1 − q/2)³/r², a masked sum of w·x):

* ``loop``: one pair an iteration, as the solver's loops are written (LLVM's vectoriser: 4 lanes);
* ``vector, scalarised``: ``--width`` pairs an iteration as Taichi vectors, Taichi's default
  (``real_matrix_scalarize=True``: the vector split into scalars, which LLVM's SLP pass may regroup);
* ``vector, vector types``: the same kernel with ``real_matrix_scalarize=False``.

Printed: nanoseconds a pair (median of ``--repeat`` children each) and the ratios to ``loop``, and one JSON
line. Read the ratios: the machines are shared.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

N = 4096
REPS = 2000


def child(kind: str, width: int) -> float:
    """ns a pair of the kernel ``kind`` ("loop" | "vector"), in this process's Taichi."""
    import numpy as np
    import taichi as ti

    ti.init(arch=ti.cpu, cpu_max_num_threads=1, offline_cache=False, log_level=ti.ERROR,
            real_matrix_scalarize=os.environ.get("BENCH_VECTOR_TYPES") != "1")

    @ti.func
    def term(x, y):
        """The masked kernel-gradient term of one pair (x, y scalars) or of a vector of pairs."""
        r2 = x * x + y * y + 1e-3
        q = ti.sqrt(r2)
        w = (1.0 - 0.5 * q) ** 3 / r2
        return ti.select(r2 < 4.0, w * x, 0.0)

    @ti.kernel
    def loop(a: ti.types.ndarray(ndim=1), b: ti.types.ndarray(ndim=1), out: ti.types.ndarray(ndim=1), n: ti.i32,
             reps: ti.i32):
        for _ in range(1):
            tot = 0.0
            for _r in range(reps):
                acc = 0.0
                for i in range(n):
                    acc += term(a[i], b[i])
                tot += acc
            out[0] = tot

    @ti.kernel
    def vector(a: ti.types.ndarray(ndim=1), b: ti.types.ndarray(ndim=1), out: ti.types.ndarray(ndim=1), n: ti.i32,
               reps: ti.i32):
        for _ in range(1):
            tot = 0.0
            for _r in range(reps):
                acc = ti.Vector([0.0] * width)
                for blk in range(n // width):
                    base = blk * width
                    acc += term(ti.Vector([a[base + q] for q in ti.static(range(width))]),
                                ti.Vector([b[base + q] for q in ti.static(range(width))]))
                tot += acc.sum()
            out[0] = tot

    rng = np.random.default_rng(1)
    a = rng.random(N, dtype=np.float32)
    b = rng.random(N, dtype=np.float32)
    out = np.zeros(1, np.float32)
    k = loop if kind == "loop" else vector
    k(a, b, out, N, 1)  # compile
    ti.sync()
    t0 = time.perf_counter()
    k(a, b, out, N, REPS)
    ti.sync()
    return (time.perf_counter() - t0) / (N * REPS) * 1e9


def run(kind: str, vector_types: bool, width: int) -> float:
    env = dict(os.environ, BENCH_VECTOR_TYPES="1" if vector_types else "0")
    res = subprocess.run([sys.executable, __file__, "--child", kind, "--width", str(width)], env=env,
                         capture_output=True, text=True, check=False)
    lines = [ln for ln in res.stdout.splitlines() if ln.startswith("{")]
    if res.returncode != 0 or not lines:
        sys.exit(f"the {kind} run failed ({res.returncode}): {res.stderr[-2000:]}")
    return json.loads(lines[-1])["ns_per_pair"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--width", type=int, default=16, help="pairs an iteration of the vector kernel")
    ap.add_argument("--child", choices=("loop", "vector"), help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        print(json.dumps({"ns_per_pair": child(a.child, a.width)}))
        return
    cases = {"loop": ("loop", False), "vector, scalarised": ("vector", False),
             "vector, vector types": ("vector", True)}
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}; {N} pairs x {REPS}, one thread, "
          f"vector width {a.width}")
    times: dict[str, list[float]] = {k: [] for k in cases}
    for _ in range(a.repeat):  # alternating, so that every case sees the machine in the same states
        for name, (kind, vt) in cases.items():
            times[name].append(run(kind, vt, a.width))
    med = {k: statistics.median(v) for k, v in times.items()}
    for name, t in med.items():
        print(f"  {name:22s} {t:6.3f} ns a pair   {med['loop'] / t:5.2f}x the loop")
    print(json.dumps({"width": a.width, "ns_per_pair": times, "medians": med}))


if __name__ == "__main__":
    main()
