"""Reinforced-concrete moment–curvature analysis with concreteproperties (METHOD §5).

Two members of the proof of concept: the rectangular column (bars evenly
around the perimeter, ties, clear cover) under an axial load, and a 1 m strip
of the panel with one mesh of bars at a given depth. Inputs are frozen values
in SI units (m, Pa, N) that check themselves; :func:`moment_curvature` returns
a frozen :class:`MomentCurvature` with the first-yield point (extreme tension
bar at fy/Es), the peak moment and the ultimate curvature.

Concrete: the Popovics–Thorenfeldt–Collins curve (Collins & Mitchell 1991),
Response-2000's base curve for normal-strength concrete; crushing at
``ultimate_strain``. Steel: elastic, plateau to εsh, power-law hardening to fu
at εu (Caltrans SDC form for A706). concreteproperties supplies the geometry
and the sectional integration (``service_normal_force_convergence``); the
curvature stepping, the secant equilibrium solve and the root finding for
first yield and failure are ours (~130 solves instead of ~350, a few seconds
per analysis). Inside, the library works in N and mm. Details, validation and
the differences from Response-2000: docs/section_analysis.md.
"""

from hyparshield.errors import AnalysisError
from hyparshield.structure.section.analysis import moment_curvature
from hyparshield.structure.section.members import (
    ALL_BARS,
    BARS,
    METRIC_BARS,
    ColumnSection,
    Concrete,
    MomentCurvature,
    Section,
    Steel,
    StripSection,
    bar,
    bar_label,
    plot_moment_curvature,
    squash_load,
)

__all__ = [
    "ALL_BARS",
    "BARS",
    "METRIC_BARS",
    "AnalysisError",
    "ColumnSection",
    "Concrete",
    "MomentCurvature",
    "Section",
    "Steel",
    "StripSection",
    "bar",
    "bar_label",
    "moment_curvature",
    "plot_moment_curvature",
    "squash_load",
]
