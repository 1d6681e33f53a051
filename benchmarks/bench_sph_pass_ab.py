"""The pair-once pass of this checkout against another revision's, in one process (issue 37).

    .venv/bin/python benchmarks/bench_sph_pass_ab.py --against REV [--reps 40] [--n-side 48] [--threads 2]
        [--steps] [--case still|tank] [--dp 0.1]

``bench_sph_ab.py`` compares whole steps in alternating processes, whose figures move with the shared
machine's phases (±15 % from one process to the next). This benchmark compares the interaction alone (the
sort and the pair-once pass, ``Solver.interact``) in one process: ``fluid/sph/solver/symmetric.py`` of
revision ``REV`` (``git show``) is loaded as a module of its own beside this checkout's, two solvers are built
on the same still water (``bench_sph.py``'s, 48 particles a side: 149,940 particles), one on each pass, given
the same state, and their interactions alternate ``--reps`` times, the order swapped every round. Both see the
machine in the same states, so the ratio of each round's two times is steady to a few per cent. With
``--steps`` each round times a whole time step of each solver instead (the update, the laminar viscosity's
steps and the Python around them included; the two solvers step in lockstep from the same state). With
``--case tank`` the two solvers run the validation tank of ``examples/validation.toml`` at ``--dp`` (238,286
particles at 0.1 m) with the settling ramp's damping, as ``bench_sph_ab.py --case tank`` does (its ``validation_tank``).

Everything but ``symmetric.py`` is this checkout's (the sort, the pair physics of ``pair.py``, the launch
plan): the figure is the pass's own. ``REV``'s file must run with this checkout's other modules.

Printed: the medians of the two times, the median and quartiles of the rounds' ratios, and the largest
difference of the two passes' accelerations and density rates on one state (relative to their largest
magnitude), then one JSON line.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
PASS = "src/hyparshield/fluid/sph/solver/symmetric.py"


def _per_colour_solver(wcsph):
    """A Solver class launching a revision's pass from before 0.17.3 (no ``n_units``): one launch a colour, called
    as ``kernel(…, work, nx, ny, nz, ndx, cx, cz, workers, spacing, lam)``."""

    class PerColour(wcsph.Solver):
        def _interaction_steps(self, lam: bool = False):
            old = wcsph.symmetric
            names = ("xs", "ys", "zs", "b_posp", "b_velrho", "starts", "acerho", "aux", "stats", "prm", "work", "nx",
                     "ny", "nz", "ndx")
            steps = [s for s in super()._interaction_steps(lam) if "done" not in s[1]]
            kernel = old.colour_pass(self.grid.nd, self.cfg.precision, self.phys.delta > 0, self.phys.tensile,
                                     self.grid.periodic, lam)
            launches = [(kernel, (*names, f"k{cx}", f"k{cz}", "workers", "spacing", "lam"))
                        for cx, cz in old.colours(self.grid.nd)]
            return steps[:-1] + launches + steps[-1:]

    return PerColour


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--against", required=True, help="the revision whose symmetric.py to compare with")
    ap.add_argument("--reps", type=int, default=40)
    ap.add_argument("--n-side", type=int, default=48)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--steps", action="store_true", help="time whole steps (Solver.step), not interactions")
    ap.add_argument("--case", choices=("still", "tank"), default="still")
    ap.add_argument("--dp", type=float, default=0.1, help="the tank's particle spacing (m)")
    a = ap.parse_args()
    sys.path.insert(0, str(HERE))
    from hyparshield.fluid.sph.solver import _ti

    _ti.ensure_init("cpu", "f32", a.threads)
    import taichi as ti

    from bench_sph import still_water
    from bench_sph_ab import alternate, load_revision_file, ratio_stats, validation_tank
    from hyparshield.fluid.sph.solver import symmetric, wcsph

    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    with tempfile.TemporaryDirectory(prefix="hyparshield-pass-") as tmp:
        other = load_revision_file(a.against, PASS, Path(tmp))
        damping, nbins = 0.0, 0
        if a.case == "still":
            parts, phys = still_water(0.02, "cpu", a.n_side)
        else:
            parts, phys, nbins, damping = validation_tank(a.dp)
        ours = wcsph.Solver(parts, phys, nbins)
        wcsph.symmetric = other
        try:
            kind = wcsph.Solver if hasattr(other, "n_units") else _per_colour_solver(wcsph)
            theirs = kind(parts, phys, nbins)
        finally:
            wcsph.symmetric = symmetric
    for _ in range(5):
        ours.step(damping)
    state = ours.get_state()
    theirs.set_state(state)
    theirs.interact()  # compile
    for sol in (ours, theirs):  # the laminar viscosity's plan too (its first step compiles it)
        sol.set_state(state)
        for _ in range(10):
            sol.step(damping)
    ti.sync()
    times = alternate([(name, (lambda sol=sol: sol.step(damping)) if a.steps else sol.interact)
                       for name, sol in (("this checkout", ours), (a.against, theirs))], a.reps, ti.sync)
    ratio, q1, q3 = ratio_stats(times, a.against, "this checkout")
    med = {k: statistics.median(v) for k, v in times.items()}
    out = []
    for sol in (ours, theirs):
        sol.set_state(state)
        sol.interact()
        out.append(sol.acerho.to_numpy()[:sol.ntot])
    diff = float((abs(out[0] - out[1]).max(axis=0) / abs(out[0]).max(axis=0)).max())
    what = "a step" if a.steps else "an interaction"
    print(f"{parts.n:,} particles, {a.reps} rounds: {a.against} {med[a.against] * 1e3:.2f} ms, this checkout "
          f"{med['this checkout'] * 1e3:.2f} ms {what}; ratio {ratio:.3f}x "
          f"(quartiles {q1:.3f}-{q3:.3f}); largest difference {diff:.2e} of the largest value")
    print(json.dumps({"against": a.against, "case": a.case, "what": what, "particles": parts.n, "times_s": times,
                      "medians_s": med, "ratio": ratio, "quartiles": [q1, q3],
                      "max_rel_diff": diff}))


if __name__ == "__main__":
    main()
