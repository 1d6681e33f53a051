"""Goda's (2000) wave pressures with Takahashi's impulsive coefficient (hyparshield.fluid.goda).

Source of the reference numbers. Cases A and B below are an independent
hand calculation, done step by step from the formulas of Goda (2000, §4.2.2)
and Takahashi et al. (1994) as tabulated in CEM Table VI-5-53 — stated as
such, and rounded to four significant figures. ρ = 1030 kg/m³, g = 9.81 m/s².
(They use the default convention, L at h.) A printed worked example, USACE
Coastal Engineering Manual EM 1110-2-1100, Part VI, Chapter 7, Example Problem
VI-7-16, is checked against its printed numbers in the tests at the end of
this file (with the manual's convention, L at hb).

Case A — plain wall on a flat bed (the paper's comparison: 3 m water, 2 m
waves, 0.1 Hz): H = 2 m, T = 10 s, h = d = h' = hb = 3 m, β = 0, crest high.
  1. ω²h/g = (2π/10)²·3/9.81 = 0.12073; solve kh·tanh(kh) = 0.12073 → kh = 0.35461,
     L = 2π·3/0.35461 = 53.156 m.
  2. α1 = 0.6 + ½(2kh / sinh 2kh)² = 0.6 + ½(0.70922/0.76963)² = 1.0240.
  3. α2 = min{(hb − d)/(3hb)(H/d)², 2d/H} = min{0, 3} = 0.
  4. α3 = 1 − (h'/h)(1 − 1/cosh kh) = 1/cosh(0.35461) = 0.94026.
  5. δ11 = 0.93(0 − 0.12) + 0.36(0.4 − 1) = −0.3276, δ22 = −0.36(−0.12) + 0.93(−0.6) = −0.5148;
     δ1 = 20δ11 = −6.552, δ2 = 4.9δ22 = −2.5225; αI = (H/d)·cos δ2/cosh δ1 = −0.00155 → α* = 0.
  6. η* = 0.75·2·2 = 3.000 m; p1 = α1 ρ g H = 1.0240·1030·9.81·2 = 20.69 kPa;
     p3 = α3 p1 = 19.46 kPa (= p2 here); pu = α1 α3 ρ g H = 19.46 kPa.
  7. P = ½(p1 + p3)h' + ½ p1 η* = 60.23 + 31.04 = 91.26 kN/m;
     M = (2p1 + p3)h'²/6 + ½ p1 h' η* + p1 η*²/6 = 91.26 + 93.12 + 31.04 = 215.4 kN·m/m.

Case B — caisson on a mound, oblique waves, low crest (impulsive governs):
H = 6 m, T = 12 s, h = 10 m, hb = 11 m, d = 6 m, h' = 7 m, hc = 4 m, BM = 10 m, β = 15°.
  1. ω²h/g = 0.27976 → kh = 0.55457, L = 113.30 m.
  2. α1 = 0.6 + ½(1.10913/1.34902)² = 0.93703.
  3. α2 = min{(11 − 6)/33·(6/6)², 2} = 0.15152.
  4. α3 = 1 − 0.7(1 − 1/cosh 0.55457) = 0.90462.
  5. δ11 = 0.93(10/113.30 − 0.12) + 0.36(0.4 − 0.6) = −0.10152 → δ1 = −2.0303;
     δ22 = −0.36(−0.031738) + 0.93(−0.2) = −0.17457 → δ2 = −0.85541;
     αI = 1·cos(−0.85541)/cosh(−2.0303) = 0.16931 > α2 → α* = 0.16931 (impulsive).
  6. η* = 0.75(1 + cos 15°)·6 = 8.8467 m; p1 = ½(1 + cos 15°)(α1 + α* cos²15°)ρgH = 65.25 kPa;
     p2 = p1/cosh kh = 56.36 kPa; p3 = α3 p1 = 59.03 kPa; p4 = p1(1 − 4/8.8467) = 35.75 kPa;
     pu = ½(1 + cos 15°) α1 α3 ρ g H = 50.51 kPa.
  7. hc* = 4 m; P = ½(p1 + p3)·7 + ½(p1 + p4)·4 = 637.0 kN/m; M = 3,327 kN·m/m.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from hyparshield.fluid.exact import exact_cell_forces
from hyparshield.fluid.goda import (
    WAVELENGTH_DEPTHS,
    GodaResult,
    goda,
    goda_cell_forces,
    goda_for_panel,
    goda_reactions,
    wave_number,
    wavelength,
)
from hyparshield.geometry import Panel

RHO = 1030.0


def _close(value: float, ref: float, rel: float = 5e-4) -> bool:
    return abs(value - ref) <= rel * abs(ref)


def test_case_a_plain_wall_hand_calculation():
    """Case A of the module docstring (the paper's 3 m water, 2 m waves, T = 10 s)."""
    r = goda(2.0, 10.0, 3.0, rho=RHO)
    for name, ref in [("L", 53.16), ("alpha1", 1.024), ("alpha3", 0.9403), ("eta_star", 3.000),
                      ("p1", 20.69e3), ("p2", 19.46e3), ("p3", 19.46e3), ("pu", 19.46e3),
                      ("force", 91.26e3), ("moment", 215.4e3)]:
        assert _close(getattr(r, name), ref), f"{name} = {getattr(r, name):.6g}, hand calculation {ref}"
    assert r.alpha2 == 0.0 and r.alpha_star == 0.0 and not r.impulsive and r.p4 == 0.0
    assert _close(r.alpha_i, -0.00155, rel=5e-3)


def test_case_b_mound_oblique_low_crest_impulsive_hand_calculation():
    """Case B of the module docstring: Takahashi's αI governs, the crest truncates the profile."""
    r = goda(6.0, 12.0, 10.0, d=6.0, h_prime=7.0, hc=4.0, hb=11.0, berm=10.0, beta_deg=15.0, rho=RHO)
    for name, ref in [("L", 113.3), ("alpha1", 0.9370), ("alpha2", 0.1515), ("alpha3", 0.9046),
                      ("alpha_i", 0.1693), ("alpha_star", 0.1693), ("eta_star", 8.847), ("p1", 65.25e3),
                      ("p2", 56.36e3), ("p3", 59.03e3), ("p4", 35.75e3), ("pu", 50.51e3),
                      ("force", 637.0e3), ("moment", 3327e3)]:
        assert _close(getattr(r, name), ref), f"{name} = {getattr(r, name):.6g}, hand calculation {ref}"
    assert r.impulsive and r.hc_star == 4.0
    u, mu = r.uplift(20.0)
    assert math.isclose(u, 0.5 * r.pu * 20.0) and math.isclose(mu, 2 / 3 * u * 20.0)


def test_dispersion_relation_and_its_limits():
    for T, h in [(10.0, 3.0), (8.0, 20.0), (5.0, 200.0)]:
        k = wave_number(T, h)
        assert math.isclose((2 * math.pi / T) ** 2, 9.81 * k * math.tanh(k * h), rel_tol=1e-12)
    L0 = 9.81 * 6.0**2 / (2 * math.pi)
    assert math.isclose(wavelength(6.0, 500.0), L0, rel_tol=1e-9)  # deep water
    assert math.isclose(wavelength(60.0, 1.0), 60.0 * math.sqrt(9.81), rel_tol=2e-3)  # shallow water
    assert math.isclose(goda(1.0, 5.0, 200.0).alpha1, 0.6, rel_tol=1e-9)  # deep: α1 → 0.6
    assert math.isclose(goda(1.0, 60.0, 1.0, hc=5.0).alpha1, 1.1, rel_tol=2e-3)  # shallow: α1 → 1.1


def test_profile_integrates_to_the_force_and_moment():
    r = goda(6.0, 12.0, 10.0, d=6.0, h_prime=7.0, hc=4.0, hb=11.0, berm=10.0, beta_deg=15.0)
    z = np.linspace(-r.h_prime, r.hc_star, 200_001)
    p = r.pressure(z)
    assert math.isclose(np.trapezoid(p, z), r.force, rel_tol=1e-6)
    assert math.isclose(np.trapezoid(p * (z + r.h_prime), z), r.moment, rel_tol=1e-6)
    assert r.pressure(r.hc_star + 0.1) == 0.0 and r.pressure(-r.h_prime - 0.1) == 0.0


def test_cell_forces_on_a_plane_panel_equal_goda_force_times_width():
    """r = 0, no thickness: the shield is a plane at θ1*, so Fx = 2c·P and Fz = −Fx / tan θ1* exactly."""
    p = Panel(4.0, 4.0, 4.0, 0.0, 3.0, 0.0, 0.0)
    cf = goda_cell_forces(p, 3.0, 2.0, 10.0, 3)
    P = goda_for_panel(p, 3.0, 2.0, 10.0).force
    fx, fy, fz = cf.total()
    assert math.isclose(fx, 2 * p.c * P, rel_tol=1e-10)
    assert math.isclose(fz, -fx / math.tan(p.theta_star), rel_tol=1e-10) and abs(fy) < 1e-6 * fx
    assert cf.model == "goda" and cf.settings["goda"]["H"] == 2.0


def test_cell_forces_on_the_hypar_are_mesh_independent_and_add_hydrostatics(poc_panel):
    hw = 0.75 * poc_panel.h_star
    totals = [goda_cell_forces(poc_panel, hw, 2.0, 10.0, n).total() for n in (1, 4)]
    assert np.allclose(totals[0], totals[1], rtol=1e-6)
    both = goda_cell_forces(poc_panel, hw, 2.0, 10.0, 4, include_hydrostatic=True)
    hydro = exact_cell_forces(poc_panel, hw, 4)
    assert np.allclose(both.force - hydro.force, goda_cell_forces(poc_panel, hw, 2.0, 10.0, 4).force)
    r = goda_reactions(poc_panel, hw, 2.0, 10.0)
    assert math.isclose(-r.base_x, both.total()[0], rel_tol=1e-9) and r.method == "goda"
    # the base and vertex carry the vertical load of water, waves and self-weight
    fz = both.total()[2] - poc_panel.weight(2400.0, 9.81)
    assert math.isclose(r.base_z + r.vertex_z, -fz, rel_tol=1e-6)


@pytest.mark.parametrize("kwargs, field", [
    ({"H": -1.0}, "waves.H"), ({"T": 0.0}, "waves.T"), ({"h": 0.0}, "waves.h"),
    ({"d": 5.0}, "waves.d"), ({"h_prime": 2.0, "d": 2.5}, "waves.h_prime"), ({"hb": 2.0}, "waves.hb"),
    ({"beta_deg": 95.0}, "waves.beta_deg"), ({"hc": -1.0}, "waves.hc"),
])
def test_bad_input_names_the_field(kwargs, field):
    args = {"H": 2.0, "T": 10.0, "h": 3.0, **kwargs}
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        goda(**args)


def test_plot_returns_axes():
    import matplotlib.pyplot as plt

    ax = goda(2.0, 10.0, 3.0).plot()
    assert "Goda" in ax.get_title() and len(ax.lines) >= 2
    plt.close(ax.figure)


@pytest.mark.parametrize(("T", "h", "L_table"), [
    (2.0, 0.2, 2.71), (2.0, 1.0, 5.21), (2.0, 2.0, 6.05), (2.0, 11.0, 6.24), (5.0, 6.0, 32.17),
])
def test_wavelength_against_goda_2000_table(T: float, h: float, L_table: float) -> None:
    """Goda (2000), Random Seas and Design of Maritime Structures, wavelength table (g = 9.8 m/s²), to the
    table's printed precision (0.01 m); values as reproduced in the Deltares coastal-structures-toolbox tests."""
    from hyparshield.fluid.goda import wavelength

    assert wavelength(T, h, 9.8) == pytest.approx(L_table, abs=0.005)


def test_goda_2000_p140_inputs_against_an_independent_implementation() -> None:
    """Cross-implementation check. Inputs: the caisson example of Goda (2000), Random Seas and Design of
    Maritime Structures, 2nd ed., p. 140 (Hmax = 8.05 m, T = 11.4 s, h = 10.1 m, d = 5.6 m, h' = 7.1 m,
    hc = 3.4 m, berm 8 m, β = 15°, seabed 1/100 so hb = h + 5 H1/3/100 = 10.39 m, ρ = 1030 kg/m³).
    Expected values: the results of the independent open-source implementation Sander-w/breakwater
    (test/test_goda.py) for those inputs, not the book's printed numbers, which we could not read; the
    book's own figures remain to be added (see the issue note). Takahashi's αI governs here (0.3223 > α2)."""
    from hyparshield.fluid.goda import goda

    r = goda(8.05, 11.4, 10.1, d=5.6, h_prime=7.1, hc=3.4, hb=10.1 + 5 * 5.796 / 100, berm=8.0, beta_deg=15.0,
             rho=1030.0, g=9.81)
    assert r.alpha_star == pytest.approx(0.3223, abs=5e-5)
    assert r.alpha_i > r.alpha2
    for name, ref in (("p1", 97644.84), ("p3", 87211.93), ("p4", 69674.10), ("pu", 65739.31)):
        assert getattr(r, name) == pytest.approx(ref, abs=0.01), name


# ---------------------------------------------------------------- CEM Example Problem VI-7-16 (US units)
#
# USACE Coastal Engineering Manual EM 1110-2-1100, Part VI, Chapter 7, Example Problem VI-7-16
# (caisson jetty, Barnegat Inlet NJ), Sheets 2-8 (Items 2-4), read in the Markdown transcription
# Coastal-Hazards-System/CHESS-Technical-Guidance, docs/CEM/out/markdown/part-06/ch-07.md.
# The page works in US units; the library works in SI, so the inputs are converted here and the
# outputs converted back here, with exact factors.

FT = 0.3048  # m per ft (exact)
LBF = 4.4482216152605  # N per lbf (exact: 0.45359237 kg × 9.80665 m/s²)
G_STD = 9.80665  # m/s² (= 32.174 ft/s²); the page gives no g, only ρw g
PSF = LBF / FT**2  # Pa per lb/ft²
PLF = LBF / FT  # N/m per lb/ft
PLFT = LBF  # N·m/m per lb·ft/ft
RHO_W = 64.0 * LBF / FT**3 / G_STD  # kg/m³, so that ρw g is exactly the page's 64 lb/ft³
W0H = 64.0 * 24.8  # ρw g H_design of the page, lb/ft²
U_FH, U_MH, U_FU, U_MU = 0.90, 0.81, 0.77, 0.72  # mean bias factors, CEM Table VI-5-55, as the page uses them


def _cem_vi_7_16(wavelength_depth: str = "hb") -> GodaResult:
    """The page's inputs (Item 2, 3.1, 3.2), converted to SI: H_design = 1.8·13.8 = 24.8 ft, T_p = 14 s,
    h_s = 32.1 ft, h' = 28.1 ft, d = 25.1 ft, h_c = 0.9 ft, h_b = 32.8 ft, B_M = 6 ft, β = 0, λ = 1."""
    return goda(24.8 * FT, 14.0, 32.1 * FT, d=25.1 * FT, h_prime=28.1 * FT, hc=0.9 * FT, hb=32.8 * FT,
                berm=6.0 * FT, beta_deg=0.0, lambdas=(1.0, 1.0, 1.0), rho=RHO_W, g=G_STD,
                wavelength_depth=wavelength_depth)


# Tolerances of the coefficients and pressures (US units), from how the page got each printed number.
# "½u" is half a unit of the last printed digit (the printing). Where the page computed a value from its
# own rounded intermediates, their rounding is added, carried through that value's formula.
TOL_L = 0.1  # ft: one unit, see test_cem_example_vi_7_16_coefficients_and_pressures
TOL_ALPHA1 = 0.5e-3  # ½u; the page computes α1 from the inputs and L, α1 is insensitive to L's last digit
TOL_ALPHA2 = 0.5e-4  # ½u; α2 does not depend on L
TOL_ALPHA3 = 0.5e-4 + TOL_L * 3.6e-4  # ½u + the page's α3 uses its printed L (∂α3/∂L = 3.6e-4 per ft): 0.86e-4
TOL_ETA = 0.05  # ft, ½u (η* = 0.75·2·24.8 = 37.2 exactly)
TOL_P1 = 0.5 + W0H * (TOL_ALPHA1 + TOL_ALPHA2)  # ½u + p1 = (0.980 + 0.0764)·64·24.8 from rounded α: 1.37 lb/ft²
TOL_P4 = 0.5 + (1.0 - 0.9 / 37.2) * 0.5  # ½u + the page's p2 = (1 − 0.9/37.2)·1,677 from rounded p1: 0.99 lb/ft²
TOL_P3 = 0.5 + 1677.0 * TOL_ALPHA3 + 0.9151 * 0.5  # ½u + p3 = 0.9151·1,677 from rounded α3 and p1: 1.10 lb/ft²
TOL_PU = 0.5 + W0H * (0.9151 * TOL_ALPHA1 + 0.980 * TOL_ALPHA3)  # ½u + pu = 0.980·0.9151·64·24.8: 1.36 lb/ft²


def test_cem_example_vi_7_16_coefficients_and_pressures() -> None:
    """USACE Coastal Engineering Manual EM 1110-2-1100, Part VI, Chapter 7, Example Problem VI-7-16 (Barnegat
    Inlet caisson jetty), Items 3.2 and 3.3: L, α1, α2, α3, α*, η*, p1, p2 (our p4), p3 and pu, with the
    manual's convention (L at h_b, Table VI-5-53), to the printed precision (tolerances above)."""
    r = _cem_vi_7_16("hb")
    assert r.wavelength_depth == "hb" and r.to_dict()["wavelength_depth"] == "hb"
    # L: printed 439.1 ft "for T_p = 14 s and h_b = 32.8 ft". The exact dispersion relation gives 439.19 ft
    # with g = 32.174 ft/s² (439.38 ft with 32.2 ft/s²), which rounds to 439.2: the page's 439.1 is it
    # truncated to 0.1 ft (or solved with a slightly smaller g or an approximate relation; the page does not
    # say). So one unit of the last digit (0.1 ft = 0.02 %), not half. The page then used 439.1 in α3 (it
    # prints 0.9151; 439.19 gives 0.91516), which TOL_ALPHA3 allows for.
    assert abs(r.L / FT - 439.1) <= TOL_L, f"L = {r.L / FT:.3f} ft"
    assert r.alpha1 == pytest.approx(0.980, abs=TOL_ALPHA1)
    assert r.alpha2 == pytest.approx(0.0764, abs=TOL_ALPHA2)
    assert r.alpha3 == pytest.approx(0.9151, abs=TOL_ALPHA3)
    # α* = α2: the page takes it without computing αI; Takahashi's αI (≈ 3e-4 here) is far below α2.
    assert r.alpha_star == r.alpha2 and not r.impulsive
    assert r.eta_star / FT == pytest.approx(37.2, abs=TOL_ETA)
    assert r.p1 / PSF == pytest.approx(1677.0, abs=TOL_P1)
    assert r.p4 / PSF == pytest.approx(1636.0, abs=TOL_P4)  # the manual's p2, at the crest h_c
    assert r.p4 / r.p1 == pytest.approx(1.0 - 0.9 / 37.2, rel=1e-12)  # its formula, exactly
    assert r.p3 / PSF == pytest.approx(1535.0, abs=TOL_P3)
    assert r.pu / PSF == pytest.approx(1423.0, abs=TOL_PU)
    # The convention matters at the printed precision: with L at h (434.8 ft) α1 = 0.9782, not 0.980.
    assert abs(_cem_vi_7_16("h").alpha1 - 0.980) > TOL_ALPHA1


def test_cem_example_vi_7_16_forces_and_moments() -> None:
    """USACE Coastal Engineering Manual EM 1110-2-1100, Part VI, Chapter 7, Example Problem VI-7-16, Item 4:
    F_H = 41,958 lb/ft (U_FH = 0.90) and M_H = 555,630 lb·ft/ft (U_MH = 0.81), and the uplift F_U = 21,914 lb/ft
    (U_FU = 0.77) and M_U = 546,430 lb·ft/ft (U_MU = 0.72) for B = 40 ft, the bias factors applied here.

    The page's M_H is "about [the] heel of the caisson": the horizontal force's moment about the bottom of
    the caisson, which is the depth h' below still water. GodaResult.moment is about the base of the wall at
    that same depth h', so the two are the same quantity and compared directly (no change of point). The
    uplift moment (1/3) p_u B² is about the heel too, as GodaResult.uplift's second value.
    """
    r = _cem_vi_7_16("hb")
    assert r.hc_star == r.hc  # η* > h_c, so our hc* = min(η*, h_c) is the page's h_c
    # (1) Our force and moment formulas on the page's own printed pressures: the page rounded p1, p2, p3 to
    # 1 lb/ft² and then computed 41,957.5 → 41,958 lb/ft and 555,628.9 → 555,630 lb·ft/ft. Forces are printed
    # to 1 lb/ft (½u = 0.5); moments to 10 lb·ft/ft (½u = 5: it also prints M_U = 0.72·1,423·40²/3 = 546,432
    # as 546,430).
    page = dataclasses.replace(r, p1=1677.0 * PSF, p4=1636.0 * PSF, p3=1535.0 * PSF, pu=1423.0 * PSF)
    assert U_FH * page.force / PLF == pytest.approx(41958.0, abs=0.5)
    assert U_MH * page.moment / PLFT == pytest.approx(555630.0, abs=5.0)
    fu, mu = page.uplift(40.0 * FT)
    assert U_FU * fu / PLF == pytest.approx(21914.0, abs=0.5)
    assert U_MU * mu / PLFT == pytest.approx(546430.0, abs=5.0)
    # (2) End to end, from our unrounded pressures. F_H and M_H are linear in p1, p4, p3, so ours can differ
    # from the page's by at most Σ |∂F/∂p_i|·TOL_p_i (each pressure is within TOL_p_i of its printed value,
    # tested above) plus the printing. That budget is 33 lb/ft and 440 lb·ft/ft; ours are 0.2 and 27 off.
    def unit(name: str) -> GodaResult:
        return dataclasses.replace(r, **{k: (PSF if k == name else 0.0) for k in ("p1", "p4", "p3")})

    tols = {"p1": TOL_P1, "p4": TOL_P4, "p3": TOL_P3}
    f_budget = 0.5 + sum(U_FH * unit(k).force / PLF * t for k, t in tols.items())
    m_budget = 5.0 + sum(U_MH * unit(k).moment / PLFT * t for k, t in tols.items())
    assert f_budget < 35.0 and m_budget < 450.0  # the budgets quoted above (0.08 % of each)
    assert U_FH * r.force / PLF == pytest.approx(41958.0, abs=f_budget)
    assert U_MH * r.moment / PLFT == pytest.approx(555630.0, abs=m_budget)


def test_default_wavelength_depth_is_goda_h_and_unchanged() -> None:
    """Default "h" (Goda 2000): the same numbers as before the option existed, L at h, not at hb."""
    r = _cem_vi_7_16("h")
    assert r == goda(24.8 * FT, 14.0, 32.1 * FT, d=25.1 * FT, h_prime=28.1 * FT, hc=0.9 * FT, hb=32.8 * FT,
                     berm=6.0 * FT, rho=RHO_W, g=G_STD)  # the default is "h"
    assert r.wavelength_depth == "h" and r.to_dict()["wavelength_depth"] == "h"
    # values of the code before wavelength_depth was added (same inputs, SI)
    for name, before in [("L", 132.52919779561864), ("alpha1", 0.9782389438533294), ("alpha3", 0.91358614246724),
                         ("alpha_i", 0.00030967833629904463), ("p1", 80147.30451136452), ("p2", 72235.58237993672),
                         ("p3", 73221.46675768473), ("p4", 78208.25682157345), ("pu", 67917.64165469975),
                         ("force", 678512.6096258531), ("moment", 3044009.6290473943)]:
        assert getattr(r, name) == pytest.approx(before, rel=1e-12), name
    assert math.isclose(r.L, wavelength(14.0, 32.1 * FT, G_STD), rel_tol=1e-15)
    assert math.isclose(_cem_vi_7_16("hb").L, wavelength(14.0, 32.8 * FT, G_STD), rel_tol=1e-15)
    # where hb = h (a flat bed, the default) the two conventions agree exactly
    a, b = goda(2.0, 10.0, 3.0, rho=RHO), goda(2.0, 10.0, 3.0, rho=RHO, wavelength_depth="hb")
    assert dataclasses.replace(b, wavelength_depth="h") == a


def test_wavelength_depth_passes_through_the_panel_functions() -> None:
    p = Panel(4.0, 4.0, 4.0, 0.0, 3.0, 0.0, 0.0)
    r = goda_for_panel(p, 3.0, 2.0, 10.0, hb=3.5, wavelength_depth="hb")
    assert r.wavelength_depth == "hb" and math.isclose(r.L, wavelength(10.0, 3.5), rel_tol=1e-15)
    assert goda_for_panel(p, 3.0, 2.0, 10.0).wavelength_depth == "h"
    cf = goda_cell_forces(p, 3.0, 2.0, 10.0, 2, hb=3.5, wavelength_depth="hb")
    assert cf.settings["goda"]["wavelength_depth"] == "hb"


@pytest.mark.parametrize("bad", ["H", "hs", "hb ", "", "L", None, 1.0])
def test_bad_wavelength_depth_names_the_field_the_value_and_the_allowed_values(bad: object) -> None:
    assert WAVELENGTH_DEPTHS == ("h", "hb")
    with pytest.raises(ValueError, match=r"waves\.wavelength_depth = (.+): allowed values are h, hb") as e:
        goda(2.0, 10.0, 3.0, wavelength_depth=bad)  # type: ignore[arg-type]
    assert repr(bad) in str(e.value)


@pytest.mark.parametrize("waves", ["2,0.2", "5,1"])
def test_a_wave_steeper_than_breaking_is_one_line_exit_2(waves, tmp_path):
    """Issue 16 defect 4: `design --waves 2,0.2` overflowed sinh (a traceback, exit 1). A 2 m wave of 0.2 s is
    0.06 m long; Miche's limit H/L ≤ 0.142 tanh(kh) refuses it, naming the steepness, before any FEM."""
    from pathlib import Path

    from typer.testing import CliRunner

    from hyparshield.cli import app

    case = Path(__file__).resolve().parents[1] / "examples" / "proof_of_concept.toml"
    res = CliRunner().invoke(app, ["design", str(case), "--waves", waves, "--out", str(tmp_path / "o"), "--quiet"])
    assert res.exit_code == 2, res.output
    assert "steepness H/L" in res.output and "Traceback" not in res.output
    assert not (tmp_path / "o").exists()


def test_deep_short_waves_do_not_overflow():
    """A tiny, short wave in deep water (2kh beyond the float range of sinh) gives the deep-water limits."""
    r = goda(H=0.001, T=0.2, h=5.57, rho=1000.0)
    assert r.alpha1 == pytest.approx(0.6) and r.alpha3 == pytest.approx(0.0) and r.p2 < 1e-200 * r.p1
