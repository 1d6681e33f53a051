"""Studies: cached runs, interruption and restart, Dask execution (METHOD §4.5, issue 6)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from hyparshield.app.studies import FluidRun, Study, run_study
from hyparshield.app.studyplots import write_figures, write_table
from hyparshield.config import load_case

CELLS = (1, 2, 3)


@pytest.fixture(scope="module")
def case():
    return load_case("examples/validation.toml")


class InterruptError(Exception):
    pass


def test_interrupted_study_reuses_cached_runs(tmp_path, case) -> None:
    study = Study(case, (FluidRun("exact"),), CELLS, base="pin")
    finished = []

    def stop_after_two(res: dict) -> None:
        finished.append(res)
        if len(finished) == 2:
            raise InterruptError

    with pytest.raises(InterruptError):
        run_study(study, tmp_path, scheduler="sync", quiet=True, on_done=stop_after_two)
    # only whole runs are in the cache: no temporary folders are left behind
    assert sorted(p.name.startswith(".") for p in tmp_path.iterdir()) == [False, False]
    again = run_study(study, tmp_path, scheduler="sync", quiet=True)
    assert again.reused == 2 and again.computed == study.size - 2
    third = run_study(study, tmp_path, scheduler="sync", quiet=True)
    assert third.reused == study.size and third.computed == 0
    # extending the study (one more cell count) recomputes the fluid run's cell set but reuses FEM runs
    bigger = Study(case, (FluidRun("exact"),), (*CELLS, 4), base="pin")
    assert run_study(bigger, tmp_path, scheduler="sync", quiet=True).computed >= 1
    assert [r["err_base_x"] for r in again.rows] == [r["err_base_x"] for r in third.rows]


def test_exact_control_errors_fall_with_resolution(tmp_path, case) -> None:
    """Exact cell loads isolate the FEM error: it falls at second order in the cell size (the cell
    force acts at the cell's centre node, not at its centre of pressure)."""
    res = run_study(Study(case, (FluidRun("exact"),), (2, 4, 7), base="pin"), tmp_path, scheduler="sync",
                    quiet=True)
    errs = [abs(r["err_exact_vertex_z"]) for r in res.rows]
    assert errs[0] > errs[1] > errs[2]
    assert errs[1] / errs[2] > (7 / 4) ** 1.8  # ≈ n⁻² (measured 2.0)
    seven = res.rows[-1]
    # statics: the horizontal reaction balances the applied loads whatever the mesh
    assert abs(seven["err_base_x"]) < 1e-5
    # at 49 cells per quadrant every reaction is within 0.5 % of the closed form
    assert max(abs(seven[f"err_{k}"]) for k in ("base_x", "base_z", "vertex_z", "half_y")) < 5e-3
    csv_path, json_path = write_table(res, tmp_path / "out")
    assert csv_path.read_text().count("\n") == 4 and json.loads(json_path.read_text())["rows"]
    assert [p.name for p in write_figures(res, tmp_path / "out")] == [
        "fig8_errors.png", "fig9_variants.png", "fig10_displacements.png"]


def test_distributed_scheduler_gives_same_results(tmp_path, case) -> None:
    from dask.distributed import LocalCluster

    study = Study(case, (FluidRun("exact"),), CELLS, base="pin")
    local = run_study(study, tmp_path / "a", scheduler="sync", quiet=True)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        remote = run_study(study, tmp_path / "b", scheduler=cluster.scheduler_address, quiet=True)
    assert remote.computed == study.size
    for a, b in zip(local.rows, remote.rows, strict=True):
        for k in ("base_x", "base_z", "vertex_z", "half_y"):
            assert a[k] == b[k]


def test_local_cluster_runs_with_quiet_housekeeping() -> None:
    """The cluster a study starts hands LOCAL_CLUSTER_CONFIG to its worker processes and its scheduler (with
    Dask's defaults their housekeeping takes about 15 % of a core from the SPH: benchmarks/bench_dask_idle.py)."""
    from hyparshield.app.studies import LOCAL_CLUSTER_CONFIG, _client

    def config(keys: list[str]) -> dict:
        import dask

        return {k: dask.config.get(k) for k in keys}

    keys = list(LOCAL_CLUSTER_CONFIG)
    with _client(None, 2) as client:
        workers = client.run(config, keys)
        scheduler = client.run_on_scheduler(config, keys)
    assert len(workers) == 2
    assert all(got == LOCAL_CLUSTER_CONFIG for got in [*workers.values(), scheduler])


def test_bad_studies(case) -> None:
    with pytest.raises(ValueError, match="dp"):
        FluidRun("sph")
    with pytest.raises(ValueError, match="fluid model"):
        FluidRun("lbm")
    with pytest.raises(ValueError, match="cells"):
        Study(case, cells=(0,))
    with pytest.raises(ValueError, match="base"):
        Study(case, base="clamped")


def test_one_sph_run_serves_every_cell_grid(tmp_path, case) -> None:
    """A tiny SPH run (dp = 0.4 m, 0.2 s) feeds the FEM at n = 1 and 2 from one set of panel forces."""
    sph = FluidRun("sph", 0.4, overrides=(("t_end", 0.2), ("window", 0.1), ("arch", "cpu")))
    res = run_study(Study(case, (sph,), (1, 2), base="pin"), tmp_path, scheduler="sync", quiet=True)
    assert res.computed == 3 and len(res.rows) == 2
    fluid = res.fluids[0]
    assert fluid["meta"]["particles"] > 0
    # the two grids come from the same run, so they carry the same total load
    from hyparshield.cells import load_cell_forces

    totals = [load_cell_forces(f).total() for f in fluid["files"].values()]
    # to round-off of the load's size (a component near zero, here the y force of the half, has no relative digits)
    scale = float(np.abs(totals[0]).max())
    assert totals[0] == pytest.approx(totals[1], rel=1e-9, abs=1e-9 * scale)
    assert all(r["fluid_model"] == "sph" for r in res.rows)


def test_interrupted_sph_run_resumes_from_its_checkpoint(tmp_path, case, monkeypatch) -> None:
    """A study killed in the middle of an SPH run continues that run from its checkpoint."""
    import hyparshield.fluid.sph as sph_pkg
    from hyparshield.fluid.sph.tank.run import SphInterrupted, run_tank

    calls = []

    def first_call_is_killed(*args, **kwargs):
        calls.append(kwargs.get("resume"))
        if len(calls) == 1:
            kwargs["stop_after_steps"] = 20
        return run_tank(*args, **kwargs)

    monkeypatch.setattr(sph_pkg, "run_tank", first_call_is_killed)
    sph = FluidRun("sph", 0.4, overrides=(("t_end", 0.2), ("window", 0.1), ("arch", "cpu")))
    study = Study(case, (sph,), (1,), base="pin")
    with pytest.raises(SphInterrupted):
        run_study(study, tmp_path, scheduler="sync", quiet=True)
    res = run_study(study, tmp_path, scheduler="sync", quiet=True)
    assert calls[0] is None and calls[1] is not None  # the second call resumed
    meta = res.fluids[0]["meta"]
    assert meta["steps_this_run"] == meta["steps"] - 20
    assert not list(tmp_path.glob("*.work"))  # the work folder moved into the cached result


def test_control_at_the_centre_of_pressure_is_within_half_a_percent(tmp_path, case) -> None:
    """Issue 6: with each cell force applied at its centre of pressure (the exact integration provides it),
    the exact-loads control's FEM errors are under 0.5 % from 36 cells per quadrant on (measured: from one
    cell on; what remains, 0.30 % on Base-Z, is the printed self-weight forms of the closed form)."""
    res = run_study(Study(case, (FluidRun("exact"),), (1, 6, 7), base="pin", load_point="pressure"), tmp_path,
                    scheduler="sync", quiet=True)
    for r in res.rows:
        assert r["load_point"] == "pressure"
        assert max(abs(r[f"err_{k}"]) for k in ("base_x", "base_z", "vertex_z", "half_y")) < 5e-3
        # and against the exact integration, which also integrates the self-weight exactly
        if r["n"] >= 6:
            assert max(abs(r[f"err_exact_{k}"]) for k in ("base_x", "base_z", "vertex_z", "half_y")) < 1e-4


def test_cli_validate_variants_and_dp_sweep(tmp_path) -> None:
    """``validate --dp A,B --variants`` runs δΦ ∈ {0, 0.1} × fvb ∈ {1, 10} at each dp (tiny runs here)."""
    from typer.testing import CliRunner

    from hyparshield.cli import app

    args = ["validate", "examples/validation.toml", "--dp", "0.5,0.45", "--variants", "--cells", "1-2",
            "--t-end", "0.06", "--window", "0.03", "--scheduler", "sync", "--out", str(tmp_path), "--json"]
    res = CliRunner().invoke(app, args)
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    sph = {(f["fluid"]["dp"], f["fluid"]["delta"], f["fluid"]["fvb"]) for f in d["fluids"]
           if f["fluid"]["model"] == "sph"}
    assert sph == {(dp, delta, fvb) for dp in (0.5, 0.45) for delta in (0.0, 0.1) for fvb in (1.0, 10.0)}
    assert len(d["rows"]) == 9 * 2  # (exact + 8 SPH runs) × 2 cell grids
    assert all((tmp_path / f).is_file() for f in ("validation.csv", "fig8_errors.png", "fig9_variants.png",
                                                   "fig10_displacements.png"))


def test_unreachable_or_malformed_scheduler_is_one_line(monkeypatch):
    """Issue 16 defect 4: an unreachable --scheduler was an OSError traceback after 30 s. A malformed address
    is refused at once and an unreachable one after SCHEDULER_TIMEOUT (shortened here), one line, exit 2."""
    from pathlib import Path

    from typer.testing import CliRunner

    from hyparshield.app import studies
    from hyparshield.cli import app

    examples = Path(__file__).resolve().parents[1] / "examples"
    monkeypatch.setattr(studies, "SCHEDULER_TIMEOUT", 2.0)
    for addr, match in (("nonsense", "give 'sync' or a Dask scheduler address"),
                        ("tcp://127.0.0.1:1", "no Dask scheduler answered within 2 s")):
        res = CliRunner().invoke(app, ["validate", str(examples / "validation.toml"), "--dp", "0.5",
                                       "--scheduler", addr, "--quiet"])
        assert res.exit_code == 2 and match in res.output and "Traceback" not in res.output, res.output
