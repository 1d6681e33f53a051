"""DualSPHysics interop: the GenCase case written (parsed back with xml.etree) and ComputeForces CSVs read.

The CSV layout is ComputeForces' (DualSPHysics v5 ``-savecsv``): one file per
selection, ``Part;Time [s];Np;ForceFluid.x [N];ForceFluid.y [N];ForceFluid.z [N];ForceFluid [N]``.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from hyparshield.cells import cell_grid, load_cell_forces
from hyparshield.cli import app
from hyparshield.fluid.dualsphysics import (
    FORCE_FILE,
    MK_FIRST,
    boundary_layers,
    read_computeforces_csv,
    read_force_history,
    read_forces,
    write_case,
)
from hyparshield.fluid.exact import exact_cell_forces
from hyparshield.fluid.sph.settings import SphSettings

X0 = (0.5, 0.0, 0.0)
HEADER = "Part;Time [s];Np;ForceFluid.x [N];ForceFluid.y [N];ForceFluid.z [N];ForceFluid [N]"


# ---------------------------------------------------------------------------- writer
def _walk(xml: Path) -> tuple[ET.Element, dict[int, list[np.ndarray]], list[ET.Element]]:
    """Root, drawquadri point arrays per mkbound, and the tank drawboxes (in mainlist order)."""
    root = ET.parse(xml).getroot()
    ml = root.find("casedef/geometry/commands/mainlist")
    assert ml is not None
    quads: dict[int, list[np.ndarray]] = {}
    boxes = []
    mk = None
    for el in ml:
        if el.tag == "setmkbound":
            mk = int(el.get("mk"))
        elif el.tag == "setmkfluid":
            mk = None
        elif el.tag == "drawquadri":
            quads.setdefault(mk, []).append(np.array([[float(p.get(a)) for a in "xyz"] for p in el.findall("point")]))
        elif el.tag == "drawbox":
            assert mk == 0
            boxes.append(el)
    return root, quads, boxes


def _params(root: ET.Element) -> dict[str, str]:
    return {p.get("key"): p.get("value") for p in root.findall("execution/parameters/parameter")}


def test_case_tank_water_cells_and_parameters(tmp_path, validation_panel):
    panel, hw, n = validation_panel, 7.4, 2
    s = SphSettings(delta=0.1, fvb=10.0, series_every=0.05)
    w = write_case(panel, hw, n, s, tmp_path / "Val_Def.xml", sub=1)
    root, quads, boxes = _walk(w.xml)
    L = boundary_layers(s)
    assert L * s.dp >= 2 * s.hs - 1e-12 and w.layers == L + 1
    # constants (METHOD §4.1)
    k = root.find("casedef/constantsdef")
    assert float(k.find("coefh").get("value")) == pytest.approx(s.coefh)
    assert float(k.find("coefsound").get("value")) == 20.0
    assert float(k.find("cflnumber").get("value")) == 0.2
    assert float(k.find("gravity").get("z")) == pytest.approx(-9.81)
    assert k.find("hswl").get("auto") == "true" and k.find("rhopgradient").get("value") == "2"
    assert float(root.find("casedef/geometry/definition").get("dp")) == 0.1
    p = _params(root)
    assert p["Kernel"] == "2" and p["ViscoTreatment"] == "1" and p["StepAlgorithm"] == "1"
    assert p["VerletSteps"] == "200" and float(p["Visco"]) == 0.01 and float(p["ViscoBoundFactor"]) == 10.0
    assert p["DensityDT"] == "1" and float(p["DensityDTvalue"]) == 0.1
    assert float(p["TimeMax"]) == 15.0 and float(p["TimeOut"]) == 0.05
    assert float(p["RhopOutMin"]) == 700.0 and float(p["RhopOutMax"]) == 1300.0
    assert _params(ET.parse(write_case(panel, hw, n, SphSettings(), tmp_path / "B_Def.xml").xml).getroot()
                   )["DensityDT"] == "0"
    assert _params(ET.parse(write_case(panel, hw, n, SphSettings(scheme="symplectic"), tmp_path / "C_Def.xml").xml
                            ).getroot())["StepAlgorithm"] == "2"
    assert _params(ET.parse(write_case(panel, hw, n, SphSettings(delta=0.1, ddt="fourtakas"),
                                       tmp_path / "D_Def.xml").xml).getroot())["DensityDT"] == "2"

    # tank: solid slabs that enclose the 6 x 8 x 10 m interior without entering it
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    front = False
    for b in boxes:
        assert b.find("boxfill").text == "solid"
        p0 = np.array([float(b.find("point").get(a)) for a in "xyz"])
        p1 = p0 + np.array([float(b.find("size").get(a)) for a in "xyz"])
        lo, hi = np.minimum(lo, p0), np.maximum(hi, p1)
        inside = np.all(p0 < np.array([6.0, 4.0, 10.0]) - 1e-9) and np.all(p1 > np.array([0.0, -4.0, 0.0]) + 1e-9)
        assert not inside, "a wall enters the tank interior"
        front |= bool(np.isclose(p1[0], 0.0) and p0[0] < 0 and p1[2] - p0[2] >= 10.0)
    t = L * s.dp
    np.testing.assert_allclose(lo, [-t, -4 - t, -t])
    np.testing.assert_allclose(hi, [6 + t, 4 + t, 10])
    assert front

    # water: flood fill from a seed between the front wall and the shield, up to the free surface
    fb = root.find("casedef/geometry/commands/mainlist/fillbox")
    assert fb.find("modefill").text == "void"
    seed = np.array([float(fb.get(a)) for a in "xyz"])
    z_w = panel.tpe * math.cos(panel.theta_star) + hw
    assert 0 < seed[0] < X0[0] and 0 < seed[2] < z_w
    p0 = np.array([float(fb.find("point").get(a)) for a in "xyz"])
    size = np.array([float(fb.find("size").get(a)) for a in "xyz"])
    np.testing.assert_allclose(p0, [0, -4, 0])
    np.testing.assert_allclose(p0 + size, [6, 4, z_w + s.dp / 4])
    # the lattice has a plane at z_w − dp/2, so the top fluid layer fills up to the free surface
    defn = root.find("casedef/geometry/definition")
    ref = np.array([float(defn.find("pointref").get(a)) for a in "xyz"])
    pmin = np.array([float(defn.find("pointmin").get(a)) for a in "xyz"])
    for steps in ((z_w - s.dp / 2 - ref[2]) / s.dp, (pmin - ref) / s.dp):  # pointmin on the same lattice
        np.testing.assert_allclose(steps, np.round(steps), atol=1e-8)
    assert ref[0] == 0 and ref[1] == pytest.approx(s.dp / 2)  # y planes at ±(c − dp/2): centred between the walls

    # shield: one mkbound per cell (mkbound = 1 + cell id), one quad per layer with the cell's corners
    grid = cell_grid(panel, n, X0)
    assert sorted(k for k in quads if k) == list(range(1, grid.size + 1))
    for i in range(grid.size):
        layers = quads[1 + i]
        assert len(layers) == L + 1
        np.testing.assert_allclose(layers[0], grid.corners[i], atol=1e-8)
        for j, q in enumerate(layers):
            off = q - layers[0]
            np.testing.assert_allclose(np.linalg.norm(off, axis=1), j * s.dp, atol=1e-8)
            assert np.all(off[:, 0] >= -1e-12)  # into the panel, away from the water (+x)
    assert w.mks == tuple(range(MK_FIRST, MK_FIRST + grid.size)) and w.n_quads == grid.size * (L + 1)
    # the ComputeForces script: one run per cell Mk, files the reader recognises
    sh = w.script.read_text()
    assert f"seq {MK_FIRST} {MK_FIRST + grid.size - 1}" in sh and "-onlymk:${mk}" in sh and "-savecsv" in sh
    assert json.loads(w.manifest.read_text())["mks"] == list(w.mks)
    assert not [f for f in tmp_path.iterdir() if f.name.startswith(".")]  # atomic: no temporaries left


def test_subdivided_cells_follow_the_shield(tmp_path, validation_panel):
    w = write_case(validation_panel, 7.4, 1, SphSettings(), tmp_path / "S_Def.xml")
    assert w.sub > 1
    _, quads, _ = _walk(w.xml)
    grid = cell_grid(validation_panel, 1, X0)
    for i in range(grid.size):
        front = quads[1 + i][: w.sub**2]
        pts = np.concatenate(front)
        for corner in grid.corners[i]:
            assert np.min(np.linalg.norm(pts - corner, axis=1)) < 1e-8
    # neighbouring cells share the offset corners behind the spine (normals averaged over the crease)
    back_lo = np.concatenate(quads[1][-w.sub**2:])
    back_up = np.concatenate(quads[2][-w.sub**2:])
    d = np.linalg.norm(back_lo[:, None] - back_up[None], axis=-1)
    assert np.sum(d.min(axis=1) < 1e-8) >= w.sub + 1


def test_writer_errors(tmp_path, validation_panel):
    with pytest.raises(ValueError, match="shortest cell edge"):
        write_case(validation_panel, 7.4, 7, SphSettings(dp=0.7), tmp_path / "a_Def.xml")
    with pytest.raises(ValueError, match="window"):
        write_case(validation_panel, 7.4, 2, SphSettings(t_end=5.0, window=7.5), tmp_path / "a_Def.xml")
    with pytest.raises(ValueError, match="top of the shield"):
        write_case(validation_panel, 7.6, 2, SphSettings(), tmp_path / "a_Def.xml")
    with pytest.raises(ValueError, match=r"box width"):
        write_case(validation_panel, 7.4, 2, SphSettings(box=(6.0, 9.0, 10.0)), tmp_path / "a_Def.xml")
    with pytest.raises(ValueError, match=r"\.xml"):
        write_case(validation_panel, 7.4, 2, SphSettings(), tmp_path / "a.txt")
    assert not list(tmp_path.iterdir())


# ---------------------------------------------------------------------------- reader
TAU, OMEGA = 8.0, 2 * math.pi * 0.45


def _osc_amp(E: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(7)
    return rng.uniform(0.2, 0.6, (E, 3)), rng.uniform(0, 2 * math.pi, (E, 3))


def _signal(F: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Per-cell force history: hydrostatic F (E, 3) plus a decaying oscillation, shape (T, E, 3)."""
    A, phi = _osc_amp(F.shape[0])
    amp = A * np.abs(F).max()
    return F[None] + amp[None] * np.exp(-t[:, None, None] / TAU) * np.cos(OMEGA * t[:, None, None] + phi[None])


