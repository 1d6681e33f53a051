"""Moment–curvature analysis (hyparshield.structure.section) against textbook worked examples.

Source of the published values: Warner, R. F., Foster, S. J. & Kilpatrick,
A. E. (2007), *Reinforced Concrete Basics*, 1st ed., Pearson Australia —
Examples 3.1 (cracked elastic section), 3.8 (ultimate moment of a singly
reinforced beam) and 5.2 (column interaction: pure bending and the balanced
point). The printed values are those transcribed in concreteproperties' own
validation suite (tests/test_reinforced_concrete_basics.py of
robbievanleeuwen/concrete-properties). Tolerance: 5 % (the issue's bound);
the agreement reached is printed in the assertion messages.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hyparshield.structure.section import (
    BARS,
    ColumnSection,
    Concrete,
    MomentCurvature,
    Steel,
    StripSection,
    bar,
    moment_curvature,
    squash_load,
)

# Warner et al.: 500 MPa bars, elastic–perfectly plastic, Es = 200 GPa
WARNER_STEEL = Steel(fy=500e6, fu=500e6, Es=200e9, esh=500e6 / 200e9, eu=0.05, hardening="none")


def _rel(a: float, b: float) -> float:
    return abs(a - b) / abs(b)


def test_warner_example_3_1_cracked_elastic_section():
    """Warner et al. (2007) Example 3.1: 300 × 450 beam, 3 bars of 450 mm² at d = 390 mm, Ec = 30.1 GPa.

    At M = 100 kN·m (cracked, linear concrete): neutral axis depth 125 mm,
    top concrete stress 15.3 MPa, steel stress 213 MPa (tension).
    """
    conc = Concrete(fc=32e6, Ec=30.1e9, model="linear", tension="none", ultimate_strain=0.003)
    beam = StripSection(width=0.3, thickness=0.45, bar_diameter=0.024, bar_area=450e-6, spacing=0.1,
                        depth=0.39, concrete=conc, steel=WARNER_STEEL)
    r = moment_curvature(beam)
    k = np.interp(100e3, r.moment[: r.yield_index + 1], r.kappa[: r.yield_index + 1])
    top, bar_strain = np.interp(k, r.kappa, r.top_strain), np.interp(k, r.kappa, r.bar_strain)
    dn, fc, fs = top / k, 30.1e9 * top, 200e9 * bar_strain
    assert _rel(dn, 0.125) < 0.05, f"d_n = {dn * 1e3:.1f} mm vs 125 mm"
    assert _rel(fc, 15.3e6) < 0.05, f"σc = {fc / 1e6:.2f} MPa vs 15.3 MPa"
    assert _rel(-fs, 213e6) < 0.05, f"σs = {fs / 1e6:.1f} MPa vs −213 MPa"
    # first yield of the linear cracked section: M scales with the steel stress
    assert _rel(r.yield_moment, 100e3 * 500 / 213) < 0.05


def test_warner_example_3_8_ultimate_moment_singly_reinforced():
    """Warner et al. (2007) Example 3.8: 4 bars of 450 mm², f'c = 32 MPa: Mu = 302 kN·m (stress block).

    The peak of the nonlinear (Popovics) moment–curvature curve with crushing
    at 0.003 must land within 5 % of the stress-block value.
    """
    conc = Concrete(fc=32e6, ultimate_strain=0.003, tension="none")
    beam = StripSection(width=0.3, thickness=0.45, bar_diameter=0.024, bar_area=450e-6, spacing=0.075,
                        depth=0.39, concrete=conc, steel=WARNER_STEEL)
    assert beam.n_bars == 4 and math.isclose(beam.steel_area, 1800e-6)
    r = moment_curvature(beam)
    assert _rel(r.peak_moment, 302e3) < 0.05, f"peak {r.peak_moment / 1e3:.1f} kN·m vs 302"
    assert r.failure == "concrete crushing"
    assert r.yield_moment < r.peak_moment and r.yield_curvature < r.peak_curvature <= r.ultimate_curvature


@pytest.mark.parametrize("axial, published", [(0.0, 306e3), (2939e3, 826e3)])
def test_warner_example_5_2_column_under_axial_load(axial, published):
    """Warner et al. (2007) Example 5.2: 400 × 600 column, 1200 mm² top and bottom at 74 mm, f'c = 40 MPa.

    Pure bending Mu = 306 kN·m; balanced point N = 2939 kN, M = 826 kN·m.
    """
    col = ColumnSection(b=0.4, h=0.6, n_bars=4, bar_diameter=0.0276, bar_area=600e-6, tie_diameter=0.0,
                        cover=0.074 - 0.0138, concrete=Concrete(fc=40e6, ultimate_strain=0.003, tension="none"),
                        steel=WARNER_STEEL)
    r = moment_curvature(col, axial)
    assert _rel(r.peak_moment, published) < 0.05, f"peak {r.peak_moment / 1e3:.1f} kN·m vs {published / 1e3:.0f}"
    if axial > 0:
        # at the balanced point the tension bars yield just as the concrete crushes
        assert r.yield_index is not None and _rel(r.yield_curvature, r.ultimate_curvature) < 0.15


def test_proof_of_concept_sections_run_fast_and_make_sense():
    """METHOD §5 defaults: column 500 mm square with 8 #7 bars; 105 mm strip with #4 at 170 mm at mid-depth."""
    col = moment_curvature(ColumnSection(), 2.0e6)
    strip = moment_curvature(StripSection())
    for r in (col, strip):
        assert r.runtime_s < 15.0
        assert np.all(np.diff(r.kappa) > 0) and r.kappa[0] == 0.0
        assert r.yield_index is not None and 0 < r.yield_moment <= r.peak_moment
        assert r.ductility > 1.0
    # strip: cracked-elastic estimate of the yield moment As fy (d − kd/3) (n = Es/Ec, ρ per metre)
    s = StripSection()
    d, rho = s.bar_depth, s.steel_area / (s.width * s.bar_depth)
    n = s.steel.Es / s.concrete.modulus
    kd = d * (math.sqrt(2 * rho * n + (rho * n) ** 2) - rho * n)
    assert _rel(strip.yield_moment, s.steel_area * s.steel.fy * (d - kd / 3)) < 0.05
    # a compressive axial load raises the column's yield moment below the balanced point
    assert col.yield_moment > moment_curvature(ColumnSection(), 0.0).yield_moment


