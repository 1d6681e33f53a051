"""The sectional analysis: concreteproperties builds the section and integrates it; the curvature stepping,
the equilibrium solve and the root finding are ours (see the package docstring)."""


from __future__ import annotations

import time
import warnings
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from hyparshield._validate import check_int, check_range
from hyparshield.errors import AnalysisError, InputError, InputTypeError
from hyparshield.structure.section.members import (
    ColumnSection,
    MomentCurvature,
    Section,
    StripSection,
    squash_load,
)

# ---------------------------------------------------------------- concreteproperties adapter (N, mm)

def _profiles() -> tuple[type, type]:
    """Piecewise-linear profiles whose get_stress uses np.interp (the library builds an interp1d per call)."""
    global _PROFILES
    if _PROFILES is None:
        from concreteproperties.stress_strain_profile import ConcreteServiceProfile, SteelProfile

        @dataclass
        class FastConcrete(ConcreteServiceProfile):
            def get_stress(self, strain: float) -> float:
                return np.interp(strain, self.strains, self.stresses)

        @dataclass
        class FastSteel(SteelProfile):
            def get_stress(self, strain: float) -> float:
                return np.interp(strain, self.strains, self.stresses)

        _PROFILES = (FastConcrete, FastSteel)
    return _PROFILES


_PROFILES: tuple[type, type] | None = None


def _build(section: Section) -> tuple[Any, np.ndarray, float]:
    """concreteproperties section (mm, N, MPa), bar y coordinates (mm), section depth (mm)."""
    with warnings.catch_warnings():  # the library warns when the tension and compression moduli differ
        warnings.simplefilter("ignore")
        return _build_quiet(section)


def _build_quiet(section: Section) -> tuple[Any, np.ndarray, float]:
    from concreteproperties.concrete_section import ConcreteSection
    from concreteproperties.material import Concrete as CPConcrete
    from concreteproperties.material import SteelBar
    from concreteproperties.pre import add_bar
    from concreteproperties.stress_strain_profile import RectangularStressBlock
    from sectionproperties.pre.library.primitive_sections import rectangular_section

    FastConcrete, FastSteel = _profiles()
    c, s = section.concrete, section.steel
    ce, cs = c.curve()
    fc = c.fc / 1e6
    conc = CPConcrete(
        name="concrete", density=2.4e-6,
        stress_strain_profile=FastConcrete(strains=list(ce), stresses=list(cs / 1e6),
                                           ultimate_strain=c.ultimate_strain),
        ultimate_stress_strain_profile=RectangularStressBlock(  # required by the library, unused here
            compressive_strength=fc, alpha=0.85, gamma=max(0.65, min(0.85, 0.85 - 0.05 * (fc - 28) / 7)),
            ultimate_strain=0.003),
        flexural_tensile_strength=c.cracking_stress / 1e6, colour="lightgrey")
    se, ss = s.curve()
    steel = SteelBar(name="steel", density=7.85e-6, colour="grey", stress_strain_profile=FastSteel(
        strains=list(se), stresses=list(ss / 1e6), yield_strength=s.fy / 1e6, elastic_modulus=s.Es / 1e6,
        fracture_strain=s.eu))
    if isinstance(section, ColumnSection):
        width, depth, area = section.b, section.h, section.bar_area
    else:
        width, depth, area = section.width, section.thickness, section.model_bar_area
    geom = rectangular_section(d=depth * 1e3, b=width * 1e3, material=conc)
    pts = section.bar_positions() * 1e3
    for x, y in pts:
        geom = add_bar(geom, area * 1e6, steel, float(x), float(y), n=4)
    return ConcreteSection(geom), pts[:, 1], depth * 1e3



def _solved_moment(state: Any) -> tuple[float, float]:
    """(moment about x, N·m; the axial force's convergence) that concreteproperties' section integration left
    in its ``MomentCurvatureResults`` state. concreteproperties keeps both only as private attributes
    (``_m_x_i``, ``_failure_convergence``): its public moment–curvature driver steps curvature itself, and
    ours must choose the curvatures (the design's targets), so this one function reads them (version 0.6)."""
    return float(state._m_x_i), float(state._failure_convergence)

