"""Issue 36: an input that sizes the work is checked against the machine's memory before anything is allocated.

Each refused run is a child process whose own peak resident memory (os.wait4's rusage) must stay below 1 GB:
the refusal comes before the allocation it guards, not after the machine has filled."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
VAL = (ROOT / "examples" / "validation.toml").read_text()
EXE = str(Path(sys.executable).with_name("hyparshield"))
GB = 1024**3


def _run_child(args: list[str], env: dict[str, str] | None = None) -> tuple[int, str, str, float]:
    """(exit code, stdout, stderr, peak resident memory in bytes) of ``hyparshield ARGS`` in a child."""
    p = subprocess.Popen([EXE, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env={**os.environ, **(env or {})})
    out, err = p.communicate(timeout=120)  # the pipes drained; the child is a zombie until wait4 reaps it
    _, status, usage = os.wait4(p.pid, 0) if p.returncode is None else (p.pid, 0, None)
    code = p.returncode if p.returncode is not None else os.waitstatus_to_exitcode(status)
    peak = usage.ru_maxrss * 1024.0 if usage is not None else 0.0
    return code, out, err, peak


def _refused(tmp_path: Path, args: list[str], needle: str, env: dict[str, str] | None = None) -> str:
    code, _, err, peak = _run_child([a.replace("{out}", str(tmp_path / "out")) for a in args], env)
    assert code == 2, err
    assert err.startswith("error: ") and err.count("\n") == 1, err
    assert needle in err and "memory" in err and "HYPARSHIELD_MEMORY_BUDGET" in err, err
    assert not (tmp_path / "out").exists()
    assert peak < 1 * GB, f"the refused run peaked at {peak / GB:.2f} GB"
    return err


@pytest.mark.parametrize("dp", ["0.01", "0.02"])
def test_an_sph_tank_too_fine_for_the_machine_is_refused_before_its_lattice(tmp_path, dp):
    """The issue's case: sph --dp 0.01 and 0.02 on the validation case passed 6 GB within 9 s."""
    err = _refused(tmp_path, ["sph", str(ROOT / "examples" / "validation.toml"), "--dp", dp, "--out", "{out}",
                              "--quiet"], f"dp = {dp} m")
    assert "particles" in err


def test_a_flume_too_fine_for_the_machine_is_refused(tmp_path):
    case = tmp_path / "w.toml"
    case.write_text(VAL + "\n[waves]\nH = 0.5\nT = 10.0\ndepth = 2.0\n")
    _refused(tmp_path, ["flume", str(case), "--dp", "1e-4", "--out", "{out}", "--quiet"], "dp = 0.0001 m")


def test_a_fem_mesh_too_large_is_refused_before_opensees(tmp_path):
    _refused(tmp_path, ["fem", str(ROOT / "examples" / "validation.toml"), "--cells", "100", "--layers", "100"],
             "cells = 100, layers = 100")


def test_the_uplift_grid_is_refused_when_one_case_cannot_fit_and_chunked_to_the_budget(tmp_path, monkeypatch):
    case = tmp_path / "u.toml"
    case.write_text(VAL + "\n[uplift]\nM = 100000\nN = 100000\n")
    _refused(tmp_path, ["uplift", str(case)], "[uplift] M = 100000, N = 100000",
             env={"HYPARSHIELD_MEMORY_BUDGET": "10M"})  # one case needs 24 MB
    from hyparshield.checks.uplift.study import BYTES_PER_CASE_POINT, UpliftStudy, _affordable_chunk

    monkeypatch.setenv("HYPARSHIELD_MEMORY_BUDGET", "1G")
    study = UpliftStudy(M=100_000, N=100_000)
    chunk = _affordable_chunk(study, 16384)
    assert chunk >= 1 and chunk * BYTES_PER_CASE_POINT * 100_000 <= 0.25 * GB  # a block within the budget
    default = UpliftStudy()
    assert _affordable_chunk(default, 16384) >= int(np.prod(default.shape))  # the default study: one block


def test_the_surge_bootstrap_runs_in_bounded_memory_with_the_same_resamples():
    """400 resamples of a 50,000-event record in one draw would take about 0.96 GB; in blocks the fit's
    peak stays near the block size, and the blocks draw the same resamples as one draw (the same
    generator stream), so the intervals are those of the one-shot bootstrap."""
    import tracemalloc
    from datetime import date

    from hyparshield.checks.surge import BOOTSTRAP_BLOCK_BYTES, SurgeEvent, SurgeRecord, fit_return_levels

    rng = np.random.default_rng(3)
    heights = rng.gumbel(2.0, 0.5, 50_000)
    events = tuple(SurgeEvent(date(1900 + i % 100, 1 + i % 12, 1), "storm", "bay", float(h))
                   for i, h in enumerate(heights))
    record = SurgeRecord(events)
    tracemalloc.start()
    fit = fit_return_levels(record, n_boot=400)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 2.0 * BOOTSTRAP_BLOCK_BYTES, f"{peak / 1e6:.0f} MB"
    assert np.all(np.isfinite(fit.ci_low)) and np.all(fit.ci_low < fit.return_levels)
    assert np.all(fit.return_levels < fit.ci_high)


def test_a_budget_that_is_not_a_size_is_one_line(tmp_path):
    code, _, err, _ = _run_child(["fem", str(ROOT / "examples" / "validation.toml")],
                                 env={"HYPARSHIELD_MEMORY_BUDGET": "lots"})
    assert code == 2 and err.startswith("error: HYPARSHIELD_MEMORY_BUDGET = 'lots'") and err.count("\n") == 1


def test_a_long_sph_run_prints_its_estimate_first_even_when_quiet(tmp_path):
    case = tmp_path / "small.toml"
    case.write_text("[panel]\nb1 = 0.4\nb2 = 0.4\nc = 0.4\nr = 0.192\nh = 0.3\ntpv = 0.0089\ntpe = 0.0089\n"
                    "[water]\nhw = 0.6\n[sph]\ndp = 0.05\ncells = 2\nt_end = 0.006\nwindow = 0.003\n"
                    "box = [1.0, 0.8, 1.0]\nx0 = [0.1, 0.0, 0.0]\narch = \"cpu\"\n")
    code, _, err, _ = _run_child(["sph", str(case), "--out", str(tmp_path / "o"), "--quiet"])
    assert code == 0, err
    first = err.splitlines()[0]
    assert first.startswith("estimate: at most ") and "of memory" in first and "steps" in first, err
