"""Bad input is refused before OpenSees starts; the ``fem`` CLI, [fem] section, VTK and plots."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hyparshield.cli import app
from hyparshield.config import Material, parse_case
from hyparshield.fluid.exact import exact_cell_forces
from hyparshield.geometry import Panel
from hyparshield.structure.fem import ColumnSpring, FemSettings, run_fem

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.fixture
def no_opensees(monkeypatch):
    """Fail the test if the adapter is reached."""
    import hyparshield.structure.fem.run as run

    def boom(*_a, **_k):
        raise AssertionError("OpenSees was started before the input was checked")

    monkeypatch.setattr(run, "solve", boom)


class _Mat:
    def __init__(self, E=30e9, nu=0.15, rho=2400.0):
        self.E, self.nu, self.rho = E, nu, rho


@pytest.mark.parametrize(("kwargs", "match"), [
    ({"cells": 0}, r"cells = 0 is out of range: must be ≥ 1"),
    ({"layers": 0}, r"layers = 0 is out of range: must be ≥ 1"),
    ({"cells": 2.5}, r"cells = 2.5 must be an integer"),
    ({"base": "clamped"}, r"base = 'clamped': allowed values are plate, hinge, pin, all"),
    ({"base": "hinge", "layers": 1}, r"base = 'hinge' needs an even number of brick layers"),
    ({"vertex": "ring"}, r"vertex = 'ring': allowed values are head, point"),
    ({"material": _Mat(E=-1e9)}, r"material.E = -1e\+09 Pa is out of range: must be > 0"),
    ({"material": _Mat(nu=0.5)}, r"material.nu = 0.5 is out of range: must be < 0.5"),
    ({"material": _Mat(nu=-1.0)}, r"material.nu = -1 is out of range: must be > -1"),
    ({"rho_g": -1.0}, r"rho_g = -1 N/m³ is out of range"),
    ({"system": "Dense"}, r"system = 'Dense'"),
])
def test_bad_input_before_opensees(validation_panel, no_opensees, kwargs, match):
    args = {"cells": 2, "layers": 1, "base": "all", "material": Material()}
    args.update(kwargs)
    cf = exact_cell_forces(validation_panel, 7.4, 2) if isinstance(args["cells"], int) and args["cells"] == 2 \
        else None
    material = args.pop("material")
    with pytest.raises(ValueError, match=match):
        run_fem(validation_panel, cf, material, **args)


def test_material_refuses_bad_values():
    with pytest.raises(ValueError, match=r"\[material\] E"):
        Material(E=-3e10)
    with pytest.raises(ValueError, match=r"\[material\] nu"):
        Material(nu=0.6)


def test_loads_for_another_mesh_or_panel(validation_panel, poc_panel, no_opensees, tmp_path):
    cf = exact_cell_forces(validation_panel, 7.4, 3)
    with pytest.raises(ValueError, match="loads have 3 cells per side per quadrant but the FEM mesh has cells = 6"):
        run_fem(validation_panel, cf, Material(), cells=6)
    path = cf.save(tmp_path / "cells.csv")
    from hyparshield.cells import load_cell_forces

    with pytest.raises(ValueError, match=r"made for a panel with tpv = 0.089 m, but the case has tpv = 0.116 m"):
        run_fem(poc_panel, load_cell_forces(path), Material(), cells=3)
    with pytest.raises(TypeError, match="loads must be a CellForces"):
        run_fem(validation_panel, np.zeros((36, 3)), Material(), cells=3)
    with pytest.raises(TypeError, match="column must be a ColumnSpring"):
        run_fem(validation_panel, cf, Material(), cells=3, column=8e6)
    flat = Panel(b1=4, b2=4, c=4, r=1.92, h=3, tpv=0.0, tpe=0.0)
    with pytest.raises(ValueError, match="needs both > 0"):
        run_fem(flat, None, Material(), cells=3)


def test_column_spring():
    c = ColumnSpring.default(30e9)
    assert (c.width, c.depth) == (0.5, 0.5)
    assert c.second_moment_half == pytest.approx(0.5**4 / 24)
    assert c.stiffness(3.0) == pytest.approx(3 * 30e9 * 0.5**4 / 24 / 27)
    assert ColumnSpring(30e9, height=6.0).stiffness(3.0) == pytest.approx(c.stiffness(6.0))
    with pytest.raises(ValueError, match=r"column\.E"):
        ColumnSpring(-1.0)


def test_fem_section():
    base = {"panel": {"b1": 4.0, "b2": 4.0, "c": 4.0, "r": 1.92, "h": 3.0, "tpv": 0.1, "tpe": 0.1},
            "water": {"hw": 5.0}}
    case = parse_case({**base, "fem": {"cells": 3, "layers": 4, "base": "pin", "column": True}})
    s = case.sections["fem"]
    assert s == FemSettings(cells=3, layers=4, base="pin", column=True, column_size=0.5)
    assert s.column_spring(30e9) == ColumnSpring.default(30e9)
    with pytest.raises(ValueError, match=r"\[fem\] has unknown key\(s\) mesh"):
        parse_case({**base, "fem": {"mesh": 3}})
    with pytest.raises(ValueError, match=r"\[fem\] cells = 0"):
        parse_case({**base, "fem": {"cells": 0}})
    with pytest.raises(ValueError, match=r"\[fem\] base = 'x'"):
        parse_case({**base, "fem": {"base": "x"}})


runner = CliRunner()


def test_cli_fem_json_and_vtk(tmp_path):
    import meshio

    vtu = tmp_path / "fem.vtu"
    res = runner.invoke(app, ["fem", str(EXAMPLES / "validation.toml"), "--cells", "2", "--supports",
                              "closed-form", "--layers", "1", "--json", "--vtk", str(vtu)])
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    assert d["cells"] == 2 and d["base"] == "pin" and d["layers"] == 1
    assert d["base_x"] == pytest.approx(-1000 * 9.81 * 7.4**2 * 4, rel=1e-5)  # ρw g hw² c (P33)
    mesh = meshio.read(vtu)
    assert mesh.points.shape == (5 * 9 * 2 + 4 * 9 * 2, 3)  # full panel, spine nodes shared
    assert mesh.point_data["displacement"].shape == mesh.points.shape
    assert mesh.cell_data["stress"][0].shape == (2 * 4 * 8, 6)
    for c, name in enumerate(("sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy", "sigma_yz", "sigma_xz")):
        np.testing.assert_array_equal(mesh.cell_data[name][0], mesh.cell_data["stress"][0][:, c])
    assert mesh.points[:, 1].min() == pytest.approx(-4.0)


def test_cli_fem_table_and_loads_file(tmp_path):
    cells = tmp_path / "cells.csv"
    assert runner.invoke(app, ["cells", str(EXAMPLES / "validation.toml"), "--cells", "2", "--out",
                               str(cells)]).exit_code == 0
    res = runner.invoke(app, ["fem", str(EXAMPLES / "validation.toml"), "--loads", str(cells), "--layers", "2",
                              "--column"])
    assert res.exit_code == 0, res.output
    assert "Vertex-Z" in res.stdout and "max |Mv|" in res.stdout and "column Nc" in res.stdout
    bad = runner.invoke(app, ["fem", str(EXAMPLES / "proof_of_concept.toml"), "--loads", str(cells)])
    assert bad.exit_code == 2 and "made for a panel with tpv" in bad.stderr
    bad = runner.invoke(app, ["fem", str(EXAMPLES / "validation.toml"), "--loads", str(cells), "--cells", "3"])
    assert bad.exit_code == 2 and "loads have 2 cells" in bad.stderr
    bad = runner.invoke(app, ["fem", str(EXAMPLES / "validation.toml"), "--layers", "0"])
    assert bad.exit_code == 2 and "layers = 0" in bad.stderr


def test_cli_plots(tmp_path):
    out = tmp_path / "m.png"
    res = runner.invoke(app, ["plot", "moments", str(EXAMPLES / "proof_of_concept.toml"), "--cells", "2",
                              "--layers", "2", "--out", str(out)])
    assert res.exit_code == 0, res.output
    assert out.stat().st_size > 10_000
    out = tmp_path / "d.png"
    res = runner.invoke(app, ["plot", "deformed", str(EXAMPLES / "validation.toml"), "--cells", "2", "--out",
                              str(out)])
    assert res.exit_code == 0, res.output
    assert out.stat().st_size > 10_000
    bad = runner.invoke(app, ["plot", "moments", str(EXAMPLES / "validation.toml"), "--layers", "1"])
    assert bad.exit_code == 2


def test_main_job_has_a_fem_stage(tmp_path):
    from hyparshield.app.pipeline import run_case
    from hyparshield.config import load_case

    summary = run_case(load_case(EXAMPLES / "validation.toml"), tmp_path, quiet=True, cells=3)
    fem = summary.fem
    assert fem.cells == 3 and set(fem.results) >= {"hinge", "pin", "all"}
    assert abs(fem.rel["hinge"]["vertex_z"]) < 0.02  # the hinge sits t/2 off the soffit line
    assert (tmp_path / "fem_hinge.json").is_file()
    assert abs(fem.rel["pin"]["base_x"]) < 1e-5
    assert abs(fem.rel["pin"]["vertex_z"]) < 0.02  # 9 cells per quadrant
    assert fem.results["all"].forces.vertex_z < fem.results["pin"].forces.vertex_z
    assert fem.to_dict()["pin"]["rel_to_closed_form"] == fem.rel["pin"]
    assert (tmp_path / "fem_pin.json").is_file() and (tmp_path / "fem_pin.vtu").is_file()
    assert json.loads((tmp_path / "summary.json").read_text())["fem"]["cells"] == 3
    thin = parse_case({"panel": {"b1": 4.0, "b2": 4.0, "c": 4.0, "r": 1.92, "h": 3.0}, "water": {"hw": 5.0}})
    skipped = run_case(thin, tmp_path / "thin", quiet=True, cells=2).fem
    assert skipped.skipped and skipped.to_dict() == {"skipped": skipped.skipped}


def test_cli_fem_shell_model_and_support_options():
    """``fem --model shell`` runs the shell model with the brick's support names; its JSON says so."""
    runner = CliRunner()
    res = runner.invoke(app, ["fem", str(EXAMPLES / "proof_of_concept.toml"), "--model", "shell", "--cells", "4",
                              "--base", "hinge", "--vertex", "head", "--zones", "0.3,1.0", "--json"])
    assert res.exit_code == 0, res.output
    d = json.loads(res.stdout)
    assert d["model"] == "shell" and d["base"] == "hinge" and d["vertex"] == "head"
    brick = runner.invoke(app, ["fem", str(EXAMPLES / "proof_of_concept.toml"), "--cells", "4", "--base", "hinge",
                                "--vertex", "head", "--zones", "0.3,1.0", "--json"])
    b = json.loads(brick.stdout)
    assert abs(d["vertex_z"] / b["vertex_z"] - 1) < 0.01 and abs(d["base_x"] / b["base_x"] - 1) < 0.01


