"""The inputs of the moment–curvature analysis: bars, materials, the column and strip sections, and its
result (see the package docstring)."""


from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hyparshield._validate import check_int, check_range
from hyparshield.errors import InputError

#: ASTM A615/A706 bar designations: nominal diameter (m) and area (m²)
BARS: dict[str, tuple[float, float]] = {
    "#3": (9.5e-3, 71e-6), "#4": (12.7e-3, 129e-6), "#5": (15.9e-3, 199e-6),
    "#6": (19.1e-3, 284e-6), "#7": (22.2e-3, 387e-6), "#8": (25.4e-3, 510e-6),
    "#9": (28.7e-3, 645e-6), "#10": (32.3e-3, 819e-6), "#11": (35.8e-3, 1006e-6),
}


#: metric bars by nominal diameter (EN 10080 / BS 4449 sizes, "H" for high-yield): diameter (m), area π d²/4 (m²)
METRIC_BARS: dict[str, tuple[float, float]] = {
    f"H{d}": (d * 1e-3, math.pi * (d * 1e-3) ** 2 / 4.0) for d in (8, 10, 12, 16, 20, 25, 32, 40)
}
#: every bar designation :func:`bar` knows
ALL_BARS: dict[str, tuple[float, float]] = {**METRIC_BARS, **BARS}


def bar(designation: str) -> tuple[float, float]:
    """(diameter m, area m²) of a metric bar such as "H12" or an ASTM bar such as "#7"."""
    if designation not in ALL_BARS:
        raise InputError(f"bar {designation!r} is unknown; allowed: {', '.join(ALL_BARS)}")
    return ALL_BARS[designation]


def bar_label(designation: str) -> str:
    """The bar as an engineer reads it in SI: "Ø12.7 mm (#4)", "Ø12 mm (H12)"."""
    d, _ = bar(designation)
    return f"Ø{d * 1e3:.3g} mm ({designation})"


def _positive(name: str, value: Any, unit: str) -> None:
    if value is None:
        raise InputError(f"{name} is missing: give a value in {unit}")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f"{name} = {value!r} must be a number in {unit}")
    check_range(name, float(value), lo=0.0, lo_inclusive=False, unit=unit)


