"""Independent analyses in worker processes (the FEM's form of ``--threads``).

An OpenSees model is one domain in one process, and its solvers in the OpenSeesPy wheel run on one thread,
so a single FEM cannot use a second core. What can is a set of independent models, such as the design's
hydrostatic case under every other support model: :func:`map_processes` runs them in worker processes and
returns their results in the order given, the same values as a loop in this process (each call is the same
computation, only elsewhere).
"""

from __future__ import annotations

import multiprocessing as mp
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from hyparshield._validate import check_int


def default_workers() -> int:
    """Every core of this machine (at least 1)."""
    return max(1, os.cpu_count() or 1)


def map_processes(fn: Callable[..., Any], jobs: Sequence[tuple[Any, ...]], workers: int = 1) -> list[Any]:
    """``[fn(*job) for job in jobs]``, spread over up to ``workers`` processes when there are several jobs.

    ``fn`` must be a module-level function and its arguments and results picklable. An exception in a job is
    raised here, as the loop would raise it. Workers are forked where the platform allows (nothing to import
    again), else spawned.
    """
    workers = check_int("threads", workers, lo=1, hi=1024)
    if workers == 1 or len(jobs) < 2:
        return [fn(*job) for job in jobs]
    method = "fork" if "fork" in mp.get_all_start_methods() else "spawn"
    with ProcessPoolExecutor(max_workers=min(workers, len(jobs)), mp_context=mp.get_context(method)) as pool:
        futures = [pool.submit(fn, *job) for job in jobs]
        return [f.result() for f in futures]
