"""Design queries on uplift (largest hw, smallest r/A) agree with the critical lines (METHOD §3)."""

from __future__ import annotations

import json
import math

import pytest
from typer.testing import CliRunner

from hyparshield.analytic import reactions
from hyparshield.checks.uplift.query import design_query, max_water_height, min_rise
from hyparshield.checks.uplift.study import UpliftStudy, run_study
from hyparshield.cli import app
from hyparshield.geometry import Panel

STUDY = UpliftStudy(b1_fraction=(0.5, 0.6, 0.7), theta_deg=(55.0, 65.0), hw_ratio=(0.75, 1.0))


@pytest.fixture(scope="module")
def lines():
    return run_study(STUDY)


def _points(lines):
    return [(ln, p) for ln in lines.lines for p in ln.points if p.r is not None]


def test_min_rise_agrees_with_lines(lines):
    pts = _points(lines)
    assert len(pts) >= 8
    for ln, p in pts:
        # any starting rise: the query keeps θ1*, b1, b2, c and varies r
        panel = Panel.from_theta(p.b1, p.b2, STUDY.c, 0.7, math.radians(ln.theta_deg))
        q = min_rise(panel, ln.hw_ratio * panel.h_star, rho_s=0.0)
        assert q.status == "root"
        assert q.r_over_area == pytest.approx(p.r_over_area, abs=1e-9)
        assert q.b1_b2 == pytest.approx(p.b1_b2)
        assert q.h == pytest.approx(p.b1 * math.sin(math.radians(ln.theta_deg))
                                    - p.r * math.cos(math.radians(ln.theta_deg)))


def test_max_water_height_agrees_with_lines(lines):
    for ln, p in _points(lines):
        on = Panel.from_theta(p.b1, p.b2, STUDY.c, p.r, math.radians(ln.theta_deg))
        w = max_water_height(on, rho_s=0.0)
        assert w.limited_by == "uplift" or ln.hw_ratio == pytest.approx(1.0)
        assert w.hw_ratio == pytest.approx(ln.hw_ratio, abs=1e-6)
        # a little more rise allows a little more water (lines move right as hw grows)
        more = Panel.from_theta(p.b1, p.b2, STUDY.c, p.r + 0.05, math.radians(ln.theta_deg))
        assert max_water_height(more, rho_s=0.0).hw > w.hw - 1e-9


def test_max_water_height_is_the_first_crossing(validation_panel):
    w = max_water_height(validation_panel, rho_s=2400.0)
    assert 0.0 < w.hw < validation_panel.h_star and w.limited_by == "uplift"
    below = reactions(validation_panel, 0.999 * w.hw).base_z
    above = reactions(validation_panel, 1.001 * w.hw).base_z
    assert below >= 0.0 > above
    # the paper's validation case (METHOD §2.5, hw = 7.4 m) has uplift, so its limit lies below 7.4 m
    assert w.hw < 7.4


def test_min_rise_edge_cases():
    steep = Panel.from_theta(4.0, 4.0, 4.0, 1.0, math.radians(75.0))
    q = min_rise(steep, 8.0 * math.sin(math.radians(75.0)), rho_s=0.0, r_max=1.5)
    assert q.r is None and q.status == "uplift up to r_max"
    low = Panel.from_theta(6.4, 1.6, 4.0, 0.5, math.radians(55.0))
    q = min_rise(low, 0.5 * low.h_star, rho_s=0.0)
    assert q.r == 0.0 and q.status == "no uplift at r = 0"
    with pytest.raises(ValueError, match="r_max"):
        min_rise(low, 1.0, r_max=-1.0)
    with pytest.raises(ValueError, match=r"water\.hw = -1"):
        min_rise(low, -1.0)
    with pytest.raises(ValueError, match="hw_max"):
        max_water_height(low, hw_max=0.0)


def test_design_query_and_cli(validation_panel):
    q = design_query(validation_panel, 7.4)
    d = q.to_dict()
    assert d["uplift"] is True and d["min_rise"]["r_over_A"] > validation_panel.r_over_area
    assert d["max_water_height"]["hw"] < 7.4
    assert "largest hw/h*" in q.table()
    res = CliRunner().invoke(app, ["uplift", "examples/validation.toml", "--query", "--json"])
    assert res.exit_code == 0, res.output
    cli = json.loads(res.stdout)
    assert cli["max_water_height"]["hw"] == pytest.approx(d["max_water_height"]["hw"])
    assert cli["min_rise"]["r_over_A"] == pytest.approx(d["min_rise"]["r_over_A"])
    res = CliRunner().invoke(app, ["uplift", "examples/validation.toml", "--query"])
    assert res.exit_code == 0 and "smallest r/A" in res.stdout