def _mean_signal(F: np.ndarray, a: float, b: float) -> np.ndarray:
    """Exact time average over [a, b] of :func:`_signal` (closed-form integral of e^(−t/τ) cos(ωt + φ))."""
    A, phi = _osc_amp(F.shape[0])
    amp = A * np.abs(F).max()
    k = -1.0 / TAU

    def prim(t: float) -> np.ndarray:
        return math.exp(k * t) * (k * np.cos(OMEGA * t + phi) + OMEGA * np.sin(OMEGA * t + phi)) / (k**2 + OMEGA**2)

    return F + amp * (prim(b) - prim(a)) / (b - a)


def _write_csvs(folder: Path, t: np.ndarray, f: np.ndarray, mk_first: int = MK_FIRST, sep: str = ";") -> None:
    folder.mkdir(parents=True, exist_ok=True)
    for i in range(f.shape[1]):
        rows = [HEADER.replace(";", sep)]
        for k, tk in enumerate(t):
            fx, fy, fz = f[k, i]
            rows.append(sep.join([str(k), f"{tk:.6f}", "1234", f"{fx:.9e}", f"{fy:.9e}", f"{fz:.9e}",
                                  f"{math.sqrt(fx * fx + fy * fy + fz * fz):.9e}"]))
        (folder / (FORCE_FILE.format(mk=mk_first + i) + ".csv")).write_text("\n".join(rows) + "\n")