class _Equilibrium:
    """Top-fibre strain that balances the axial load at a given curvature (θ = 0: compression on top)."""

    def __init__(self, sec: Any, n_target: float, y_bars: np.ndarray, depth: float, tol: float) -> None:
        from concreteproperties.results import MomentCurvatureResults

        self.sec, self.y_bars, self.depth, self.tol = sec, y_bars, depth, tol
        self.state = MomentCurvatureResults(default_units=sec.default_units, theta=0.0, n_target=n_target)
        self.calls = 0

    def _force(self, eps0: float, kappa: float) -> float:
        self.calls += 1
        return float(self.sec.service_normal_force_convergence(eps0, kappa, self.state))

    def solve(self, kappa: float, guess: float) -> dict[str, float]:
        """Equilibrium at ``kappa`` (1/mm): top strain, moment (N·mm), extreme bar strain, failure ratio."""
        from scipy.optimize import brentq

        x0, f0 = guess, self._force(guess, kappa)
        x1 = x0 + max(2e-6, 0.02 * abs(x0))
        f1 = self._force(x1, kappa) if abs(f0) > self.tol else f0
        if abs(f0) <= self.tol:
            x1 = x0
        for _ in range(15):
            if abs(f1) <= self.tol or f1 == f0:
                break
            x0, f0, x1 = x1, f1, x1 - f1 * (x1 - x0) / (f1 - f0)
            f1 = self._force(x1, kappa)
        if abs(f1) > self.tol:
            try:
                x1 = brentq(self._force, -0.05, 0.12, args=(kappa,), xtol=1e-13, maxiter=200)
            except ValueError as exc:
                raise AnalysisError(f"no equilibrium at curvature {kappa * 1e3:.4g} 1/m for the axial load "
                                    f"{self.state.n_target / 1e3:,.1f} kN") from exc
            self._force(x1, kappa)
        m, conv = _solved_moment(self.state)
        return {"kappa": kappa, "eps0": x1, "m": m, "conv": conv,
                "bar": float(np.min(x1 - kappa * (self.depth - self.y_bars)))}

    def root(self, prev: dict[str, float], key: str, target: float, k_hi: float, rel: float) -> float:
        """Curvature in (prev κ, k_hi] where the solved quantity ``key`` equals ``target``."""
        from scipy.optimize import brentq

        def f(k: float) -> float:
            return self.solve(k, self.guess(prev, k))[key] - target

        return float(brentq(f, prev["kappa"], k_hi, xtol=rel * k_hi, rtol=1e-8))

    def guess(self, prev: dict[str, float], kappa: float) -> float:
        """Top strain at ``kappa`` keeping the previous neutral-axis depth."""
        if prev["kappa"] > 0:
            return prev["eps0"] * kappa / prev["kappa"]
        return prev["eps0"] + kappa * self.depth / 2


def moment_curvature(section: Section, axial_load: float = 0.0, growth: float = 1.2, pre_yield_steps: int = 6,
                     label: str | None = None, max_steps: int = 200) -> MomentCurvature:
    """Moment–curvature analysis of ``section`` under ``axial_load`` (N, compression positive).

    Curvature steps: ``pre_yield_steps`` equal steps up to 2 εy / depth, then
    each step ``growth`` times the last, until concrete crushing or bar
    fracture; the exact first-yield and failure curvatures are found by root
    finding. Raises ValueError for an axial load beyond the squash load (before
    any analysis) and :class:`AnalysisError` if equilibrium is lost.
    """
    if not isinstance(section, (ColumnSection, StripSection)):
        raise InputTypeError(f"section must be a ColumnSection or StripSection, not {type(section).__name__}")
    check_range("axial_load", float(axial_load), unit="N")
    n_max, n_min = squash_load(section)
    if not n_min < axial_load < n_max:
        raise InputError(f"axial_load = {axial_load / 1e3:,.1f} kN is beyond the section's capacity: must be "
                         f"between the tension limit {n_min / 1e3:,.1f} kN and the squash load "
                         f"{n_max / 1e3:,.1f} kN (compression positive)")
    check_range("growth", growth, lo=1.01, hi=3.0)
    pre_yield_steps = check_int("pre_yield_steps", pre_yield_steps, lo=1, hi=100)
    t0 = time.perf_counter()
    sec, y_bars, depth = _build(section)
    tol = 1e-7 * section.concrete.fc * section.gross_area  # N (both N·mm-based and SI: 1 N = 1 N)
    eq = _Equilibrium(sec, float(axial_load), y_bars, depth, max(tol, 1e-3))
    ey = section.steel.ey
    k_ref = 2.0 * ey / depth
    pts = [eq.solve(0.0, axial_load / (section.concrete.modulus / 1e6 * section.gross_area * 1e6))]
    yield_k: float | None = None
    failure = ""
    k = 0.0
    for i in range(1, max_steps + 1):
        k = k_ref * i / pre_yield_steps if i <= pre_yield_steps else k * growth
        p = eq.solve(k, eq.guess(pts[-1], k))
        prev = pts[-1]
        if p["conv"] >= 1.0:
            kf = eq.root(prev, "conv", 1.0, k, 1e-4)
            p = eq.solve(kf, eq.guess(prev, kf))
            crushed = p["eps0"] >= section.concrete.ultimate_strain * (1 - 1e-3)
            failure = "concrete crushing" if crushed else "bar fracture"
        if yield_k is None and p["bar"] <= -ey < prev["bar"]:
            yield_k = eq.root(prev, "bar", -ey, p["kappa"], 1e-5)
            pts.append(eq.solve(yield_k, eq.guess(prev, yield_k)))
        pts.append(p)
        if failure:
            break
    else:
        raise AnalysisError(f"no failure within {max_steps} curvature steps (last κ = {k * 1e3:.4g} 1/m)")
    kap = np.array([q["kappa"] for q in pts]) * 1e3
    yi = None
    if yield_k is not None:
        yi = int(np.argmin(np.abs(kap - yield_k * 1e3)))
    name = label or ("column" if isinstance(section, ColumnSection) else "panel strip")
    return MomentCurvature(
        label=name, axial_load=float(axial_load), kappa=kap, moment=np.array([q["m"] for q in pts]) * 1e-3,
        top_strain=np.array([q["eps0"] for q in pts]), bar_strain=np.array([q["bar"] for q in pts]),
        yield_index=yi, failure=failure, solves=eq.calls, runtime_s=time.perf_counter() - t0,
        settings={"growth": growth, "pre_yield_steps": pre_yield_steps, "concrete": asdict(section.concrete),
                  "steel": asdict(section.steel)})