@dataclass(frozen=True)
class Concrete:
    """Concrete: f'c (Pa), Ec (Pa; None → 3320√f'c + 6900 MPa), crushing strain, curve choices."""

    fc: float = 40e6
    Ec: float | None = None
    ultimate_strain: float = 0.0035
    model: str = "popovics"  # "popovics" | "linear"
    tension: str = "brittle"  # "brittle" | "stiffening" | "none"
    fcr: float | None = None  # cracking stress (Pa); None → 0.33 √f'c
    points: int = 12  # points of the piecewise-linear compression curve

    def __post_init__(self) -> None:
        _positive("concrete.fc", self.fc, "Pa")
        check_range("concrete.fc", self.fc, lo=10e6, hi=150e6, unit="Pa")
        if self.Ec is not None:
            _positive("concrete.Ec", self.Ec, "Pa")
        check_range("concrete.ultimate_strain", self.ultimate_strain, lo=0.001, hi=0.02)
        if self.model not in ("popovics", "linear"):
            raise InputError(f"concrete.model = {self.model!r}: allowed values are popovics, linear")
        if self.tension not in ("stiffening", "brittle", "none"):
            raise InputError(f"concrete.tension = {self.tension!r}: allowed values are stiffening, brittle, none")
        if self.fcr is not None:
            check_range("concrete.fcr", self.fcr, lo=0.0, hi=0.5 * self.fc, unit="Pa")
        check_int("concrete.points", self.points, lo=4, hi=60)

    @property
    def modulus(self) -> float:
        """Initial modulus Ec (Pa)."""
        return self.Ec if self.Ec is not None else (3320.0 * math.sqrt(self.fc / 1e6) + 6900.0) * 1e6

    @property
    def cracking_stress(self) -> float:
        """fcr (Pa)."""
        return self.fcr if self.fcr is not None else 0.33 * math.sqrt(self.fc / 1e6) * 1e6

    @property
    def peak_strain(self) -> float:
        """ε'c of the Popovics curve."""
        n = self._n
        return self.fc / self.modulus * n / (n - 1.0)

    @property
    def _n(self) -> float:
        return max(0.8 + self.fc / 1e6 / 17.0, 1.05)

    def stress(self, strain: Any) -> np.ndarray:
        """Compressive stress (Pa) for compressive strain ≥ 0 (the smooth curve, no tension)."""
        e = np.maximum(np.asarray(strain, float), 0.0)
        if self.model == "linear":
            return self.modulus * e
        n, ec = self._n, self.peak_strain
        k = np.where(e <= ec, 1.0, max(1.0, 0.67 + self.fc / 1e6 / 62.0))
        r = e / ec
        return self.fc * n * r / (n - 1.0 + r ** (n * k))

    def curve(self) -> tuple[np.ndarray, np.ndarray]:
        """The piecewise-linear stress–strain curve (compression positive; strain, stress in Pa)."""
        eu = self.ultimate_strain
        if self.model == "linear":
            comp = np.linspace(0.0, eu, 3)
        else:
            ec = min(self.peak_strain, eu)
            half = self.points // 2
            comp = np.unique(np.concatenate([np.linspace(0.0, ec, half + 1) ** 1.0,
                                             np.linspace(ec, eu, self.points - half + 1)]))
        sig = self.stress(comp)
        e1 = sig[1] / comp[1]  # slope of the first segment: same modulus in tension
        ecr = self.cracking_stress / e1
        if self.tension == "none" or self.cracking_stress == 0.0:
            tens_e, tens_s = [-0.1, 0.0], [0.0, 0.0]
        elif self.tension == "brittle":
            tens_e, tens_s = [-0.1, -1.0001 * ecr, -ecr, 0.0], [0.0, 0.0, -e1 * ecr, 0.0]
        else:
            et = ecr * np.array([32.0, 12.0, 4.0, 2.0])
            st = -self.cracking_stress / (1.0 + np.sqrt(500.0 * et))
            tens_e = [-0.1, *(-et), -ecr, 0.0]
            tens_s = [-self.cracking_stress / (1.0 + math.sqrt(50.0)), *st, -e1 * ecr, 0.0]
        # flat continuation beyond crushing keeps the equilibrium search well posed
        strains = np.concatenate([tens_e[:-1], comp, [0.1]])
        stresses = np.concatenate([tens_s[:-1], sig, [sig[-1]]])
        return strains, stresses


@dataclass(frozen=True)
class Steel:
    """Reinforcing steel: fy, fu, Es (Pa), strain at onset of hardening εsh, ultimate strain εu."""

    fy: float = 552e6
    fu: float = 689e6
    Es: float = 200e9
    esh: float = 0.0074
    eu: float = 0.0954
    hardening: str = "power"  # "power" | "none"

    def __post_init__(self) -> None:
        for k, u in (("fy", "Pa"), ("fu", "Pa"), ("Es", "Pa"), ("esh", ""), ("eu", "")):
            _positive(f"steel.{k}", getattr(self, k), u or "strain")
        check_range("steel.fu", self.fu, lo=self.fy, unit="Pa", lo_name="fy")
        check_range("steel.esh", self.esh, lo=self.fy / self.Es, unit="", lo_name="fy/Es")
        check_range("steel.eu", self.eu, lo=self.esh, lo_inclusive=False, hi=0.5, lo_name="esh")
        if self.hardening not in ("power", "none"):
            raise InputError(f"steel.hardening = {self.hardening!r}: allowed values are power, none")

    @property
    def ey(self) -> float:
        """Yield strain fy/Es."""
        return self.fy / self.Es

    def stress(self, strain: Any) -> np.ndarray:
        """Stress (Pa) for strain of either sign (tension negative, like concreteproperties)."""
        e = np.asarray(strain, float)
        a = np.abs(e)
        s = np.minimum(self.Es * a, self.fy)
        if self.hardening == "power":
            t = np.clip((self.eu - a) / (self.eu - self.esh), 0.0, 1.0)
            s = np.where(a > self.esh, self.fu + (self.fy - self.fu) * t**2, s)
        return np.sign(e) * s

    def curve(self, points: int = 8) -> tuple[np.ndarray, np.ndarray]:
        """Piecewise-linear curve over [−εu, εu] (strain, stress in Pa)."""
        pos = [0.0, self.ey, self.esh]
        if self.hardening == "power":
            pos += list(np.linspace(self.esh, self.eu, points)[1:])
        else:
            pos += [self.eu]
        p = np.unique(pos)
        e = np.concatenate([-p[::-1], p[1:]])
        return e, self.stress(e)