@pytest.mark.parametrize(("args", "match"), [
    (["--model", "cube"], "--model = 'cube': allowed values are brick, shell"),
    (["--model", "shell", "--layers", "4"], "the shell model has no layers"),
    (["--base", "hinge", "--layers", "1"], "base = 'hinge' needs an even number of brick layers"),
    (["--base", "soffit"], "base = 'soffit': allowed values are plate, hinge, pin, all"),
    (["--vertex", "ring"], "--vertex = 'ring': allowed values are head, point"),
    (["--zones", "0.3"], "--zones '0.3' must be BASE,VERTEX in metres"),
    (["--zones", "0.3,1.0", "--cells", "2", "--layers", "2"], "too coarse for the base support zone"),
    (["--model", "shell", "--vtk", "x.vtu"], "--vtk writes the brick model's mesh"),
])
def test_cli_fem_bad_support_or_model_is_one_line(args, match):
    res = CliRunner().invoke(app, ["fem", str(EXAMPLES / "proof_of_concept.toml"), *args])
    assert res.exit_code == 2, res.output
    assert match in res.output and "Traceback" not in res.output


@pytest.mark.parametrize(("text", "match"), [
    ("[1, 2, 3]", "a CellForces JSON is an object with the metadata and a 'cells' list, not a list"),
    ('{"n": 1, "cells": [1, 2]}', "every entry of 'cells' must be an object"),
])
def test_fem_loads_json_of_the_wrong_shape_is_one_line(tmp_path, text, match):
    """Issue 16 defect 4: `fem --loads` given a JSON list was an AttributeError traceback."""
    f = tmp_path / "loads.json"
    f.write_text(text)
    res = CliRunner().invoke(app, ["fem", str(EXAMPLES / "validation.toml"), "--loads", str(f)])
    assert res.exit_code == 2 and match in res.output and "Traceback" not in res.output
