"""The tank's force recorder, the part of a step outside the solver (issue 37), against its 0.17.0 form in one process.

    .venv/bin/python benchmarks/bench_sph_recorder.py [--dp 0.1] [--reps 60]

After every step the tank's run records the fluid's force on each panel bin and sums it into the shield's cells
(``tank/run.py``'s ``_ForceRecorder``). This builds the validation tank of ``examples/validation.toml`` at
``--dp`` (238,286 particles at 0.1 m, as ``bench_validate.py`` runs it), takes 5 steps, then times one sample of
the recorder as it runs now (the bins' forces assigned in parallel straight into host memory, one particle a bin;
the cells by ``BinMap.cell_sum``) and as 0.17.0 ran it (the same kernel in its serial mode into a Taichi array,
copied out, then ``BinMap.to_cells``'s product), alternating ``--reps`` times, and prints the medians, their
ratio and the step's time for scale. Both give the same bits (checked here). A third form is 0.17.2's: the
kernel of now with its own loop zeroing the bins (0.17.3 fills the host array instead: a top-level loop of a
kernel costs a hand-over to the threads).
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dp", type=float, default=0.1)
    ap.add_argument("--reps", type=int, default=60)
    a = ap.parse_args()
    sys.path.insert(0, str(HERE))
    from hyparshield.fluid.sph.solver import _ti

    _ti.ensure_init("cpu", "f32", 2)
    import taichi as ti

    from bench_sph_ab import ROOT, alternate
    from hyparshield.config import load_case
    from hyparshield.fluid.sph import SphSettings
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver import steps
    from hyparshield.fluid.sph.solver.wcsph import Solver

    c = load_case(ROOT / "examples" / "validation.toml")
    s = SphSettings().with_(dp=a.dp, settle_time=1.0, until_converged=0.002, t_end=15.0, window=7.5, cells=7)
    tank = build_tank(c.panel, c.hw, s, c.water.rho, c.water.g)
    sol = Solver(tank.parts, tank.phys, tank.bins.size)
    mat = tank.bins.matrix(s.cells)
    now = tank.bins.cell_sum(s.cells)

    old_bins = ti.ndarray(ti.f64, shape=(tank.bins.size, 3))  # 0.17.0's: a Taichi array, copied out

    @ti.kernel
    def zeroing_panel_forces(acerho: ti.types.ndarray(ndim=1), code: ti.types.ndarray(ndim=1),
                             starts: ti.types.ndarray(ndim=1), bins: ti.types.ndarray(ndim=2), mass: ti.f64,
                             ncells: ti.i32):
        """0.17.2's steps.panel_forces in its mode 0 (one particle a bin), its bins zeroed by a loop of its own."""
        for b, k in bins:
            bins[b, k] = 0.0
        n = starts[2 * ncells]
        for i in range(n):
            c = code[i]
            if c >= 0:
                f = acerho[i]
                for k in ti.static(range(3)):
                    bins[c, k] = mass * ti.cast(f[k], ti.f64)

    def v0172() -> np.ndarray:
        zeroing_panel_forces(sol.acerho, sol.a[3], sol.cells.starts, sol.bins, sol.phys.mass, sol.grid.ncells)
        return now(sol.bins[: sol.nbins].copy())

    def before() -> np.ndarray:
        old_bins.fill(0.0)  # 0.17.0's kernel zeroed its bins itself (a loop of its own)
        steps.panel_forces(sol.acerho, sol.a[3], sol.cells.starts, old_bins, sol.phys.mass, sol.grid.ncells, 1)
        return np.asarray(mat @ tank.bins.shield_force(old_bins.to_numpy()))

    def after() -> np.ndarray:
        return now(sol.panel_forces())

    step_t = []
    for _ in range(5):
        t0 = time.perf_counter()
        sol.step(s.settle_damping)
        ti.sync()
        step_t.append(time.perf_counter() - t0)
    ref = after()
    if not (np.array_equal(before(), ref) and np.array_equal(v0172(), ref)):
        sys.exit("the recorders disagree")
    times = alternate([("now", after), ("0.17.0", before), ("0.17.2", v0172)], a.reps, ti.sync)
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"{tank.parts.n:,} particles, {tank.bins.size:,} bins, {a.reps} rounds: the recorder's sample "
          f"{med['0.17.0'] * 1e3:.2f} ms as in 0.17.0, {med['0.17.2'] * 1e3:.2f} ms as in 0.17.2, "
          f"{med['now'] * 1e3:.2f} ms now ({med['0.17.0'] / med['now']:.2f}x and {med['0.17.2'] / med['now']:.2f}x); "
          f"a step {statistics.median(step_t[1:]) * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