@dataclass(frozen=True)
class ColumnSection:
    """Rectangular column b × h (m), n_bars evenly around the perimeter, ties, clear cover to the ties.

    Bars: ``n_bars`` a multiple of 4 (corners plus n_bars/4 − 1 per side),
    each of ``bar_area`` (m²) and ``bar_diameter`` (m). ``cover`` is the clear
    cover to the ties (m); ties of ``tie_diameter`` at ``tie_spacing`` (m; for
    the record: confinement is not modelled). Bending is about the x axis.
    """

    b: float = 0.5
    h: float = 0.5
    n_bars: int = 8
    bar_diameter: float | None = 22.2e-3  # #7
    bar_area: float | None = 387e-6
    tie_diameter: float = 12.7e-3  # #4
    tie_spacing: float = 0.2
    cover: float = 0.054
    concrete: Concrete = field(default_factory=Concrete)
    steel: Steel = field(default_factory=Steel)

    def __post_init__(self) -> None:
        _positive("column.b", self.b, "m")
        _positive("column.h", self.h, "m")
        _positive("column.bar_area", self.bar_area, "m²")
        _positive("column.bar_diameter", self.bar_diameter, "m")
        n = check_int("column.n_bars", self.n_bars, lo=4, hi=400)
        if n % 4:
            raise InputError(f"column.n_bars = {n} must be a multiple of 4 (bars evenly around the perimeter)")
        check_range("column.tie_diameter", self.tie_diameter, lo=0.0, unit="m")
        _positive("column.tie_spacing", self.tie_spacing, "m")
        check_range("column.cover", self.cover, lo=0.0, unit="m")
        edge = self.edge_distance
        half = min(self.b, self.h) / 2
        if edge >= half:
            raise InputError(f"column.cover = {self.cover:g} m is larger than the section allows: cover + tie + "
                             f"half a bar = {edge:g} m must be < half the smaller side = {half:g} m")
        if self.bar_area > 0.25 * math.pi * self.bar_diameter**2 * 1.5:
            circle = math.pi * self.bar_diameter**2 / 4
            raise InputError(f"column.bar_area = {self.bar_area:g} m² is inconsistent with bar_diameter = "
                             f"{self.bar_diameter:g} m (area of that circle: {circle:g} m²)")

    @property
    def edge_distance(self) -> float:
        """Distance from a face to the centres of the bars along it (m)."""
        return self.cover + self.tie_diameter + self.bar_diameter / 2

    @property
    def gross_area(self) -> float:
        """Ag (m²)."""
        return self.b * self.h

    @property
    def steel_area(self) -> float:
        """As (m²)."""
        return self.n_bars * self.bar_area

    def bar_positions(self) -> np.ndarray:
        """Bar centres (n_bars, 2) in m, origin at the bottom-left corner."""
        e, per = self.edge_distance, self.n_bars // 4 + 1
        xs, ys = np.linspace(e, self.b - e, per), np.linspace(e, self.h - e, per)
        pts = {(x, y) for x in xs for y in (ys[0], ys[-1])} | {(x, y) for x in (xs[0], xs[-1]) for y in ys}
        return np.array(sorted(pts))


