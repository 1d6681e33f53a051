"""The cost of the pressure loads (issue 15): one sample of the pressure on the shield against one SPH step.

Builds the validation tank at DP (default 0.1 m, the paper's resolution), takes a few solver steps, then times
(in the same run, on the same machine) the solver's step and one pressure sample
at the shield's points dp/2 apart: ``Solver.mls_pressures``, the fit on the solver's cell list that the tank's
runs use since 0.17.3, and ``Solver.fluid_state`` with :func:`~hyparshield.fluid.sph.loads.probes.mls_pressure`,
the numpy and SciPy fit it replaced (their largest difference printed), alternating 5 times), and prints their
ratios and what sampling every ``probe_every`` s of a 7.5 s window adds to a run of the paper's 15 s recipe,
from the run's step count.

    .venv/bin/python benchmarks/bench_probes.py [DP]
"""

from __future__ import annotations

import os
import statistics
import sys
import time


def main() -> None:
    dp = float(sys.argv[1]) if len(sys.argv) > 1 else 0.1
    from hyparshield.config import load_case
    from hyparshield.fluid.sph.loads.probes import mls_pressure, shield_probes
    from hyparshield.fluid.sph.settings import SphSettings
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver import _ti

    c = load_case(os.path.join(os.path.dirname(__file__), "..", "examples", "validation.toml"))
    s = SphSettings(dp=dp, arch="cpu")
    tank = build_tank(c.panel, c.hw, s)
    _ti.ensure_init("cpu", s.precision, None)
    from hyparshield.fluid.sph.solver.wcsph import Solver

    solver = Solver(tank.parts, tank.phys, tank.bins.size)
    for _ in range(20):  # compile and warm up
        solver.step()
    n = 50
    t0 = time.perf_counter()
    for _ in range(n):
        solver.step()
    step = (time.perf_counter() - t0) / n
    dt = solver.t / solver.nstep
    probes = shield_probes(c.panel, (s.x0[0], s.x0[1], s.x0[2] + tank.panel_shift), 0.5 * dp)
    from hyparshield.fluid.sph.loads.probes import DRY, MIN_FIT

    ref = mls_pressure(probes.pos, *solver.fluid_state(), s.hs)  # warm up (scipy import)
    p = solver.mls_pressures(probes.pos, DRY, MIN_FIT)  # compiles
    times: dict[str, list[float]] = {"device": [], "numpy": []}
    for _ in range(5):
        for name, fit in (("device", lambda: solver.mls_pressures(probes.pos, DRY, MIN_FIT)),
                          ("numpy", lambda: mls_pressure(probes.pos, *solver.fluid_state(), s.hs))):
            t0 = time.perf_counter()
            fit()
            times[name].append(time.perf_counter() - t0)
    dev, num = (statistics.median(times[k]) for k in ("device", "numpy"))
    steps15 = 15.0 / dt
    samples = 7.5 / s.probe_every
    print(f"machine: {os.cpu_count()} cores; {os.uname().machine}")
    print(f"dp = {dp:g} m: {tank.parts.n} particles, {probes.size} points on the shield "
          f"(largest pressure {p.max() / 1e3:.1f} kPa; the two fits within {abs(p - ref).max() / ref.max():.1e} of it)")
    print(f"  one SPH step {step * 1e3:.1f} ms (dt {dt * 1e3:.3f} ms); one pressure sample on the device "
          f"{dev * 1e3:.1f} ms ({dev / step:.2f} steps), by numpy {num * 1e3:.1f} ms ({num / step:.2f} steps): "
          f"{num / dev:.1f}x")
    print(f"  the 15 s recipe: about {steps15:,.0f} steps, {samples:.0f} samples every {s.probe_every:g} s: "
          f"+{100 * samples * dev / (steps15 * step):.2f} % of the run (numpy's +"
          f"{100 * samples * num / (steps15 * step):.2f} %)")

if __name__ == "__main__":
    main()
