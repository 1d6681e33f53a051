"""Regular waves from a piston wavemaker, and their load on a vertical wall, by linear theory (issue 18).

Sources of each formula:

- Dispersion relation ω² = g k tanh(k h) (Airy): :func:`hyparshield.fluid.goda.wave_number`.
- Piston transfer function, wave height over stroke (Biésel & Suquet 1951; Dean & Dalrymple 1991, *Water
  Wave Mechanics for Engineers and Scientists*, §6.3, eq. 6.22):
  H/S = 2 (cosh 2kh − 1) / (sinh 2kh + 2kh), which tends to kh in shallow water and to 2 in deep water.
- Paddle motion: X(t) = ½ S r(t) sin(ω t) with the smooth ramp r(t) = ½ (1 − cos(π t / t_ramp)) for
  t < t_ramp, then 1, so that the paddle starts at rest with no jump in acceleration (DualSPHysics ramps
  its regular-wave paddles up in the same way over a given time).
- Breaking: a wave higher than 0.78 h breaks by the depth criterion (McCowan 1894, the solitary wave's
  limit, the usual design bound), and a regular wave steeper than H/L = 0.142 tanh(k h) breaks by its
  steepness (Miche 1944); neither is a wave linear theory can generate.
- A vertical wall that reflects fully turns the incident wave of height H into a standing wave of height
  2H. Its linear dynamic pressure is p(z, t) = ρ g H cosh(k (h + z)) / cosh(k h) cos(ω t) (z up from the
  still-water level, −h ≤ z ≤ 0), and its horizontal force per metre of wall, to the still-water level,
  F(t) = ρ g h²/2 + ρ g H tanh(k h)/k cos(ω t) (Dean & Dalrymple 1991, §4.10).
- Sainflou's (1928) standing-wave pressures (as given by the Shore Protection Manual, 1984, §7-3.1,
  Fig. 7-90): the mean level rises δ0 = (π H²/L) coth(k h); under the crest the pressure grows linearly
  from 0 at H + δ0 above the still-water level to p1 = (ρ g h + p2)(H + δ0)/(h + H + δ0) at that level and
  on to ρ g h + p2 at the bed, with p2 = ρ g H / cosh(k h).

All quantities SI (m, s, kg, N, Pa).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hyparshield._validate import check_range
from hyparshield.errors import InputError
from hyparshield.fluid.goda import wave_number

#: the depth criterion of breaking, H/h (McCowan 1894)
BREAKING_DEPTH_RATIO = 0.78
#: Miche's (1944) limit steepness of a regular wave in deep water; in depth h the limit is this × tanh(kh)
MICHE_STEEPNESS = 0.142


def _sinh_ratio(x: float) -> float:
    """2 (cosh 2x − 1) / (sinh 2x + 2x) for x > 0, without overflow at large x (→ 2)."""
    if x > 20.0:
        return 2.0 * (1.0 - 2.0 * math.exp(-2.0 * x)) / (1.0 + 4.0 * x * math.exp(-2.0 * x))
    return 2.0 * (math.cosh(2.0 * x) - 1.0) / (math.sinh(2.0 * x) + 2.0 * x)


def piston_height_to_stroke(kh: float) -> float:
    """H/S of a piston wavemaker at relative depth kh (Biésel & Suquet 1951; Dean & Dalrymple eq. 6.22)."""
    check_range("kh", kh, lo=0.0, lo_inclusive=False)
    return _sinh_ratio(kh)


@dataclass(frozen=True)
class RegularWave:
    """A regular (monochromatic) wave of height H (m) and period T (s) in still-water depth h (m), linear
    theory; gravity g (m/s²). Construction refuses a wave that would break (by depth or steepness)."""

    H: float
    T: float
    h: float
    g: float = 9.81

    def __post_init__(self) -> None:
        check_range("waves H", self.H, lo=0.0, lo_inclusive=False, hi=30.0, unit="m")
        check_range("waves T", self.T, lo=0.0, lo_inclusive=False, hi=60.0, unit="s")
        check_range("waves depth", self.h, lo=0.0, lo_inclusive=False, hi=200.0, unit="m")
        check_range("water g", self.g, lo=0.0, lo_inclusive=False, unit="m/s²")
        if self.H / self.h > BREAKING_DEPTH_RATIO:
            raise InputError(f"waves H = {self.H:g} m in depth {self.h:g} m: H/h = {self.H / self.h:.3g} exceeds "
                             f"{BREAKING_DEPTH_RATIO:g}, the depth limit at which a wave breaks (McCowan): lower H "
                             "or deepen the water")
        limit = MICHE_STEEPNESS * math.tanh(self.kh)
        steep = self.H / self.wavelength
        if steep > limit:
            raise InputError(f"waves H = {self.H:g} m, T = {self.T:g} s in depth {self.h:g} m: the steepness H/L = "
                             f"{steep:.3g} exceeds {limit:.3g} = 0.142 tanh(kh), at which a regular wave breaks "
                             "(Miche): lower H or lengthen T")

    @property
    def omega(self) -> float:
        """Angular frequency ω = 2π/T (rad/s)."""
        return 2.0 * math.pi / self.T

    @property
    def k(self) -> float:
        """Wave number (1/m) from the linear dispersion relation."""
        return wave_number(self.T, self.h, self.g)

    @property
    def kh(self) -> float:
        """Relative depth kh."""
        return self.k * self.h

    @property
    def wavelength(self) -> float:
        """Wavelength (m)."""
        return 2.0 * math.pi / self.k

    @property
    def celerity(self) -> float:
        """Phase speed c = L/T (m/s)."""
        return self.wavelength / self.T

    @property
    def group_velocity(self) -> float:
        """Group velocity cg = c/2 (1 + 2kh/sinh 2kh) (m/s): the speed at which the wave front travels."""
        kh = self.kh
        n = 0.5 * (1.0 + (2.0 * kh / math.sinh(2.0 * kh) if kh < 300 else 0.0))
        return n * self.celerity

    @property
    def stroke(self) -> float:
        """Piston stroke S (m, the full excursion) that makes this wave (H / (H/S))."""
        return self.H / piston_height_to_stroke(self.kh)

    # ---- the wave on a fully reflecting vertical wall -------------------------------------------
    def wall_force_amplitude(self, rho: float = 1000.0) -> float:
        """Amplitude of the linear standing wave's horizontal force per metre of wall, ρ g H tanh(kh)/k (N/m)."""
        return rho * self.g * self.H * math.tanh(self.kh) / self.k

    def wall_force_linear(self, rho: float = 1000.0) -> tuple[float, float]:
        """(largest, smallest) horizontal force per metre of a fully reflecting wall, hydrostatic included,
        by linear standing-wave theory (N/m)."""
        hyd = 0.5 * rho * self.g * self.h**2
        amp = self.wall_force_amplitude(rho)
        return hyd + amp, hyd - amp

    def sainflou(self, rho: float = 1000.0) -> dict[str, float]:
        """Sainflou's standing-wave pressures under the crest and the trough and their horizontal forces per
        metre of wall, hydrostatic included (Pa, m, N/m): ``delta0`` (mean level rise), ``p_bed`` (wave part at
        the bed), ``p_swl_crest``, ``force_crest``, ``force_trough``."""
        g, h, H = self.g, self.h, self.H
        kh = self.kh
        d0 = math.pi * H**2 / self.wavelength / math.tanh(kh)
        p2 = rho * g * H / math.cosh(kh)
        p1 = (rho * g * h + p2) * (H + d0) / (h + H + d0)
        crest = 0.5 * (H + d0) * p1 + 0.5 * h * (p1 + rho * g * h + p2)
        # under the trough the water stands H − δ0 below the still-water level and the bed pressure is
        # ρ g h − p2; the pressure is hydrostatic-like from that level down (SPM Fig. 7-90)
        top = h - H + d0
        trough = 0.5 * top * (rho * g * h - p2) if top > 0 else 0.0
        return {"delta0": d0, "p_bed": p2, "p_swl_crest": p1, "force_crest": crest, "force_trough": trough}


