"""The core CLI commands: JSON in SI units, tables in kN, exit code 2 on bad input."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from hyparshield.cells import load_cell_forces
from hyparshield.cli import app

runner = CliRunner()
CASE = "examples/validation.toml"


def _json(args: list[str]) -> dict:
    res = runner.invoke(app, args)
    assert res.exit_code == 0, res.output
    return json.loads(res.stdout)


def test_geometry_json() -> None:
    d = _json(["geometry", CASE, "--json"])
    assert d["theta_star_deg"] == pytest.approx(68.18, abs=0.01)
    assert d["area"] == pytest.approx(64.0)
    assert {"h_star", "db", "r_over_area", "volume", "weight"} <= set(d)


@pytest.mark.parametrize("method", ["analytic", "exact"])
def test_reactions_json(method: str) -> None:
    d = _json(["reactions", CASE, "--json", "--method", method])
    assert {"base_x", "base_z", "vertex_z", "half_y", "uplift"} <= set(d)
    assert d["uplift"] is True and d["method"] == method
    assert abs(d["base_x"]) == pytest.approx(2.149e6, rel=1e-3)  # N, paper §2.5


def test_reactions_table_and_hw_override() -> None:
    res = runner.invoke(app, ["reactions", CASE, "--hw", "2.0"])
    assert res.exit_code == 0 and "kN" in res.stdout and "Base-X" in res.stdout
    d = _json(["reactions", CASE, "--hw", "2.0", "--json"])
    assert d["hw"] == 2.0 and d["uplift"] is False


def test_cells_command(tmp_path) -> None:
    out = tmp_path / "cf.csv"
    res = runner.invoke(app, ["cells", CASE, "--cells", "2", "--out", str(out)])
    assert res.exit_code == 0, res.output
    cf = load_cell_forces(out)
    assert cf.n == 2 and cf.model == "exact"


@pytest.mark.parametrize("args", [
    ["reactions", "missing.toml"],
    ["reactions", CASE, "--hw", "-1"],
    ["reactions", CASE, "--method", "magic"],
    ["cells", CASE, "--cells", "0", "--out", "x.csv"],
    ["cells", CASE, "--out", "x.txt"],
])
def test_bad_input_exits_2_with_one_line(args: list[str]) -> None:
    res = runner.invoke(app, args)
    assert res.exit_code == 2
    assert res.stderr.startswith("error: ") and res.stderr.count("\n") == 1


def test_run_writes_outputs(tmp_path) -> None:
    res = runner.invoke(app, ["run", CASE, "--out", str(tmp_path), "--json"])
    assert res.exit_code == 0, res.output
    summary = json.loads(res.stdout)
    assert (tmp_path / "summary.json").is_file() and (tmp_path / "panel.vtu").is_file()
    assert summary["reactions"]["analytic"]["uplift"] is True
    assert abs(summary["comparison"]["hydrostatic"]["vertex_z"]["rel"]) < 1e-3


def test_version_option():
    """`hyparshield --version` prints the package version and exits 0 (issue 16, the practitioner's finish)."""
    from hyparshield import __version__

    res = CliRunner().invoke(app, ["--version"])
    assert res.exit_code == 0 and res.output.strip() == f"hyparshield {__version__}"


@pytest.mark.parametrize(("args", "kind"), [
    (["cells", "examples/validation.toml", "--cells", "2", "--out", "{dir}"], "folder"),
    (["plot", "panel", "examples/validation.toml", "--out", "{dir}"], "folder"),
    (["plot", "force-polygon", "examples/validation.toml", "--out", "{dir}"], "folder"),
    (["plot", "moments", "examples/proof_of_concept.toml", "--out", "{dir}"], "folder"),
    (["plot", "deformed", "examples/validation.toml", "--out", "{dir}"], "folder"),
    (["fem", "examples/validation.toml", "--cells", "2", "--vtk", "{dir}"], "folder"),
    (["uplift", "--plot", "{dir}"], "folder"),
    (["run", "examples/validation.toml", "--out", "{file}"], "file"),
    (["design", "examples/proof_of_concept.toml", "--out", "{file}"], "file"),
    (["sph", "examples/validation.toml", "--out", "{file}", "--dp", "0.5"], "file"),
    (["validate", "examples/validation.toml", "--out", "{file}"], "file"),
    (["dualsphysics", "write", "examples/validation.toml", "--out", "{file}"], "file"),
    (["cells", "examples/validation.toml", "--out", "{file}/x.csv"], "parent"),
])
def test_output_paths_are_checked_before_any_computation(tmp_path, args, kind):
    """Issue 16 defect 3/4: an output path that is an existing file (for a folder), a folder (for a file) or
    under a file was a traceback, for `sph` only at its first checkpoint minutes in. Each is now one line and
    exit 2 before the case is even read."""
    folder = tmp_path / "a_folder.png"
    folder.mkdir()
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    argv = [a.replace("{dir}", str(folder)).replace("{file}", str(blocker)) for a in args]
    res = CliRunner().invoke(app, argv)
    assert res.exit_code == 2, res.output
    assert "Traceback" not in res.output
    want = {"folder": "is a folder", "file": "is an existing file", "parent": "is a file, not a folder"}[kind]
    assert want in res.output, res.output


def test_help_keeps_the_section_names_and_parse_errors_are_short():
    """Issue 16: Rich markup swallowed "[design]", "[fem]", "[sph]" in the help, and an option-parse error was a
    six-line box. The help is plain text now and the error three short lines, exit 2."""
    res = CliRunner().invoke(app, ["design", "--help"])
    assert res.exit_code == 0 and "[design] section is optional" in res.output
    res = CliRunner().invoke(app, ["fem", "--help"])
    assert "(default: [fem] cells or 6" in " ".join(res.output.split())
    res = CliRunner().invoke(app, ["fem", "examples/validation.toml", "--cells", "abc"])
    assert res.exit_code == 2 and len(res.output.strip().splitlines()) <= 4 and "'--cells'" in res.output
