"""The cell sort of this checkout against another revision's, in one process (issue 37).

    .venv/bin/python benchmarks/bench_sph_sort_ab.py --against REV [--reps 60] [--dp 0.1]

``fluid/sph/solver/neighbours.py`` of revision ``REV`` (``git show``) is loaded as a module of its own; two solvers
are built on the validation tank of ``examples/validation.toml`` at ``--dp`` (238,286 particles at 0.1 m, as
``bench_validate.py`` runs it), the second with REV's ``CellList`` (its sort kernels), both given the same state,
and their sorts (``Solver.sort``: the keys, the prefix sum, the scatter) alternate ``--reps`` times, the order
swapped every round. Printed: the medians, the median and quartiles of the rounds' ratios, and whether the two
sorted states are bitwise the same. ``REV``'s file must run with this checkout's other modules.
"""

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
SORT = "src/hyparshield/fluid/sph/solver/neighbours.py"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--against", required=True, help="the revision whose neighbours.py to compare with")
    ap.add_argument("--reps", type=int, default=60)
    ap.add_argument("--dp", type=float, default=0.1, help="the tank's particle spacing (m)")
    a = ap.parse_args()
    sys.path.insert(0, str(HERE))
    from hyparshield.fluid.sph.solver import _ti

    _ti.ensure_init("cpu", "f32", 2)
    import taichi as ti

    from bench_sph_ab import alternate, load_revision_file, ratio_stats, validation_tank
    from hyparshield.fluid.sph.solver import wcsph

    with tempfile.TemporaryDirectory(prefix="hyparshield-sort-") as tmp:
        other = load_revision_file(a.against, SORT, Path(tmp))
        parts, phys, nbins, damping = validation_tank(a.dp)
        ours = wcsph.Solver(parts, phys, nbins)
        keep = wcsph.CellList
        wcsph.CellList = other.CellList
        try:
            theirs = wcsph.Solver(parts, phys, nbins)
        finally:
            wcsph.CellList = keep
        for _ in range(5):
            ours.step(damping)
        state = ours.get_state()
        theirs.set_state(state)
        ti.sync()
        times = alternate([("this checkout", ours.sort), (a.against, theirs.sort)], a.reps, ti.sync)
        for sol in (ours, theirs):
            sol.set_state(state)
            sol.sort()
        mine, other_state = ours.get_state(), theirs.get_state()
        same = all(np.array_equal(mine[k], other_state[k]) for k in mine)
    ratio, q1, q3 = ratio_stats(times, a.against, "this checkout")
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"{parts.n:,} particles, {a.reps} rounds: {a.against} {med[a.against] * 1e3:.2f} ms, this checkout "
          f"{med['this checkout'] * 1e3:.2f} ms a sort; ratio {ratio:.3f}x (quartiles "
          f"{q1:.3f}-{q3:.3f}); sorted states bitwise the same: {same}")


if __name__ == "__main__":
    main()
