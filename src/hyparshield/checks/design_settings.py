"""The ``[design]`` case-file section: materials, sections, capacities, candidate heights, surge and waves.

The structural model the design runs is not here: it is the case's ``[fem]`` section
(:class:`~hyparshield.structure.fem.settings.FemSettings`), the one model behind ``fem``, ``plot`` and
``design``. See docs/section_analysis.md for the sections.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from hyparshield._validate import check_range, parse_pair
from hyparshield.errors import InputError

if TYPE_CHECKING:
    from hyparshield.geometry import Panel
    from hyparshield.structure.section import ColumnSection, Concrete, Steel, StripSection

DEFAULT_DESIGN_HEIGHTS = (0.5, 0.75, 1.0)


@dataclass(frozen=True)
class DesignSettings:
    """The ``[design]`` section, SI units (m, Pa). Bars by metric designation ("H8" … "H40", the nominal
    diameter in mm), ASTM designation ("#3" … "#11", the paper's) or explicit area (m²)."""

    capacity: str = "yield"
    fc: float = 40e6
    ultimate_strain: float = 0.0035
    tension: str = "brittle"
    fy: float = 552e6
    fu: float = 689e6
    Es: float = 200e9
    esh: float = 0.0074
    eu: float = 0.0954
    column_bars: int = 8
    column_bar: str = "#7"
    column_bar_area: float | None = None
    tie_bar: str = "#4"
    tie_spacing: float = 0.2
    cover: float = 0.054
    strip_width: float = 1.0
    strip_thickness: float | None = None
    strip_bar: str = "#4"
    strip_bar_area: float | None = None
    strip_spacing: float = 0.17
    strip_depth: float | None = None
    design_heights: tuple[float, ...] = DEFAULT_DESIGN_HEIGHTS
    return_periods: tuple[float, ...] = (10.0, 25.0, 50.0, 100.0, 500.0)
    surge_distribution: str = "gumbel"
    surge_period_years: float | None = None
    wave_height: float | None = None
    wave_period: float | None = None

    def __post_init__(self) -> None:
        for key, allowed in (("capacity", ("yield", "peak")),
                             ("tension", ("brittle", "stiffening", "none")),
                             ("surge_distribution", ("gumbel", "gev"))):
            if getattr(self, key) not in allowed:
                raise InputError(f"[design] {key} = {getattr(self, key)!r}: allowed values are {', '.join(allowed)}")
        from hyparshield.structure.section import ALL_BARS

        for key in ("column_bar", "tie_bar", "strip_bar"):
            if getattr(self, key) not in ALL_BARS:
                raise InputError(f"[design] {key} = {getattr(self, key)!r}: allowed bars are {', '.join(ALL_BARS)}")
        for key in ("column_bar_area", "strip_bar_area", "strip_thickness", "strip_depth", "surge_period_years"):
            v = getattr(self, key)
            if v is not None:
                check_range(f"[design] {key}", v, lo=0.0, lo_inclusive=False)
        for v in self.design_heights:
            check_range("[design] design_heights", v, lo=0.0, lo_inclusive=False, hi=10.0)
        for v in self.return_periods:
            check_range("[design] return_periods", v, lo=1.0, lo_inclusive=False, unit="years")
        if (self.wave_height is None) != (self.wave_period is None):
            raise InputError("[design] give both wave_height (m) and wave_period (s), or neither")
        self.materials()  # validates the material values with their own messages

    def materials(self) -> tuple[Concrete, Steel]:
        """(Concrete, Steel) of :mod:`hyparshield.structure.section`."""
        from hyparshield.structure.section import Concrete, Steel

        return (Concrete(fc=self.fc, ultimate_strain=self.ultimate_strain, tension=self.tension),
                Steel(fy=self.fy, fu=self.fu, Es=self.Es, esh=self.esh, eu=self.eu))

    def column_section(self, size: float) -> ColumnSection:
        """The column :class:`~hyparshield.structure.section.ColumnSection` of side ``size`` (m: the structural
        model's ``column_size``, :class:`~hyparshield.structure.fem.settings.FemSettings`)."""
        from hyparshield.structure.section import ColumnSection, bar

        conc, steel = self.materials()
        d, a = bar(self.column_bar)
        if self.column_bar_area is not None:
            a, d = self.column_bar_area, math.sqrt(4 * self.column_bar_area / math.pi)
        return ColumnSection(b=size, h=size, n_bars=self.column_bars, bar_diameter=d,
                             bar_area=a, tie_diameter=bar(self.tie_bar)[0], tie_spacing=self.tie_spacing,
                             cover=self.cover, concrete=conc, steel=steel)

    def strip_section(self, panel: Panel) -> StripSection:
        """The 1 m panel strip; thickness defaults to the panel's true thickness at the vertex."""
        from hyparshield.structure.section import StripSection, bar

        conc, steel = self.materials()
        d, a = bar(self.strip_bar)
        if self.strip_bar_area is not None:
            a, d = self.strip_bar_area, math.sqrt(4 * self.strip_bar_area / math.pi)
        t = self.strip_thickness if self.strip_thickness is not None else panel.true_thickness(0.0)
        return StripSection(width=self.strip_width, thickness=t, bar_diameter=d, bar_area=a,
                            spacing=self.strip_spacing, depth=self.strip_depth, concrete=conc, steel=steel)


def _spec() -> dict[str, tuple[type, Any]]:
    """The ``[design]`` schema: keys, TOML types and defaults read from :class:`DesignSettings`' fields."""
    from hyparshield.config import spec_of

    return spec_of(DesignSettings)


#: the structural model's keys that [design] had before version 0.13, and their [fem] names
MOVED_TO_FEM = {k: k for k in ("cells", "layers", "base", "vertex", "base_zone", "vertex_zone", "column_size",
                                "column_height")}


def parse_design_section(raw: dict[str, Any], section: str = "design") -> DesignSettings:
    """Parse the ``[design]`` table (registered in ``config.SECTION_PARSERS``)."""
    from hyparshield.config import take

    if isinstance(raw, dict):
        moved = sorted(set(raw) & set(MOVED_TO_FEM))
        if moved:
            key = moved[0]
            raise InputError(f"[{section}] {key}: the structural model is set in [fem] (one model behind fem, plot "
                             f"and design); move it there as [fem] {MOVED_TO_FEM[key]} = {raw[key]!r}")
    v = take(section, raw, _spec())
    for key in ("design_heights", "return_periods"):
        if not v[key] or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v[key]):
            raise InputError(f"[{section}] {key} = {v[key]!r} must be a non-empty list of numbers")
        v[key] = tuple(float(x) for x in v[key])
    return DesignSettings(**v)


def parse_waves(text: str) -> tuple[float, float]:
    """``"H,T"`` → (wave height m, period s), both > 0."""
    H, T = parse_pair(text, "--waves", "must be H,T: wave height (m) and period (s), e.g. 2,10")
    check_range("--waves H", H, lo=0.0, lo_inclusive=False, unit="m")
    check_range("--waves T", T, lo=0.0, lo_inclusive=False, unit="s")
    return H, T
