"""Studies: many runs of the fluid → FEM chain, cached on disk and executed on Dask (METHOD §4.5).

A study is a list of runs. A *fluid run* (the exact integration, or one SPH run
per spacing dp and variant δΦ × fvb) produces CellForces for every requested
number of cells per quadrant at once — the cell count does not change the
particle count, so one SPH run serves n = 1…7. A *FEM run* takes one of those
CellForces and returns reactions, displacements and its runtime. Each run is a
pure function of its settings; its result is cached under a key made from the
settings and the package version, so an interrupted or extended study
recomputes nothing it already has.

Execution: a local ``dask.distributed`` cluster by default (one single-threaded
worker process per core: OpenSees and Taichi keep global state per process),
an existing scheduler by address (``scheduler="tcp://host:8786"``), or
``scheduler="sync"`` to run in this process.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
import os
import re
import shutil
import tempfile
import time
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from hyparshield import __version__
from hyparshield._io import write_text_atomic
from hyparshield._validate import check_int, check_range
from hyparshield.config import Case, Material
from hyparshield.errors import InputError
from hyparshield.reactions import COMPONENTS, relative_error

# ----------------------------------------------------------------------------
# Run specifications
# ----------------------------------------------------------------------------


@dataclass(frozen=True)
class FluidRun:
    """One fluid run: ``model`` "exact" or "sph"; for SPH the spacing dp (m), δΦ, fvb and overrides."""

    model: str = "exact"
    dp: float | None = None
    delta: float = 0.0
    fvb: float = 1.0
    overrides: tuple[tuple[str, Any], ...] = ()

    def __post_init__(self) -> None:
        if self.model not in ("exact", "sph"):
            raise InputError(f"fluid model = {self.model!r}: allowed values are exact, sph")
        if self.model == "sph":
            if self.dp is None:
                raise InputError("an SPH run needs dp (m)")
            check_range("dp", self.dp, lo=0.0, lo_inclusive=False, unit="m")
            check_range("delta", self.delta, lo=0.0, hi=1.0)
            check_range("fvb", self.fvb, lo=0.0, lo_inclusive=False)

    @property
    def label(self) -> str:
        """Short human-readable name, e.g. "sph dp=0.1 δ=0 fvb=1" or "exact"."""
        if self.model == "exact":
            return "exact"
        return f"sph dp={self.dp:g} δ={self.delta:g} fvb={self.fvb:g}"


@dataclass(frozen=True)
class Study:
    """A validation study of one case: fluid runs × cells per quadrant, FEM settings."""

    case: Case
    fluids: tuple[FluidRun, ...] = (FluidRun("exact"),)
    cells: tuple[int, ...] = (1, 2, 3, 4, 5, 6, 7)
    layers: int = 1
    base: str = "all"
    load_point: str = "centre"

    def __post_init__(self) -> None:
        if not self.fluids:
            raise InputError("a study needs at least one fluid run")
        if not self.cells:
            raise InputError("a study needs at least one cells-per-quadrant value")
        for n in self.cells:
            check_int("cells", n, lo=1, hi=50)
        check_int("layers", self.layers, lo=1, hi=50)
        if self.base not in ("all", "pin"):
            raise InputError(f"base = {self.base!r}: allowed values are all, pin")
        if self.load_point not in ("centre", "pressure"):
            raise InputError(f"load_point = {self.load_point!r}: allowed values are centre, pressure")

    @property
    def size(self) -> int:
        """Number of runs: fluid runs plus FEM runs."""
        return len(self.fluids) * (1 + len(self.cells))


def _case_key(case: Case) -> dict[str, Any]:
    sph = case.sections.get("sph")
    return {"panel": case.panel.to_dict(), "hw": case.hw, "rho_w": case.water.rho, "g": case.water.g,
            "material": asdict(case.material), "sph": sph.to_dict() if sph is not None else None}


def run_key(kind: str, payload: dict[str, Any]) -> str:
    """Cache key: a hash of the run's kind, settings and the package version."""
    text = json.dumps({"kind": kind, "version": __version__, **payload}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


# ----------------------------------------------------------------------------
# The cache: one folder per run, written to a temporary folder and renamed
# ----------------------------------------------------------------------------


@contextlib.contextmanager
def _atomic_dir(final: Path) -> Iterator[Path]:
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{final.name}.", dir=final.parent))
    try:
        yield tmp
        if final.exists():  # another worker finished the same run first
            shutil.rmtree(tmp)
        else:
            os.replace(tmp, final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _cached(cache: Path, key: str) -> dict[str, Any] | None:
    f = cache / key / "result.json"
    if f.is_file():
        return json.loads(f.read_text(encoding="utf-8"))
    return None


# ----------------------------------------------------------------------------
# The two run kinds (pure functions of their arguments; safe in any worker)
# ----------------------------------------------------------------------------


def fluid_task(case_payload: dict[str, Any], fluid: FluidRun, cells: tuple[int, ...], cache: str,
               quiet: bool = True) -> dict[str, Any]:
    """Run (or reuse) one fluid run; returns {"key", "cached", "files": {n: path}, "wall_s", ...}."""
    cache_dir = Path(cache)
    key = run_key("fluid", {"case": case_payload, "fluid": asdict(fluid), "cells": list(cells)})
    hit = _cached(cache_dir, key)
    if hit is not None:
        return {**hit, "cached": True}
    from hyparshield.geometry import Panel

    panel = Panel(**case_payload["panel"])
    t0 = time.perf_counter()
    work = cache_dir / f"{key}.work"  # an SPH run's checkpoints live here until the run is done
    with _atomic_dir(cache_dir / key) as tmp:
        if fluid.model == "exact":
            from hyparshield.config import Water
            from hyparshield.fluid.models import Exact

            water = Water(hw=case_payload["hw"], rho=case_payload["rho_w"], g=case_payload["g"])
            forces = {n: Exact().cell_forces(panel, water, n) for n in cells}
            meta: dict[str, Any] = {}
        else:
            forces, meta = _sph_forces(case_payload, fluid, cells, work, quiet)
        files = {}
        for n, cf in forces.items():
            name = f"cell_forces_n{n}.csv"
            cf.save(tmp / name)
            files[str(n)] = str(cache_dir / key / name)
        result = {"key": key, "label": fluid.label, "fluid": asdict(fluid), "files": files,
                  "wall_s": time.perf_counter() - t0, "meta": meta}
        write_text_atomic(tmp / "result.json", json.dumps(result, indent=1, default=str))
        if work.exists():  # keep the SPH run's own outputs (summary, series) with the cached result
            os.replace(work, tmp / "sph_run")
    return {**result, "cached": False}


def sph_settings(case_payload: dict[str, Any], fluid: FluidRun, cells: tuple[int, ...]) -> Any:
    """The SphSettings of one SPH run: the case's ``[sph]`` (from its cache key's payload) with the run's dp, δΦ,
    fvb and overrides and the largest of ``cells``; ``ValueError`` naming the ``[sph]`` key that is out of range.
    A run without dp (the exact one) checks the overrides on the case's own dp."""
    from hyparshield.fluid.sph import SphSettings

    raw = dict(case_payload.get("sph") or {})
    raw.pop("hs", None)  # derived
    for k in ("box", "x0"):
        if k in raw:
            raw[k] = tuple(raw[k])
    base = SphSettings(**raw) if raw else SphSettings()
    dp = base.dp if fluid.dp is None else fluid.dp
    return base.with_(dp=dp, delta=fluid.delta, fvb=fluid.fvb, cells=max(cells), **dict(fluid.overrides))


def check_study(study: Study, workers: int | None = None, memory: bool = True) -> None:
    """Refuse (``ValueError``, one line) before the first run what a run would refuse only once a worker had
    started it (issue 36): each SPH run's settings and tank (dp against the panel's cells, t_end, window), its
    memory against the machine's budget (:mod:`hyparshield._budget`; the ``workers`` largest side by side on
    local cluster of ``workers`` processes, every core by default) and the FEM mesh of the largest cell count.
    ``memory=False`` (a remote scheduler, whose workers check their own budget) leaves the memory out."""
    from hyparshield._budget import check_memory
    from hyparshield.fluid.sph.loop.budget import check_run
    from hyparshield.fluid.sph.setups.tank import tank_estimate
    from hyparshield.structure.fem.settings import fem_memory

    case = study.case
    payload = _case_key(case)
    sizes = []
    for fluid in study.fluids:
        if fluid.model != "sph":
            continue
        s = sph_settings(payload, fluid, study.cells)
        estimate = tank_estimate(case.panel, case.hw, s, case.water.g)
        if memory:
            check_run(estimate, f"[sph] dp = {s.dp:g} m")
        sizes.append(estimate.memory)
    if not memory:
        return
    side_by_side = min(len(sizes), workers if workers is not None else (os.cpu_count() or 1))
    if side_by_side > 1:
        largest = sorted(sizes, reverse=True)[:side_by_side]
        check_memory(f"[sph] dp = {min(f.dp for f in study.fluids if f.dp is not None):g} m", sum(largest),
                     f"{side_by_side} SPH runs side by side (one a worker; fewer workers run fewer at once)")
    n = max(study.cells)
    check_memory(f"cells = {n}", fem_memory(n, study.layers), f"the brick model at {n} cells per quadrant")


def _sph_forces(case_payload: dict[str, Any], fluid: FluidRun, cells: tuple[int, ...], workdir: Path,
                quiet: bool) -> tuple[dict[int, Any], dict[str, Any]]:
    """One SPH run (the case's ``[sph]`` settings with this run's dp, δΦ, fvb and overrides) recording
    the panel's forces once and mapping them onto every n × n grid of ``cells``.

    ``workdir`` keeps the run's checkpoints: a study that was interrupted resumes the SPH run from
    its last checkpoint instead of starting it again."""
    from hyparshield.config import Water
    from hyparshield.fluid.models import Sph
    from hyparshield.geometry import Panel

    panel = Panel(**case_payload["panel"])
    settings = sph_settings(case_payload, fluid, cells)
    from hyparshield.fluid.sph.loop.checkpoint import CHECKPOINT_NAME

    out = workdir / "sph"
    resume = out if (out / CHECKPOINT_NAME).is_file() else None
    water = Water(hw=case_payload["hw"], rho=case_payload["rho_w"], g=case_payload["g"])
    res = Sph(settings, out=str(out), quiet=quiet, resume=str(resume) if resume else None).run(panel, water)
    return {n: res.cells_for(panel, n) for n in cells}, res.summary.to_dict()


def fem_task(case_payload: dict[str, Any], fluid_result: dict[str, Any], n: int, layers: int, base: str,
             cache: str, load_point: str = "centre") -> dict[str, Any]:
    """Run (or reuse) one FEM run on the cell forces of ``fluid_result`` at n cells per quadrant."""
    cache_dir = Path(cache)
    key = run_key("fem", {"case": case_payload, "fluid": fluid_result["key"], "n": n, "layers": layers,
                          "base": base, "load_point": load_point})
    hit = _cached(cache_dir, key)
    if hit is not None:
        return {**hit, "cached": True}
    from hyparshield.cells import load_cell_forces
    from hyparshield.geometry import Panel
    from hyparshield.structure.fem import run_fem

    panel = Panel(**case_payload["panel"])
    loads = load_cell_forces(fluid_result["files"][str(n)])
    material = Material(**case_payload["material"])
    r = run_fem(panel, loads, material, cells=n, layers=layers, base=base, rho_g=material.rho * case_payload["g"],
                load_point=load_point)
    row = {"key": key, "fluid": fluid_result["label"], "fluid_key": fluid_result["key"], "n": n,
           "cells_per_quadrant": n * n, "bricks_per_quadrant": 4 * n * n * layers, "layers": layers, "base": base,
           "load_point": load_point if loads.lam_point is not None else "centre",
           **r.reactions(),
           "monitor": {k: list(v) for k, v in r.monitor.items()}, "fem_runtime_s": r.runtime_s,
           "fluid_wall_s": fluid_result.get("wall_s"), **{f"fluid_{k}": v for k, v in fluid_result["fluid"].items()}}
    with _atomic_dir(cache_dir / key) as tmp:
        write_text_atomic(tmp / "result.json", json.dumps(row, indent=1, default=str))
    return {**row, "cached": False}


# ----------------------------------------------------------------------------
# Execution
# ----------------------------------------------------------------------------


@dataclass(frozen=True)
class StudyResult:
    """Rows (one per FEM run) with relative errors against the closed form, and the run counts."""

    rows: tuple[dict[str, Any], ...]
    reference: dict[str, float]
    reference_exact: dict[str, float]
    computed: int
    reused: int
    wall_s: float
    fluids: tuple[dict[str, Any], ...] = field(default_factory=tuple)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {"reference": self.reference, "reference_exact": self.reference_exact, "rows": list(self.rows),
                "computed": self.computed, "reused": self.reused, "wall_s": self.wall_s, "fluids": list(self.fluids)}


def _with_errors(row: dict[str, Any], ref: dict[str, float], ref_exact: dict[str, float]) -> dict[str, Any]:
    """Relative errors (:func:`~hyparshield.reactions.relative_error`, value/reference − 1) against the
    closed form (err_*, the paper's reference) and against the exact integration (err_exact_*, which also
    integrates the self-weight exactly)."""
    out = {k: v for k, v in row.items() if k != "cached"}
    for k in COMPONENTS:
        out[f"err_{k}"] = relative_error(row[k], ref[k])
        out[f"err_exact_{k}"] = relative_error(row[k], ref_exact[k])
    return out


#: seconds to wait for a Dask scheduler given by address before calling it unreachable
SCHEDULER_TIMEOUT = 10.0

#: Dask settings for the local cluster a study starts (its scheduler, nannies and workers). With Dask's
#: defaults the cluster's own housekeeping takes about 14-16 % of a core while one worker runs a long task such as
#: the SPH: the workers' 100 Hz statistical profiler, the 20 ms event-loop tick, the 100 ms memory monitor and the
#: 500 ms system monitor. On a 2-core machine the SPH's two threads lose that CPU. With these settings it is about
#: 2 % (benchmarks/bench_dask_idle.py; RESULTS.md, "The validation study"). The profile and the system monitor feed
#: only Dask's dashboard, which the local cluster does not start; the memory monitor still checks every second.
LOCAL_CLUSTER_CONFIG: dict[str, Any] = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
}


def _connect(scheduler: str) -> Any:
    """A Dask Client of the scheduler at ``scheduler``; ``ValueError`` for a malformed or unreachable address."""
    from dask.distributed import Client

    if not re.match(r"^(tcp|tls|inproc|ucx|ws|wss)://[^\s/]+", scheduler):
        raise InputError(f"--scheduler {scheduler!r}: give 'sync' or a Dask scheduler address such as "
                         "tcp://host:8786")
    try:
        return Client(scheduler, timeout=SCHEDULER_TIMEOUT)
    except (OSError, TimeoutError) as exc:
        raise InputError(f"--scheduler {scheduler!r}: no Dask scheduler answered within {SCHEDULER_TIMEOUT:g} s "
                         f"({type(exc).__name__}); check the address, or use 'sync'") from None


def check_scheduler(scheduler: str | None) -> None:
    """Raise ``ValueError`` before a study starts when ``scheduler`` (an address) is malformed or unreachable."""
    if scheduler and scheduler != "sync":
        _connect(scheduler).close()


@contextlib.contextmanager
def _client(scheduler: str | None, workers: int | None) -> Iterator[Any]:
    if scheduler == "sync":
        yield None
        return
    import dask
    from dask.distributed import Client, LocalCluster

    if scheduler:
        with _connect(scheduler) as c:
            yield c
        return
    n = workers or os.cpu_count() or 1  # (run_study checked workers ≥ 1)
    # the workers' and nannies' log below ERROR (a Ctrl-C's cancelled tasks, the nanny killing a worker that
    # does not stop) would follow the study's one "interrupted" line
    # (the settings hold for the cluster's life: its periodic callbacks are set up when it starts, and the
    # nannies hand them to the worker processes they spawn)
    with dask.config.set(LOCAL_CLUSTER_CONFIG), LocalCluster(
            n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
            silence_logs=logging.ERROR) as cl, Client(cl) as c:
        yield c


def run_study(study: Study, cache: str | Path, scheduler: str | None = None, workers: int | None = None,
              quiet: bool = False, on_done: Callable[[dict[str, Any]], None] | None = None) -> StudyResult:
    """Run every run of ``study`` (reusing cached ones) and return the rows with errors.

    ``cache``: folder of cached runs; ``scheduler``: None (local cluster, one
    worker per core or ``workers``), "sync" (in this process) or a scheduler
    address; ``on_done`` is called with each finished run (progress hooks, tests).
    """
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from hyparshield.analytic import reactions
    from hyparshield.fluid.exact import exact_reactions

    if workers is not None:  # 0 or fewer would start no worker and wait for ever
        check_int("workers", workers, lo=1, hi=1024)
    case = study.case
    payload = _case_key(case)
    args = (case.panel, case.hw, case.water.rho, case.material.rho, case.water.g)
    ref = {k: float(getattr(reactions(*args), k)) for k in COMPONENTS}
    ref_exact = {k: float(getattr(exact_reactions(*args), k)) for k in COMPONENTS}
    cache = str(Path(cache).resolve())
    t0 = time.perf_counter()
    rows: list[dict[str, Any]] = []
    fluids: list[dict[str, Any]] = []
    counts = {"computed": 0, "reused": 0}
    progress = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                        TimeRemainingColumn(), disable=quiet, transient=False)

    def done(res: dict[str, Any]) -> None:
        counts["reused" if res.get("cached") else "computed"] += 1
        (rows if "n" in res else fluids).append(res)
        progress.advance(bar)
        if on_done is not None:
            on_done(res)

    with progress, _client(scheduler, workers) as client:
        bar = progress.add_task("validation runs", total=study.size)
        if client is None:
            for fluid in study.fluids:
                fr = fluid_task(payload, fluid, study.cells, cache, True)  # the study's bar is the live display
                done(fr)
                for n in study.cells:
                    done(fem_task(payload, fr, n, study.layers, study.base, cache, study.load_point))
        else:
            from dask.distributed import as_completed

            futures = []
            for fluid in study.fluids:
                ff = client.submit(fluid_task, payload, fluid, study.cells, cache, True, pure=False)
                futures.append(ff)
                futures += [client.submit(fem_task, payload, ff, n, study.layers, study.base, cache,
                                          study.load_point, pure=False) for n in study.cells]
            for fut in as_completed(futures):
                done(fut.result())
    rows.sort(key=lambda r: (r["fluid"], r["n"]))
    return StudyResult(tuple(_with_errors(r, ref, ref_exact) for r in rows), ref, ref_exact, counts["computed"],
                       counts["reused"],
                       time.perf_counter() - t0, tuple({k: v for k, v in f.items() if k != "cached"} for f in fluids))