@dataclass(frozen=True)
class StripSection:
    """A strip of panel ``width`` × ``thickness`` (m) with one layer of bars at ``spacing`` (m).

    ``depth`` is the bar centroid's distance from the compression face (m;
    None → mid-depth). Bending is about the strip's width axis.
    """

    width: float = 1.0
    thickness: float = 0.105
    bar_diameter: float | None = 12.7e-3  # #4
    bar_area: float | None = 129e-6
    spacing: float = 0.17
    depth: float | None = None
    concrete: Concrete = field(default_factory=Concrete)
    steel: Steel = field(default_factory=Steel)

    def __post_init__(self) -> None:
        _positive("strip.width", self.width, "m")
        _positive("strip.thickness", self.thickness, "m")
        _positive("strip.bar_area", self.bar_area, "m²")
        _positive("strip.bar_diameter", self.bar_diameter, "m")
        _positive("strip.spacing", self.spacing, "m")
        check_range("strip.spacing", self.spacing, hi=self.width, unit="m", hi_name="width")
        d = self.bar_depth
        r = self.bar_diameter / 2
        if not r < d < self.thickness - r:
            raise InputError(f"strip.depth = {d:g} m puts the bars outside the section: must be between "
                             f"{r:g} and thickness − bar radius = {self.thickness - r:g} m")
        if self.bar_diameter >= self.spacing:
            raise InputError(f"strip.bar_diameter = {self.bar_diameter:g} m must be < spacing = {self.spacing:g} m")

    @property
    def bar_depth(self) -> float:
        """Depth of the bars below the compression face (m)."""
        return self.thickness / 2 if self.depth is None else self.depth

    @property
    def n_bars(self) -> int:
        """Bars modelled in the strip: width/spacing rounded (at least one)."""
        return max(1, round(self.width / self.spacing))

    @property
    def model_bar_area(self) -> float:
        """Area of each modelled bar (m²), so that the strip holds exactly width/spacing bars' worth."""
        return self.bar_area * self.width / self.spacing / self.n_bars

    @property
    def gross_area(self) -> float:
        """Ag (m²)."""
        return self.width * self.thickness

    @property
    def steel_area(self) -> float:
        """As in the strip (m²): bar_area · width / spacing."""
        return self.bar_area * self.width / self.spacing

    def bar_positions(self) -> np.ndarray:
        """Bar centres (n, 2) in m, origin at the bottom-left corner, compression face at y = thickness."""
        n = self.n_bars
        x = (np.arange(n) + 0.5) * self.width / n
        return np.column_stack([x, np.full(n, self.thickness - self.bar_depth)])


Section = ColumnSection | StripSection


def squash_load(section: Section) -> tuple[float, float]:
    """Largest compression and tension (N, compression positive) a uniform strain can carry.

    Compression: max over ε ∈ [0, εcu] of σc(ε)(Ag − As) + σs(ε)As with the
    curves above (concrete tension ignored); tension: −fu·As.
    """
    c, s = section.concrete, section.steel
    e = np.linspace(0.0, c.ultimate_strain, 400)
    n = c.stress(e) * (section.gross_area - section.steel_area) + s.stress(e) * section.steel_area
    tension = s.fu if s.hardening == "power" else s.fy
    return float(n.max()), -tension * section.steel_area