def test_materials_and_curves():
    c = Concrete()
    e, _ = c.curve()
    assert np.all(np.diff(e) >= 0)
    assert math.isclose(float(c.stress(c.peak_strain)), c.fc, rel_tol=1e-12)  # Popovics peak at ε'c
    assert math.isclose(c.modulus, (3320 * math.sqrt(40) + 6900) * 1e6)
    st = Steel()
    assert math.isclose(float(st.stress(st.eu)), st.fu) and math.isclose(float(st.stress(-st.esh)), -st.fy)
    assert math.isclose(float(st.stress(st.ey / 2)), st.fy / 2)
    assert bar("#7") == BARS["#7"] and ColumnSection().bar_positions().shape == (8, 2)
    from hyparshield.structure.section import bar_label

    d, a = bar("H12")  # metric bars by nominal diameter (issue 16: SI designations)
    assert d == 0.012 and math.isclose(a, math.pi * 0.012**2 / 4)
    assert bar_label("#4") == "Ø12.7 mm (#4)" and bar_label("H16") == "Ø16 mm (H16)"
    with pytest.raises(ValueError, match=r"bar 'H13' is unknown; allowed: H8, H10"):
        bar("H13")
    assert StripSection().n_bars == 6 and math.isclose(StripSection().steel_area, 129e-6 / 0.17)


def test_plot_marks_the_yield_point():
    import matplotlib.pyplot as plt

    r = MomentCurvature("demo", 0.0, np.array([0.0, 1e-3, 2e-3]), np.array([0.0, 10e3, 12e3]),
                        np.zeros(3), np.array([0.0, -0.003, -0.01]), 1, "bar fracture", 3, 0.0)
    ax = r.plot()
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any("first yield: 10.0 kN·m" in t for t in labels)
    assert r.to_dict()["yield_moment"] == 10e3 and "first yield" in str(r)
    plt.close(ax.figure)


@pytest.mark.parametrize("make, field", [
    (lambda: ColumnSection(bar_area=-1e-4), "column.bar_area"),
    (lambda: ColumnSection(bar_area=None), "column.bar_area"),
    (lambda: StripSection(bar_area=0.0), "strip.bar_area"),
    (lambda: ColumnSection(cover=0.3), "column.cover"),
    (lambda: ColumnSection(n_bars=6), "column.n_bars"),
    (lambda: StripSection(depth=0.2), "strip.depth"),
    (lambda: Concrete(fc=-5e6), "concrete.fc"),
    (lambda: Concrete(tension="maybe"), "concrete.tension"),
    (lambda: Steel(fu=400e6), "steel.fu"),
    (lambda: Steel(eu=0.005), "steel.eu"),
])
def test_bad_sections_name_the_field(make, field):
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        make()


def test_axial_load_beyond_squash_load_is_rejected_before_analysis():
    col = ColumnSection()
    n0, nt = squash_load(col)
    assert 0.8 * 40e6 * 0.25 < n0 < 40e6 * 0.25 + 552e6 * col.steel_area
    with pytest.raises(ValueError, match=r"axial_load = .* squash load"):
        moment_curvature(col, 1.01 * n0)
    with pytest.raises(ValueError, match="tension limit"):
        moment_curvature(col, 1.01 * nt)