@pytest.fixture
def histories(tmp_path, validation_panel):
    F = exact_cell_forces(validation_panel, 7.4, 2, x0=X0).force
    t = np.round(np.arange(0, 751) * 0.02, 10)  # 0 … 15 s, TimeOut 0.02 s
    f = _signal(F, t)
    _write_csvs(tmp_path / "forces", t, f)
    return tmp_path / "forces", F, t, f


def test_read_forces_time_average(histories, validation_panel, tmp_path):
    folder, F, _, f = histories
    cf = read_forces(folder, validation_panel, 2, window=7.5)
    expected = _mean_signal(F, 7.5, 15.0)
    scale = np.abs(F).max()
    np.testing.assert_allclose(cf.force, expected, atol=2e-5 * scale)
    assert np.abs(cf.force - F).max() > 1e-3 * scale  # the oscillation is not negligible here
    assert np.abs(f[-1] - expected).max() > 1e-3 * scale  # nor is the last sample the average
    assert cf.model == "dualsphysics" and cf.settings["samples"] == 376 and cf.settings["window"] == 7.5
    assert len(cf.settings["files"]) == 16
    np.testing.assert_allclose(cf.grid.corners, cell_grid(validation_panel, 2, X0).corners)
    out = cf.save(tmp_path / "cf.csv")
    back = load_cell_forces(out)
    np.testing.assert_allclose(back.force, cf.force, rtol=1e-14)
    # the series for convergence plots: totals over the shield
    hist = read_force_history(folder, 2)
    np.testing.assert_allclose(hist.total(), f.sum(axis=1), rtol=1e-8, atol=1e-6 * scale)


