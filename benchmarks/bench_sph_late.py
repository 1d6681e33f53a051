"""Whether a step costs more late in a run than at its start, in one process (issue 37).

    .venv/bin/python benchmarks/bench_sph_late.py [CHECKPOINT] [--reps 10] [--steps 10]

Two solvers are built on the validation tank of ``examples/validation.toml`` at dp = 0.1 m (as
``bench_validate.py 0.1`` starts it): one from the tank's start (the settling ramp's damping on), one from the
checkpoint of a finished ``bench_validate.py 0.1`` run (default: the first ``checkpoint.npz`` under
``results/bench_validate_dp0.1``; t = 2.50 s, the fluid settled). They take ``--steps`` steps each in turn for
``--reps`` rounds; printed: the medians of the time a step and the median of the rounds' ratios late/start.
"""

import argparse
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", nargs="?", help="a finished validation run's checkpoint.npz")
    ap.add_argument("--reps", type=int, default=10)
    ap.add_argument("--steps", type=int, default=10)
    a = ap.parse_args()
    sys.path.insert(0, str(HERE))
    from bench_sph_ab import ROOT, alternate, validation_tank

    path = Path(a.checkpoint) if a.checkpoint else next(
        iter(sorted((ROOT / "results" / "bench_validate_dp0.1").rglob("checkpoint.npz"))), None)
    if path is None or not path.is_file():
        sys.exit("no checkpoint: run benchmarks/bench_validate.py 0.1 first, or name one")
    from hyparshield.fluid.sph.solver import _ti

    _ti.ensure_init("cpu", "f32", 2)
    import taichi as ti

    from hyparshield.fluid.sph.loop.checkpoint import load_checkpoint
    from hyparshield.fluid.sph.solver.wcsph import Solver

    parts, phys, nbins, damping = validation_tank(0.1)
    start, late = Solver(parts, phys, nbins), Solver(parts, phys, nbins)
    late.set_state(load_checkpoint(path)[0])
    for _ in range(5):
        start.step(damping)
        late.step(0.0)

    def steps(sol: Solver, d: float) -> None:
        for _ in range(a.steps):
            sol.step(d)

    times = alternate([("start", lambda: steps(start, damping)), ("late", lambda: steps(late, 0.0))], a.reps,
                      ti.sync)
    ratio = statistics.median(t / s for s, t in zip(times["start"], times["late"], strict=True))
    print(f"{parts.n:,} particles, {a.reps} rounds of {a.steps} steps: from the start "
          f"{statistics.median(times['start']) / a.steps * 1e3:.1f} ms a step, from t = {late.t:.2f} s "
          f"{statistics.median(times['late']) / a.steps * 1e3:.1f} ms; late/start {ratio:.3f}")


if __name__ == "__main__":
    main()