@dataclass(frozen=True)
class MomentCurvature:
    """Moment–curvature response of a section under a constant axial load (SI units).

    ``kappa`` (1/m) and ``moment`` (N·m) hold the curve from κ = 0 to failure;
    ``top_strain`` is the strain at the compression face and ``bar_strain``
    the strain of the extreme tension bar (compression positive, tension
    negative). ``yield_index`` points at the first-yield point (the extreme
    tension bar at −fy/Es; None if the section fails first). ``failure``
    names what ended the analysis.
    """

    label: str
    axial_load: float
    kappa: np.ndarray
    moment: np.ndarray
    top_strain: np.ndarray
    bar_strain: np.ndarray
    yield_index: int | None
    failure: str
    solves: int
    runtime_s: float
    settings: dict[str, Any] = field(default_factory=dict)

    @property
    def yield_moment(self) -> float:
        """First-yield moment My (N·m); NaN when no bar yields in tension before failure."""
        return float(self.moment[self.yield_index]) if self.yield_index is not None else math.nan

    @property
    def yield_curvature(self) -> float:
        """Curvature at first yield (1/m); NaN when no bar yields."""
        return float(self.kappa[self.yield_index]) if self.yield_index is not None else math.nan

    @property
    def peak_moment(self) -> float:
        """Largest moment on the curve (N·m)."""
        return float(self.moment.max())

    @property
    def peak_curvature(self) -> float:
        """Curvature at the peak moment (1/m)."""
        return float(self.kappa[int(np.argmax(self.moment))])

    @property
    def ultimate_curvature(self) -> float:
        """Curvature at failure (1/m)."""
        return float(self.kappa[-1])

    @property
    def ductility(self) -> float:
        """Curvature ductility κu/κy (NaN without yield)."""
        return self.ultimate_curvature / self.yield_curvature if self.yield_index is not None else math.nan

    def moment_at(self, kappa: float) -> float:
        """Moment (N·m) at curvature ``kappa`` (1/m), linear between the points."""
        return float(np.interp(kappa, self.kappa, self.moment))

    def to_dict(self, curve: bool = False) -> dict[str, Any]:
        """Summary in SI units (N, N·m, 1/m); with ``curve`` also the arrays."""
        d: dict[str, Any] = {
            "label": self.label, "axial_load": self.axial_load,
            "yield_moment": self.yield_moment, "yield_curvature": self.yield_curvature,
            "peak_moment": self.peak_moment, "peak_curvature": self.peak_curvature,
            "ultimate_curvature": self.ultimate_curvature, "ductility": self.ductility,
            "failure": self.failure, "points": int(self.kappa.size), "solves": self.solves,
            "runtime_s": self.runtime_s, "settings": self.settings,
        }
        if curve:
            d.update(kappa=self.kappa.tolist(), moment=self.moment.tolist(),
                     top_strain=self.top_strain.tolist(), bar_strain=self.bar_strain.tolist())
        return d

    def __str__(self) -> str:
        my = f"{self.yield_moment / 1e3:,.1f} kN·m at {self.yield_curvature:.4g} 1/m" \
            if self.yield_index is not None else "none (no tension yield before failure)"
        return (f"{self.label} under N = {self.axial_load / 1e3:,.1f} kN: first yield {my}; "
                f"peak {self.peak_moment / 1e3:,.1f} kN·m at {self.peak_curvature:.4g} 1/m; "
                f"failure ({self.failure}) at {self.ultimate_curvature:.4g} 1/m")

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Plot the curve (κ in rad/km, M in kN·m, or kN·m/m with ``per_width`` m) with the first-yield and peak
        points; returns the Axes."""
        return plot_moment_curvature(self, ax=ax, **kwargs)


def plot_moment_curvature(result: MomentCurvature, ax: Any = None, label: str | None = None,
                          color: str | None = None, per_width: float | None = None) -> Any:
    """Moment–curvature curve with the first-yield point marked; returns the matplotlib Axes.

    κ in rad/km, M in kN·m; with ``per_width`` (m, a strip's width) M is shown per metre, in kN·m/m.
    """
    import matplotlib.pyplot as plt

    if per_width is not None:
        check_range("per_width", per_width, lo=0.0, lo_inclusive=False, unit="m")
    scale = 1e3 * (per_width or 1.0)
    unit = "kN·m/m" if per_width is not None else "kN·m"
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 4))
    k, m = result.kappa * 1e3, result.moment / scale
    (line,) = ax.plot(k, m, "-", color=color, label=label or result.label)
    if result.yield_index is not None:
        ax.plot(k[result.yield_index], m[result.yield_index], "o", color=line.get_color(), mfc="white",
                label=f"first yield: {result.yield_moment / scale:,.1f} {unit}")
    i = int(np.argmax(result.moment))
    ax.plot(k[i], m[i], "^", color=line.get_color(), label=f"peak: {result.peak_moment / scale:,.1f} {unit}")
    ax.plot(k[-1], m[-1], "x", color=line.get_color(), label=f"failure ({result.failure})")
    ax.set_xlabel("curvature κ (rad/km)")
    ax.set_ylabel(f"moment M ({unit})")
    ax.set_title(f"{result.label}, N = {result.axial_load / 1e3:,.0f} kN")
    ax.grid(True, alpha=0.3)
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=min(0.0, float(m.min())))
    ax.legend(fontsize=8, loc="lower right")
    return ax