def test_window_start_between_samples_is_interpolated(tmp_path, validation_panel):
    t = np.round(np.arange(0, 101) * 0.1, 10)  # 0 … 10 s
    a, b = np.arange(48.0).reshape(16, 3), np.linspace(-3, 3, 48).reshape(16, 3)
    f = a[None] + b[None] * t[:, None, None]  # linear: the trapezoid average is exact
    _write_csvs(tmp_path / "lin", t, f)
    cf = read_forces(tmp_path / "lin", validation_panel, 2, window=3.33)
    np.testing.assert_allclose(cf.force, a + b * (10.0 - 3.33 / 2), rtol=1e-9, atol=1e-9)


def test_comma_separator_mapping_and_other_mks(tmp_path, validation_panel, histories):
    folder, F, t, f = histories
    _write_csvs(tmp_path / "comma", t[:400], f[:400], mk_first=31, sep=",")
    (tmp_path / "comma" / "Tank_mk0010.csv").write_text(HEADER + "\n0;0;1;1;2;3;4\n")  # another Mk: ignored
    cf = read_forces(tmp_path / "comma", validation_panel, 2, window=2.0, mk_first=31)
    mapping = {MK_FIRST + i: folder / (FORCE_FILE.format(mk=MK_FIRST + i) + ".csv") for i in range(16)}
    cf2 = read_forces(mapping, validation_panel, 2, window=2.0)
    assert cf.settings["t_last"] == pytest.approx(7.98) and cf2.settings["t_last"] == 15.0
    np.testing.assert_allclose(cf.force, _mean_signal(F, 5.98, 7.98), atol=2e-5 * np.abs(F).max())


def _one(tmp_path: Path, body: str, name: str = "Cell_mk0011.csv", header: str = HEADER) -> Path:
    p = tmp_path / name
    p.write_text(header + "\n" + body)
    return p


