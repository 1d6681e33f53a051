"""The fixed cost of an SPH step: launches, reads of the step's statistics, Python (issue 37).

    .venv/bin/python benchmarks/bench_sph_overhead.py [--n-side 8] [--reps 300]

On a still water so small (1,892 particles at 8 a side) that a step is nearly all overhead, this times, each as
the mean of ``--reps`` calls: a whole step (``Solver.step``), an interaction (``Solver.interact``: the sort and
the pair pass as one compute graph, and the read of its statistics), the update kernel's launch from Python, and
the two ways of reading a small Taichi ndarray on the host: ``to_numpy()`` (a copy kernel) and element by element
(``arr[i]``), on the solver's 4-entry statistics. Printed in ms, then one JSON line.
"""

import argparse
import json
import os
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n-side", type=int, default=8)
    ap.add_argument("--reps", type=int, default=300)
    a = ap.parse_args()
    sys.path.insert(0, str(HERE))
    from hyparshield.fluid.sph.solver import _ti

    _ti.ensure_init("cpu", "f32", 2)
    import taichi as ti

    from bench_sph import still_water
    from hyparshield.fluid.sph.solver import steps
    from hyparshield.fluid.sph.solver.wcsph import Solver

    parts, phys = still_water(0.02, "cpu", a.n_side)
    sol = Solver(parts, phys)
    for _ in range(20):
        sol.step()

    def mean_ms(fn) -> float:
        ti.sync()
        t0 = time.perf_counter()
        for _ in range(a.reps):
            fn()
        ti.sync()
        return (time.perf_counter() - t0) / a.reps * 1e3

    def update() -> None:
        steps.update(sol.a[0], sol.a[1], sol.a[2], sol.acerho, sol.a[3], sol.cells.starts, sol.prm, sol.counters,
                     sol.grid.ncells, 1e-9, 0, 1.0, sol.aux, int(sol.phys.delta > 0), sol.a[5])

    st = sol.stats
    out = {"particles": sol.ntot, "reps": a.reps,
           "step_ms": mean_ms(sol.step), "interact_ms": mean_ms(sol.interact), "update_launch_ms": mean_ms(update),
           "stats_to_numpy_ms": mean_ms(st.to_numpy),
           "stats_by_element_ms": mean_ms(lambda: (st[0], st[1], st[2], st[3]))}
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}; {sol.ntot:,} particles")
    for k, v in out.items():
        if k.endswith("_ms"):
            print(f"  {k[:-3].replace('_', ' ')}: {v:.3f} ms")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
