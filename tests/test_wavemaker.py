"""Linear wavemaker theory and the standing wave on a vertical wall (issue 18).

The piston transfer function is checked against its classical limits (Dean & Dalrymple 1991, §6.3: H/S → kh
in shallow water, → 2 in deep water); the standing wave's force against a numerical integration of its own
pressure profile; Sainflou's crest force against the linear force for a low wave in shallow water, where the
two theories must agree to first order.
"""

from __future__ import annotations

import math

import pytest
from scipy.integrate import quad

from hyparshield.errors import InputError
from hyparshield.fluid.goda import wave_number
from hyparshield.fluid.wavemaker import PistonMotion, RegularWave, piston_height_to_stroke


def test_piston_transfer_function_limits():
    for kh in (1e-3, 1e-2):
        assert piston_height_to_stroke(kh) == pytest.approx(kh, rel=1e-3)  # shallow water: H/S = kh
    assert piston_height_to_stroke(8.0) == pytest.approx(2.0, rel=1e-5)  # deep water: H/S = 2
    assert piston_height_to_stroke(50.0) == pytest.approx(2.0, rel=1e-12)  # no overflow
    vals = [piston_height_to_stroke(kh) for kh in (0.1, 0.5, 1.0, 2.0, 4.0)]
    assert vals == sorted(vals)  # grows with kh


def test_wave_properties_follow_the_dispersion_relation():
    w = RegularWave(H=0.1, T=1.5, h=0.5)
    k = wave_number(1.5, 0.5)
    assert w.k == k and w.wavelength == pytest.approx(2 * math.pi / k)
    assert w.omega**2 == pytest.approx(9.81 * k * math.tanh(k * 0.5), rel=1e-12)
    assert w.stroke == pytest.approx(0.1 / piston_height_to_stroke(k * 0.5))
    assert 0.5 * w.celerity < w.group_velocity < w.celerity  # intermediate depth


def test_standing_wave_force_is_the_integral_of_its_pressure():
    w = RegularWave(H=2.0, T=10.0, h=5.6)
    rho, g, k, h = 1000.0, 9.81, w.k, w.h
    num, _ = quad(lambda z: rho * g * w.H * math.cosh(k * (h + z)) / math.cosh(k * h), -h, 0.0)
    assert w.wall_force_amplitude(rho) == pytest.approx(num, rel=1e-10)
    hi, lo = w.wall_force_linear(rho)
    assert hi - lo == pytest.approx(2 * num) and 0.5 * (hi + lo) == pytest.approx(0.5 * rho * g * h * h)


def test_sainflou_agrees_with_linear_theory_for_a_low_shallow_wave():
    w = RegularWave(H=0.01, T=20.0, h=2.0)  # kh ≈ 0.07, H/h = 0.005
    s = w.sainflou()
    hi, _ = w.wall_force_linear()
    hyd = 0.5 * 1000.0 * 9.81 * 4.0
    assert (s["force_crest"] - hyd) == pytest.approx(hi - hyd, rel=0.02)
    # a higher wave: Sainflou's crest force exceeds the linear one (the mean level rises by δ0)
    big = RegularWave(H=2.0, T=10.0, h=5.6).sainflou()
    assert big["delta0"] > 0 and big["force_crest"] > RegularWave(H=2.0, T=10.0, h=5.6).wall_force_linear()[0]


def test_paddle_motion_ramps_up_smoothly():
    w = RegularWave(H=0.1, T=1.5, h=0.5)
    m = PistonMotion(w, ramp=3.0)
    assert m.displacement(0.0) == 0.0 and m.velocity(0.0) == 0.0
    for t in (0.3, 1.7, 2.9, 3.4, 7.1):
        dt = 1e-6
        assert m.velocity(t) == pytest.approx((m.displacement(t + dt) - m.displacement(t - dt)) / (2 * dt),
                                              rel=1e-5, abs=1e-9)
    t = 3.0 + w.T / 4  # after the ramp: the full half stroke at a crest of the sine
    assert m.displacement(t) == pytest.approx(0.5 * w.stroke, rel=1e-9)


@pytest.mark.parametrize(("kw", "match"), [
    ({"H": 0.4, "T": 3.0, "h": 0.5}, "H/h = 0.8 exceeds 0.78"),
    ({"H": 0.3, "T": 0.5, "h": 2.0}, "steepness"),
    ({"H": 0.1, "T": 0.0, "h": 0.5}, "waves T"),
    ({"H": 0.1, "T": -1.0, "h": 0.5}, "waves T"),
    ({"H": -0.1, "T": 1.0, "h": 0.5}, "waves H"),
    ({"H": 0.1, "T": 1.0, "h": 0.0}, "waves depth"),
])
def test_waves_that_cannot_be_made_are_refused(kw, match):
    with pytest.raises(InputError, match=match):
        RegularWave(**kw)
