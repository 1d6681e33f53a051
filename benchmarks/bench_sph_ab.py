"""The SPH step of this checkout against another revision's, alternating in one run (issue 37).

    .venv/bin/python benchmarks/bench_sph_ab.py --against REV [--case still|tank] [--dp 0.1] [--steps 30]
        [--repeat 7] [--threads 2]

``REV`` (a commit, tag or branch of this repository) is extracted with ``git archive`` into a temporary
folder; each run is a child process that imports ``hyparshield`` from that folder or from this checkout's
``src`` (``PYTHONPATH``), the two alternating ``--repeat`` times, so that both see the machine in the same
states. A child builds its case, takes 10 steps to compile and warm up, then times ``--steps`` steps:

* ``still``: ``bench_sph.py``'s still water (a fluid cube of 48 particles a side in an open-topped box,
  149,940 particles, the defaults);
* ``tank``: the validation tank of ``examples/validation.toml`` at ``--dp`` (238,286 particles at 0.1 m) with
  the settling ramp's damping on, as ``bench_validate.py`` starts it.

Printed: each run's particle-steps per second (all particles) and CPU/wall, then the medians and their ratio,
and one JSON line. The machines these figures come from are shared: read the ratio, not the absolute rate.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from types import ModuleType

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def load_revision_file(rev: str, path: str, folder: Path) -> ModuleType:
    """The Python file ``path`` (relative to the repository) of revision ``rev`` (``git show``), written into
    ``folder`` and imported as a module named after the file and the revision."""
    text = subprocess.run(["git", "-C", str(ROOT), "show", f"{rev}:{path}"], check=True, capture_output=True,
                          text=True).stdout
    name = Path(path).stem + "_" + "".join(ch if ch.isalnum() else "_" for ch in rev)
    file = folder / f"{name}.py"
    file.write_text(text)
    spec = importlib.util.spec_from_file_location(name, file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def alternate(runs: Sequence[tuple[str, Callable[[], object]]], reps: int,
              sync: Callable[[], object] = lambda: None) -> dict[str, list[float]]:
    """Each named call of ``runs`` timed (s) once a round for ``reps`` rounds, the order reversed every other round
    (``sync`` before and after each call: Taichi's ``ti.sync`` for kernels)."""
    times: dict[str, list[float]] = {name: [] for name, _ in runs}
    for r in range(reps):
        for name, fn in runs if r % 2 == 0 else runs[::-1]:
            sync()
            t0 = time.perf_counter()
            fn()
            sync()
            times[name].append(time.perf_counter() - t0)
    return times


def ratio_stats(times: dict[str, list[float]], base: str, new: str) -> tuple[float, float, float]:
    """The median of the rounds' time ratios base/new (> 1: ``new`` is faster) and their quartiles."""
    ratios = sorted(t / o for o, t in zip(times[new], times[base], strict=True))
    q = len(ratios) // 4
    return statistics.median(ratios), ratios[q], ratios[-q - 1]


def validation_tank(dp: float) -> tuple:
    """The validation tank of ``examples/validation.toml`` at spacing dp (m), as ``bench_validate.py`` starts it:
    (particles, physics, panel bins, the settling ramp's damping 1/s)."""
    from hyparshield.config import load_case
    from hyparshield.fluid.sph import SphSettings
    from hyparshield.fluid.sph.setups.tank import build_tank

    c = load_case(ROOT / "examples" / "validation.toml")
    s = SphSettings().with_(dp=dp, settle_time=1.0, until_converged=0.002, t_end=15.0, window=7.5, cells=7)
    tank = build_tank(c.panel, c.hw, s, c.water.rho, c.water.g)
    return tank.parts, tank.phys, tank.bins.size, s.settle_damping


def worker(case: str, dp: float, steps: int, threads: int) -> dict:
    """One timed run in this process (``hyparshield`` from whatever ``PYTHONPATH`` gives)."""
    sys.path.insert(0, str(HERE))
    from hyparshield.fluid.sph.solver import _ti

    _ti.ensure_init("cpu", "f32", threads)
    import taichi as ti

    from hyparshield.fluid.sph.solver.wcsph import Solver

    damping = 0.0
    if case == "still":
        from bench_sph import still_water

        parts, phys = still_water(0.02, "cpu", 48)
        sol = Solver(parts, phys)
    else:
        parts, phys, nbins, damping = validation_tank(dp)
        sol = Solver(parts, phys, nbins)
    for _ in range(10):
        sol.step(damping)
    ti.sync()
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(steps):
        sol.step(damping)
    ti.sync()
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return {"particles": parts.n, "steps": steps, "wall_s": wall, "cpu_s": cpu,
            "particle_steps_per_s": parts.n * steps / wall}


def extract(rev: str, into: Path) -> Path:
    """``src`` of revision ``rev`` unpacked under ``into``; returns the folder to put on ``PYTHONPATH``."""
    data = subprocess.run(["git", "-C", str(ROOT), "archive", "--format=tar", rev, "src"], check=True,
                          capture_output=True).stdout
    tar = into / "src.tar"
    tar.write_bytes(data)
    with tarfile.open(tar) as t:
        t.extractall(into, filter="data")
    return into / "src"


def run_child(src: Path, args: argparse.Namespace) -> dict:
    cmd = [sys.executable, __file__, "--worker", "--case", args.case, "--dp", str(args.dp), "--steps",
           str(args.steps), "--threads", str(args.threads)]
    env = dict(os.environ, PYTHONPATH=str(src))
    res = subprocess.run(cmd, env=env, capture_output=True, text=True, check=False)
    lines = [ln for ln in res.stdout.splitlines() if ln.startswith("{")]
    if res.returncode != 0 or not lines:
        sys.exit(f"the run from {src} failed ({res.returncode}): {res.stderr[-2000:]}")
    return json.loads(lines[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--against", help="the revision to compare with (git commit, tag or branch)")
    ap.add_argument("--case", choices=("still", "tank"), default="still")
    ap.add_argument("--dp", type=float, default=0.1, help="the tank's particle spacing (m)")
    ap.add_argument("--steps", type=int, default=30)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker:
        print(json.dumps(worker(args.case, args.dp, args.steps, args.threads)))
        return
    if not args.against:
        ap.error("--against REV is required")
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}; case {args.case}")
    with tempfile.TemporaryDirectory(prefix="hyparshield-ab-") as tmp:
        srcs = {args.against: extract(args.against, Path(tmp)), "this checkout": ROOT / "src"}
        rates: dict[str, list[float]] = {k: [] for k in srcs}
        for r in range(args.repeat):
            for name, src in srcs.items():
                d = run_child(src, args)
                rates[name].append(d["particle_steps_per_s"])
                print(f"  {r + 1}/{args.repeat} {name}: {d['particle_steps_per_s'] / 1e6:.3f} M particle-steps/s "
                      f"({d['particles']:,} particles), CPU/wall {d['cpu_s'] / d['wall_s']:.2f}", flush=True)
    med = {k: statistics.median(v) for k, v in rates.items()}
    ratio = med["this checkout"] / med[args.against]
    print(f"medians: {args.against} {med[args.against] / 1e6:.3f} M, this checkout {med['this checkout'] / 1e6:.3f} "
          f"M particle-steps/s: {ratio:.3f}x")
    print(json.dumps({"case": args.case, "against": args.against, "rates": rates, "medians": med, "ratio": ratio,
                      "load_after": os.getloadavg()[0]}))


if __name__ == "__main__":
    main()