def test_reader_errors(tmp_path, validation_panel, histories):
    folder, _, t, f = histories
    bad = _one(tmp_path, "0;0.0;10;1;2;3;4\n1;0.5;10;1;oops;3;4\n")
    with pytest.raises(ValueError, match=r"line 3, column 'ForceFluid\.y \[N\]': 'oops' is not a number"):
        read_computeforces_csv(bad)
    with pytest.raises(ValueError, match="no ForceFluid"):
        read_computeforces_csv(_one(tmp_path, "0;0;1\n", header="Part;Time [s];Np"))
    with pytest.raises(ValueError, match="Time"):
        read_computeforces_csv(_one(tmp_path, "0;1;2;3\n", header="Part;Np;ForceFluid.x [N];ForceFluid.y [N];"
                                                                  "ForceFluid.z [N]"))
    with pytest.raises(ValueError, match=r"line 3.*does not increase"):
        read_computeforces_csv(_one(tmp_path, "0;1.0;10;1;2;3;4\n1;1.0;10;1;2;3;4\n"))
    with pytest.raises(ValueError, match="line 2: 4 fields"):
        read_computeforces_csv(_one(tmp_path, "0;1.0;10;1\n"))
    with pytest.raises(ValueError, match="2-D"):
        read_computeforces_csv(_one(tmp_path, "0;1;1;1;1;1;1\n", header=HEADER.replace("[N]", "[N/m]")))
    with pytest.raises(ValueError, match="not followed by any data"):
        read_computeforces_csv(_one(tmp_path, ""))
    with pytest.raises(ValueError, match="does not exist"):
        read_computeforces_csv(tmp_path / "nope.csv")
    # a missing cell, a too-short series, files from different parts, names without an Mk
    (folder / "Cell_mk0014.csv").unlink()
    with pytest.raises(ValueError, match=r"1 of the 16 cells: cell 3 \(Mk 14\)"):
        read_forces(folder, validation_panel, 2)
    _write_csvs(tmp_path / "short", t[:251], f[:251])
    with pytest.raises(ValueError, match=r"spans 5 s .*shorter than the averaging window = 7.5 s"):
        read_forces(tmp_path / "short", validation_panel, 2, window=7.5)
    _write_csvs(tmp_path / "mixed", t, f)
    _write_csvs(tmp_path / "mixed2", t + 0.01, f)
    (tmp_path / "mixed2" / "Cell_mk0013.csv").replace(tmp_path / "mixed" / "Cell_mk0013.csv")
    with pytest.raises(ValueError, match=r"Cell_mk0013\.csv: sample 1 is at t = 0\.01 s"):
        read_forces(tmp_path / "mixed", validation_panel, 2)
    with pytest.raises(ValueError, match="cannot tell the Mk"):
        read_forces([_one(tmp_path, "0;0;1;1;1;1;1\n", name="forces.csv")], validation_panel, 1)
    with pytest.raises(ValueError, match="window"):
        read_forces(tmp_path / "nowhere", validation_panel, 2, window=0.0)


# ---------------------------------------------------------------------------- CLI
def test_cli_write_and_read(tmp_path, histories):
    folder, F, _, _ = histories
    r = CliRunner().invoke(app, ["dualsphysics", "write", "examples/validation.toml", "--out", str(tmp_path / "d"),
                                 "--cells", "2"])
    assert r.exit_code == 0, r.output
    xml = tmp_path / "d" / "Validation_Def.xml"
    assert xml.is_file() and (tmp_path / "d" / "computeforces.sh").is_file()
    out = tmp_path / "cf.csv"
    r = CliRunner().invoke(app, ["dualsphysics", "read", "examples/validation.toml", str(folder), "--cells", "2",
                                 "--out", str(out), "--window", "7.5", "--series", str(tmp_path / "tot.csv")])
    assert r.exit_code == 0, r.output
    cf = load_cell_forces(out)
    np.testing.assert_allclose(cf.force, _mean_signal(F, 7.5, 15.0), atol=2e-5 * np.abs(F).max())
    assert len((tmp_path / "tot.csv").read_text().splitlines()) == 752
    r = CliRunner().invoke(app, ["dualsphysics", "read", "examples/validation.toml", str(folder), "--cells", "3",
                                 "--out", str(out)])
    assert r.exit_code == 2 and "error: no force file" in r.output
    r = CliRunner().invoke(app, ["dualsphysics", "write", "examples/validation.toml", "--out", str(tmp_path / "e"),
                                 "--dp", "-1"])
    assert r.exit_code == 2 and "dp" in r.output


def test_gencase_replay_edge_cells_width_and_counts(tmp_path, validation_panel):
    """Issue 19: replay the exported geometry on the dp lattice in GenCase's order (a later command overwrites an
    earlier one; hyparshield.fluid.gencase_model). The tank is drawn after the shield, so no cell keeps a particle
    outside the tank (before: the 34 edge cells of 144 held 1.3-1.9 thousand floor and wall particles), the water
    fills the panel's width (8 m, before 7.9 m: the side walls sat on lattice planes), no water lies behind the
    panel, and the manifest states the counts a user should see after GenCase."""
    from hyparshield.fluid.gencase_model import rasterise

    panel, hw, n = validation_panel, 7.4, 6
    s = SphSettings(dp=0.2)
    w = write_case(panel, hw, n, s, tmp_path / "V_Def.xml")
    model = rasterise(ET.parse(w.xml).getroot())
    cell = (model.mk >= w.mk_first) & (model.mk < w.mk_first + len(w.mks))
    pc = model.points[cell]
    assert np.all(np.abs(pc[:, 1]) < panel.c) and np.all(pc[:, 2] > 0) and np.all(pc[:, 0] > 0)
    assert set(np.unique(model.mk[cell])) == set(w.mks)  # every cell holds particles
    fl = model.points[model.fluid]
    assert fl[:, 1].max() == pytest.approx(panel.c - s.dp / 2) and fl[:, 1].min() == pytest.approx(-panel.c + s.dp / 2)
    man = json.loads(w.manifest.read_text())["expected"]
    assert man["effective_width"] == pytest.approx(2 * panel.c)
    assert man["cell_particles_outside_tank"] == 0 and man["fluid_behind_panel"] == 0
    assert man["fluid"] == model.n_fluid and sum(man["counts_by_mk"].values()) == len(model.mk)
    assert man["freeboard"] == pytest.approx(0.02705, abs=1e-4)
    # the wall layers the XML comment states are what the slabs hold
    pw = model.points[model.mk == 10]
    side = pw[(pw[:, 1] > panel.c) & (pw[:, 0] > 0.5) & (pw[:, 0] < 5.5) & (pw[:, 2] > 1) & (pw[:, 2] < 9)]
    assert len(np.unique(np.round(side[:, 1], 9))) == boundary_layers(s)


