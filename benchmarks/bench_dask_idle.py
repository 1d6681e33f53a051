"""The CPU a study's local Dask cluster takes for itself while a worker runs a long task (the SPH's validation run).

    .venv/bin/python benchmarks/bench_dask_idle.py [--seconds 20] [--repeat 2] [--sph STEPS]

``hyparshield validate`` runs its studies on a local ``dask.distributed`` cluster (``app/studies.py``): one worker
process a core, their nannies and the scheduler in the main process. While one worker runs the SPH, whose threads
want both cores, the rest of the cluster should cost nothing. This benchmark starts the same cluster (2 workers of
one thread, processes, no dashboard) with Dask's defaults and with ``studies.LOCAL_CLUSTER_CONFIG``, in
alternation: one worker sleeps through a task (the place of the SPH) while the CPU time of this process and all
its children is measured over ``--seconds`` of wall time. Printed: each run's CPU as a share of one core, the
medians, and one JSON line.

With ``--sph STEPS`` the busy worker's task is an SPH run instead: ``bench_sph.py``'s still water (149,940
particles, two threads), 10 steps to compile, then ``STEPS`` steps timed; the two clusters alternate and the
particle-steps per second of each run are printed, with the median of the pairs' ratios.
"""

import argparse
import json
import logging
import os
import statistics
import time


def sleeper(seconds: float) -> float:
    """A task that occupies its worker without using CPU (s)."""
    time.sleep(seconds)
    return seconds


def sph_task(steps: int) -> float:
    """Particle-steps per second of ``steps`` steps of the still water, in the worker that runs this task."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from hyparshield.fluid.sph.solver import _ti

    _ti.ensure_init("cpu", "f32", 2)
    import taichi as ti

    from bench_sph import still_water
    from hyparshield.fluid.sph.solver.wcsph import Solver

    parts, phys = still_water(0.02, "cpu", 48)
    sol = Solver(parts, phys)
    for _ in range(10):
        sol.step()
    ti.sync()
    t0 = time.perf_counter()
    for _ in range(steps):
        sol.step()
    ti.sync()
    return parts.n * steps / (time.perf_counter() - t0)


def run_sph(config: dict, steps: int) -> float:
    """:func:`sph_task` on a local cluster of 2 workers with these Dask settings."""
    import dask
    from dask.distributed import Client, LocalCluster

    with dask.config.set(config), LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                               dashboard_address=None, silence_logs=logging.ERROR) as cl, \
            Client(cl) as client:
        return client.submit(sph_task, steps, pure=False).result()


def measure(config: dict, seconds: float) -> float:
    """CPU time of the cluster (this process and its children) over ``seconds`` of wall time, as a share of one
    core, with one worker busy in :func:`sleeper`."""
    import dask
    import psutil
    from dask.distributed import Client, LocalCluster

    with dask.config.set(config), LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                               dashboard_address=None, silence_logs=logging.ERROR) as cl, \
            Client(cl) as client:
        fut = client.submit(sleeper, seconds + 5.0, pure=False)
        time.sleep(3.0)  # the task started, the cluster settled
        me = psutil.Process()
        procs = [me, *me.children(recursive=True)]
        cpu0 = {p.pid: sum(p.cpu_times()[:2]) for p in procs}
        w0 = time.perf_counter()
        time.sleep(seconds)
        used = sum(sum(p.cpu_times()[:2]) - cpu0[p.pid] for p in procs)
        share = used / (time.perf_counter() - w0)
        fut.result()
    return share


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--sph", type=int, default=0, help="time this many SPH steps in the busy worker instead")
    a = ap.parse_args()
    from hyparshield.app.studies import LOCAL_CLUSTER_CONFIG

    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    runs: dict[str, list[float]] = {"Dask's defaults": [], "LOCAL_CLUSTER_CONFIG": []}
    for r in range(a.repeat):
        pair = (("Dask's defaults", {}), ("LOCAL_CLUSTER_CONFIG", LOCAL_CLUSTER_CONFIG))
        for name, cfg in pair if r % 2 == 0 else pair[::-1]:
            if a.sph:
                rate = run_sph(cfg, a.sph)
                runs[name].append(rate)
                print(f"{name}: {rate / 1e6:.3f} M particle-steps/s")
            else:
                share = measure(cfg, a.seconds)
                runs[name].append(share)
                print(f"{name}: {100 * share:.1f} % of a core")
    med = {k: statistics.median(v) for k, v in runs.items()}
    out = {"seconds": a.seconds, "sph_steps": a.sph, "runs": runs, "medians": med, "config": LOCAL_CLUSTER_CONFIG}
    if a.sph:
        ratio = statistics.median(t / d for d, t in zip(runs["Dask's defaults"], runs["LOCAL_CLUSTER_CONFIG"],
                                                         strict=True))
        out["ratio"] = ratio
        print(f"medians: {', '.join(f'{k} {v / 1e6:.3f} M' for k, v in med.items())}; ratio of the pairs "
              f"{ratio:.3f}")
    else:
        print("medians: " + ", ".join(f"{k} {100 * v:.1f} %" for k, v in med.items()))
    print(json.dumps(out))


if __name__ == "__main__":
    main()
