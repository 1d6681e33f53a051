"""Force polygon (graphic statics, paper Fig. 4): closure, concurrency, agreement with the closed form."""

from __future__ import annotations

import math

import numpy as np
import pytest
from typer.testing import CliRunner

from hyparshield.analytic import reactions
from hyparshield.checks.uplift.polygon import force_polygon, plot_force_polygon
from hyparshield.cli import app
from hyparshield.geometry import Panel


@pytest.fixture(scope="module")
def validation_fp():
    # METHOD §2.5: the paper's validation case, hw = 7.4 m
    panel = Panel(b1=4.0, b2=4.0, c=4.0, r=1.92, h=3.0, tpv=0.089, tpe=0.089)
    return panel, force_polygon(panel, 7.4)


def test_polygon_closes(validation_fp):
    _, fp = validation_fp
    F = np.linalg.norm(fp.resultant)
    assert np.linalg.norm(fp.closure()) <= 1e-9 * F


def test_three_lines_meet_in_one_point(validation_fp):
    panel, fp = validation_fp
    assert fp.meet is not None
    # the hinge distance of the geometry (P23/P24 points) is db of (P32)
    assert fp.vertex_hinge[0] - fp.base_hinge[0] == pytest.approx(panel.db, rel=1e-12)
    assert fp.vertex_hinge[1] == pytest.approx(panel.h)
    np.testing.assert_allclose(fp.meet, fp.meet_base, atol=1e-9)
    scale = np.linalg.norm(fp.resultant) * panel.length
    for which in ("resultant", "vertex", "base"):  # each force has no moment about the meeting point
        assert abs(fp.moment_about(fp.meet, which)) <= 1e-9 * scale
    assert fp.resultant_line(fp.meet[1]) == pytest.approx(fp.meet[0], abs=1e-9)


def test_reactions_agree_with_closed_form(validation_fp):
    panel, fp = validation_fp
    cf = reactions(panel, 7.4)  # printed self-weight forms, midpoint rule: agree to ~0.2 % (METHOD §2.2)
    load = np.linalg.norm(fp.resultant)
    assert fp.base_reaction[0] == pytest.approx(cf.base_x, abs=1e-3 * load)
    assert fp.base_reaction[1] == pytest.approx(cf.base_z, abs=5e-3 * load)
    assert fp.vertex_reaction[1] == pytest.approx(cf.vertex_z, abs=5e-3 * load)
    # water only: the x and z components of the closed form are exact for the ruled surface (METHOD §2.4)
    w = force_polygon(panel, 7.4, rho_s=0.0)
    cw = reactions(panel, 7.4, rho_s=0.0, M=400, N=400)
    assert w.base_reaction[1] == pytest.approx(cw.base_z, abs=1e-4 * np.linalg.norm(w.resultant))
    assert w.vertex_reaction[1] == pytest.approx(cw.vertex_z, rel=1e-4)


def test_uplift_verdict_and_graphical_criterion(validation_fp):
    panel, fp = validation_fp
    assert not fp.uplift_suppressed  # METHOD §2.5: Base-Z = -832 kN, a hold-down
    low = force_polygon(panel, 0.5 * panel.h_star)
    assert low.uplift_suppressed
    for f in (fp, low):  # suppressed exactly when the meeting point lies below the base hinge
        assert f.uplift_suppressed == (f.meet[1] <= f.base_hinge[1])


def test_bad_input_and_degenerate_cases():
    flat = Panel.from_theta(4.0, 4.0, 4.0, 1.0, math.radians(65.0))
    with pytest.raises(ValueError, match=r"water\.hw = -1"):
        force_polygon(flat, -1.0)
    with pytest.raises(ValueError, match="no load"):
        force_polygon(flat, 0.0)
    thick = Panel.from_theta(4.0, 4.0, 4.0, 1.0, math.radians(65.0), 0.1, 0.1)
    dry = force_polygon(thick, 0.0)  # self-weight only: parallel forces, no meeting point
    assert dry.meet is None and dry.uplift_suppressed
    assert np.linalg.norm(dry.closure()) <= 1e-9 * np.linalg.norm(dry.resultant)


def test_plot_and_cli(validation_fp, tmp_path):
    import matplotlib.pyplot as plt

    _, fp = validation_fp
    fig, ax = plt.subplots()
    assert plot_force_polygon(fp, ax=ax) is ax
    assert "held down" in ax.get_title()
    plt.close(fig)
    out = tmp_path / "fp.png"
    res = CliRunner().invoke(app, ["plot", "force-polygon", "examples/validation.toml", "--out", str(out)])
    assert res.exit_code == 0, res.output
    assert out.stat().st_size > 10_000 and "uplift" in res.stdout
    res = CliRunner().invoke(app, ["plot", "force-polygon", "examples/validation.toml", "--hw", "-2"])
    assert res.exit_code == 2 and "hw" in res.output