def _gencase_out(path: Path, fluid: int, fixed: dict[int, int]) -> Path:
    """A GenCase output XML's <execution><particles> block (DualSPHysics v5 layout: <fixed mkbound mk begin count>
    and <fluid mkfluid mk begin count>), with the given counts."""
    path.mkdir(parents=True, exist_ok=True)
    rows, begin = [], 0
    for mk, n in sorted(fixed.items()):
        rows.append(f'<fixed mkbound="{mk - 10}" mk="{mk}" begin="{begin}" count="{n}" />')
        begin += n
    rows.append(f'<fluid mkfluid="0" mk="1" begin="{begin}" count="{fluid}" />')
    (path / "Validation.xml").write_text(f'<?xml version="1.0"?><case><casedef /><execution><particles np='
                                         f'"{begin + fluid}" nb="{begin}">{"".join(rows)}</particles></execution>'
                                         "</case>\n")
    return path


def test_cli_read_compares_gencase_counts(tmp_path, histories):
    """``dualsphysics read --gencase`` compares GenCase's particle counts with the manifest's: silent when they
    agree, one warning line when the fluid count is off (water behind the panel), exit 2 for a folder without
    a GenCase output."""
    folder, _, _, _ = histories
    runner = CliRunner()
    r = runner.invoke(app, ["dualsphysics", "write", "examples/validation.toml", "--out", str(tmp_path / "d"),
                            "--cells", "2"])
    assert r.exit_code == 0, r.output
    exp = json.loads((tmp_path / "d" / "Validation_hyparshield.json").read_text())["expected"]
    fixed = {int(k): v for k, v in exp["counts_by_mk"].items() if int(k) >= 10}
    base = ["dualsphysics", "read", "examples/validation.toml", str(folder), "--cells", "2", "--out",
            str(tmp_path / "cf.csv")]
    ok = _gencase_out(tmp_path / "d" / "Validation_out", exp["fluid"], fixed)
    r = runner.invoke(app, [*base, "--gencase", str(ok)])
    assert r.exit_code == 0 and "warning" not in r.output and "freeboard" in r.output, r.output
    leak = _gencase_out(tmp_path / "d" / "Leak_out", int(exp["fluid"] * 1.05), fixed)
    r = runner.invoke(app, [*base, "--gencase", str(leak), "--json"])
    assert r.exit_code == 0
    assert r.stderr.count("warning:") == 1 and "leaked behind the panel" in r.stderr
    r = runner.invoke(app, [*base, "--gencase", str(tmp_path / "nothing")])
    assert r.exit_code == 2 and "does not exist" in r.output


def test_dualsphysics_model_reads_through_the_fluid_interface(histories, validation_panel):
    """Issue 17, item 2: the DualSPHysics import is a fluid model like the others."""
    from hyparshield.config import Water
    from hyparshield.fluid.models import fluid_model

    folder, _, _, _ = histories
    cf = fluid_model("dualsphysics", source=str(folder), window=7.5).cell_forces(validation_panel, Water(hw=7.4), 2)
    np.testing.assert_array_equal(cf.force, read_forces(folder, validation_panel, 2, window=7.5).force)
