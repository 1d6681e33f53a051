"""The CPU a study's local Dask cluster takes for itself while a worker runs a long task (the SPH's validation run).

    .venv/bin/python benchmarks/bench_dask_idle.py [--seconds 20] [--repeat 2]

``hyparshield validate`` runs its studies on a local ``dask.distributed`` cluster (``app/studies.py``): one worker
process a core, their nannies and the scheduler in the main process. While one worker runs the SPH, whose threads
want both cores, the rest of the cluster should cost nothing. This benchmark starts the same cluster (2 workers of
one thread, processes, no dashboard) with Dask's defaults and with ``studies.LOCAL_CLUSTER_CONFIG``, in
alternation: one worker sleeps through a task (the place of the SPH) while the CPU time of this process and all
its children is measured over ``--seconds`` of wall time. Printed: each run's CPU as a share of one core, the
medians, and one JSON line.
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
    a = ap.parse_args()
    from hyparshield.app.studies import LOCAL_CLUSTER_CONFIG

    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    runs: dict[str, list[float]] = {"Dask's defaults": [], "LOCAL_CLUSTER_CONFIG": []}
    for _ in range(a.repeat):
        for name, cfg in (("Dask's defaults", {}), ("LOCAL_CLUSTER_CONFIG", LOCAL_CLUSTER_CONFIG)):
            share = measure(cfg, a.seconds)
            runs[name].append(share)
            print(f"{name}: {100 * share:.1f} % of a core")
    med = {k: statistics.median(v) for k, v in runs.items()}
    print("medians: " + ", ".join(f"{k} {100 * v:.1f} %" for k, v in med.items()))
    print(json.dumps({"seconds": a.seconds, "runs": runs, "medians": med, "config": LOCAL_CLUSTER_CONFIG}))


if __name__ == "__main__":
    main()