@dataclass(frozen=True)
class PistonMotion:
    """The paddle's displacement X(t) = ½ S r(t) sin(ω t) (m) and velocity (m/s) for ``wave``, with the
    smooth ramp r over ``ramp`` seconds (0: none)."""

    wave: RegularWave
    ramp: float = 0.0

    def __post_init__(self) -> None:
        check_range("waves ramp", self.ramp, lo=0.0, hi=1e4, unit="s")

    def _r(self, t: float) -> tuple[float, float]:
        """The ramp and its time derivative at t (s)."""
        if self.ramp <= 0.0 or t >= self.ramp:
            return 1.0, 0.0
        if t <= 0.0:
            return 0.0, 0.0
        a = math.pi / self.ramp
        return 0.5 * (1.0 - math.cos(a * t)), 0.5 * a * math.sin(a * t)

    def displacement(self, t: float) -> float:
        """X(t) (m), positive into the flume."""
        r, _ = self._r(t)
        return 0.5 * self.wave.stroke * r * math.sin(self.wave.omega * t)

    def velocity(self, t: float) -> float:
        """dX/dt (m/s)."""
        r, dr = self._r(t)
        w = self.wave.omega
        return 0.5 * self.wave.stroke * (dr * math.sin(w * t) + r * w * math.cos(w * t))
