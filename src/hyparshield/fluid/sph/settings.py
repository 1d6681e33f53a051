"""Settings of an SPH run: the ``[sph]`` section of a case file (METHOD §4.1, §4.2).

Every default follows DualSPHysics or the paper — dp = 0.1 m, coefsound = 20
(c0 = coefsound·sqrt(g·hswl)), CFL = 0.2, Monaghan viscosity α = 0.01 (×fvb for
fluid–boundary pairs), δΦ = 0 (delta-SPH off), t_end = 15 s averaged over the last
7.5 s, the tank 6 × 8 × 10 m with the panel at x0 = (0.5, 0, 0), and no tensile
correction — but two: the smoothing length hs = coefh·sqrt(3 dp²) with coefh =
**0.8** (hs = 1.386 dp), not DualSPHysics' 0.866025 (1.5 dp), and the Verlet
scheme's full Euler step every **200** steps, not DualSPHysics' 40. Nothing here
imports Taichi.

Why coefh = 0.8 (benchmarks/RESULTS.md "SPH — the start lattice"): every run starts
from the cubic lattice at rest, and under gravity that lattice is not stable for
every hs/dp. With hs = 1.5 dp a water column 7.4 m deep at dp = 0.1 m grows a
disturbance from its bottom up (kinetic energy 0.003 J at 1 s, 2.2 J at 2.5 s, lines
of particles at 0.08 m/s), with a lid on the water too, and neither the free surface
nor the time scheme (the symplectic scheme grows it alike) nor the pressure term's
form changes that. (Session 9 read a closed box at a uniform 70 kPa without gravity,
which stayed at rest, as the gradient driving it; session 12 found that box only
unseeded: started with random velocities of 1 mm/s it grows the disturbance too, so
it is the cubic lattice under pressure that is unstable. See below.) hs = 1.73 dp
(coefh 1.0) grows it faster; hs = 1.386 dp and 2 dp stay calm. It is what left a few
particles at 0.086 m/s after the paper's 15 s at dp = 0.1 m (and the validation
tank's 33 J at 3.5 s); with coefh 0.8 the tank at dp = 0.25 m ends its 15 s at
0.0015 m/s (0.035 m/s with 0.866025) with reactions as close to the closed form, and
a step costs less (fewer neighbours). More viscosity only delays the growth (α = 0.05
by about 1 s) or slows it (α = 0.1 in the tank at dp = 0.25 m: still doubling every
1.3 s from 6 s), and would damp waves. **Not a cure at dp = 0.1 m** (session 10): the
validation tank by the paper's 15 s recipe stays calm to 4 s with coefh 0.8, then grows
the same disturbance later and larger (159 J at 6.8 s against 33 J at 3.5 s with 0.866025)
and ends at 0.111 m/s (0.086 m/s with 0.866025), its reactions within 0.8 % of the closed
form all the same; the converging recipe (``until_converged``, 2.5 s) ends before it. Nor is
hs = 2 dp (coefh 1.1547; session 11, the 7.4 m column to 12 s): it stays calm to 8 s and then grows the same
disturbance in the column's lower half (0.35 J at 11 s against coefh 0.8's 0.21 J at 9 s), at twice the cost.

Three options against that disturbance, all off by default (session 12, benchmarks/RESULTS.md "the start
lattice: the candidates on the column"): ``shifting = A`` moves fluid particles down their concentration
gradient every ``shift_every`` steps (:mod:`~hyparshield.fluid.sph.shifting`); ``ddt = "fourtakas"`` makes the
δ-SPH term (``delta``) diffuse only the density's departure from hydrostatic (Fourtakas et al. 2019,
DualSPHysics' DDT 2; ``"molteni"``, the default form, is DDT 1); ``nu`` (m²/s) adds a laminar viscosity
between fluid particles (:mod:`~hyparshield.fluid.sph.viscous`). Shifting, Fourtakas' term and ν = 0.01 m²/s
only delay it on the 7.4 m column at dp = 0.1 m; ν = 0.03 m²/s holds the column seeded with random velocities
of 1 mm/s at rest (2.2e-4 J at 7 s, against 0.13 J without); what the validation tank needs is not measured
yet. Since 0.9 the positions are summed in float64 (DualSPHysics does so too): in float32 a third of the slow
particles' coordinates did not move in a step. That was not the cause either:
what session 12 established is that the disturbance is a linear instability of the cubic lattice under
pressure (a closed box at a uniform 70 kPa without gravity, seeded with random velocities of 1 mm/s, grows
it about twentyfold in kinetic energy per second; run all in float64 the column grows it exactly as in
float32 once so seeded). Round-off only seeds it, which is why every measure that lowers the seed (float64,
damping the start, δ-SPH, hs) merely delays it, and why the validation tank, whose shield breaks every
symmetry, shows it first. After its peak the particles have left the cubic lattice and the motion decays
(session 10's tank: 159 J at 6.8 s, 4.4 J at 15 s), so the cure to build next is a start that is not the
cubic lattice: the fluid packed (relaxed) before t = 0 into the arrangement the instability ends in.

No tensile correction (``tensile = false``): METHOD §4.1 lists Monaghan's (1999)
correction, but DualSPHysics, which ran the paper's cases, applies it only with
the cubic-spline kernel (``tker == KERNEL_Cubic`` in its momentum equation), never
with the Wendland kernel the paper used; ``tensile = true`` adds it (with
DualSPHysics' coefficients) to our Wendland runs.

Why 200 (issue 15, benchmarks/RESULTS.md "SPH — the paper's 15 s recipe"): with
δΦ = 0 and α = 0.01 the Euler step every 40 steps feeds sound noise faster than
the viscosity removes it (in a closed box of water the noise's kinetic energy
grows, 0.020 → 0.041 J from 1.6 to 5.6 s; every 200 steps it decays, 0.015 →
0.0012 J), and the validation tank run by the paper's recipe (no settling, 15 s)
blows up from about 10 s at dp = 0.25 m (largest speed 1.69 m/s at 15 s, kinetic
energy doubling every 0.3 s; without the tensile term too, 1.57 m/s). Every 200
steps the same run stays calm to 15 s at the same cost: largest speed 0.035 m/s
at 15 s without the tensile term (0.078 m/s with it), its reactions those of the
40-step run within 0.1 % of the closed form. The symplectic scheme (``scheme =
"symplectic"``: DualSPHysics' predictor–corrector, two interactions a step, no
Euler step) is calm too (0.053 m/s with the tensile term) at twice the cost.
``verlet_steps = 40`` gives DualSPHysics' default back. δ-SPH (delta = 0.1) is no
cure under the Verlet scheme: its diffusion needs the Euler step often, and the
still tank blows up sooner with it (bench_sph_stability.py still). Since 0.9 the Verlet
update takes δ-SPH's term as a forward Euler step on both leapfrog levels (:func:`steps.update`),
which a diffusion needs. Or end a run with ``until_converged``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, replace
from typing import Any

from hyparshield._validate import check_int, check_range
from hyparshield.errors import InputError

ARCHES = ("cpu", "cuda", "auto")
PRECISIONS = ("f32", "f64")
SCHEMES = ("verlet", "symplectic")
DDTS = ("molteni", "fourtakas")  # δ-SPH's forms: DualSPHysics' DDT 1 and DDT 2


@dataclass(frozen=True)
class SphSettings:
    """All parameters of an SPH tank run (SI units: m, s, kg/m³; ``window``, ``t_end`` in s).

    ``box`` is (length x, width y, height z) in m; a width of ``None`` means 2c
    (the panel spans the full width). ``cells`` is n for the main CellForces
    output (n × n per quadrant). ``force_every`` is k: the cell forces are
    sampled every k steps. ``threads``: CPU threads of the solver (None: every
    core; Taichi fixes it for the process at the first run). ``settle_time`` (s) applies a velocity-damping ramp
    of initial rate ``settle_damping`` (1/s) falling linearly to zero; 0 turns
    it off. ``until_converged`` ends the run once the running average of the
    cell forces changes by less than this relative tolerance between checks
    ``converge_every`` s apart (the average then starts at ``settle_time``).
    """

    dp: float = 0.1
    coefh: float = 0.8
    coefsound: float = 20.0
    cfl: float = 0.2
    alpha: float = 0.01
    fvb: float = 1.0
    delta: float = 0.0
    ddt: str = "molteni"
    tensile: bool = False
    gamma: float = 7.0
    verlet_steps: int = 200
    scheme: str = "verlet"
    shifting: float = 0.0
    shift_every: int = 10
    nu: float = 0.0
    rho_min: float = 700.0
    rho_max: float = 1300.0
    t_end: float = 15.0
    window: float = 7.5
    box: tuple[float, float | None, float] = (6.0, None, 10.0)
    x0: tuple[float, float, float] = (0.5, 0.0, 0.0)
    cells: int = 6
    force_every: int = 1
    series_every: float = 0.02
    settle_time: float = 0.0
    settle_damping: float = 5.0
    until_converged: float | None = None
    converge_every: float = 0.5
    arch: str = "auto"
    precision: str = "f32"
    cell_mode: int = 1
    checkpoint_every: float = 300.0
    vtk_every: float | None = None
    threads: int | None = None
    extra: dict[str, Any] = field(default_factory=dict, compare=False)

    def __post_init__(self) -> None:
        check_range("[sph] dp", self.dp, lo=0.0, lo_inclusive=False, hi=10.0, unit="m")
        check_range("[sph] coefh", self.coefh, lo=0.5, lo_inclusive=False, hi=3.0)
        if self.hs <= self.dp:
            raise InputError(f"[sph] coefh = {self.coefh:g} gives hs = {self.hs:g} m ≤ dp = {self.dp:g} m; "
                             "hs must exceed dp (coefh > 0.57735)")
        check_range("[sph] coefsound", self.coefsound, lo=1.0, hi=1000.0)
        check_range("[sph] cfl", self.cfl, lo=0.0, lo_inclusive=False, hi=1.0)
        check_range("[sph] alpha", self.alpha, lo=0.0, hi=10.0)
        check_range("[sph] fvb", self.fvb, lo=0.0, hi=1000.0)
        check_range("[sph] delta", self.delta, lo=0.0, hi=1.0)
        if self.ddt not in DDTS:
            raise InputError(f"[sph] ddt = {self.ddt!r} is unknown; allowed: {', '.join(DDTS)}")
        check_range("[sph] gamma", self.gamma, lo=1.0, hi=20.0)
        check_int("[sph] verlet_steps", self.verlet_steps, lo=1, hi=10_000)
        check_range("[sph] shifting", self.shifting, lo=0.0, hi=20.0)
        check_int("[sph] shift_every", self.shift_every, lo=1, hi=100)
        check_range("[sph] nu", self.nu, lo=0.0, hi=10.0, unit="m²/s")
        if self.scheme not in SCHEMES:
            raise InputError(f"[sph] scheme = {self.scheme!r} is unknown; allowed: {', '.join(SCHEMES)}")
        check_range("[sph] rho_min", self.rho_min, lo=0.0, hi=1000.0, unit="kg/m³")
        check_range("[sph] rho_max", self.rho_max, lo=1000.0, unit="kg/m³")
        check_range("[sph] t_end", self.t_end, lo=0.0, lo_inclusive=False, unit="s")
        check_range("[sph] window", self.window, lo=0.0, lo_inclusive=False, unit="s")
        if self.t_end <= self.window:
            raise InputError(f"[sph] t_end = {self.t_end:g} s must exceed the averaging window = "
                             f"{self.window:g} s (the average is taken over the last window of the run)")
        if len(self.box) != 3:
            raise InputError(f"[sph] box = {self.box!r} must be [length, width, height] in m")
        for name, v in zip(("length", "width", "height"), self.box, strict=True):
            if v is not None:
                check_range(f"[sph] box {name}", v, lo=0.0, lo_inclusive=False, hi=1000.0, unit="m")
        if len(self.x0) != 3:
            raise InputError(f"[sph] x0 = {self.x0!r} must be three coordinates in m")
        check_int("[sph] cells", self.cells, lo=1, hi=50)
        check_int("[sph] force_every", self.force_every, lo=1, hi=100_000)
        check_range("[sph] series_every", self.series_every, lo=0.0, lo_inclusive=False, unit="s")
        check_range("[sph] settle_time", self.settle_time, lo=0.0, unit="s")
        if self.settle_time >= self.t_end:
            raise InputError(f"[sph] settle_time = {self.settle_time:g} s must be below t_end = {self.t_end:g} s")
        check_range("[sph] settle_damping", self.settle_damping, lo=0.0, hi=1e4, unit="1/s")
        if self.until_converged is not None:
            check_range("[sph] until_converged", self.until_converged, lo=0.0, lo_inclusive=False, hi=1.0)
        check_range("[sph] converge_every", self.converge_every, lo=0.0, lo_inclusive=False, unit="s")
        if self.arch not in ARCHES:
            raise InputError(f"[sph] arch = {self.arch!r} is unknown; allowed: {', '.join(ARCHES)}")
        if self.precision not in PRECISIONS:
            raise InputError(f"[sph] precision = {self.precision!r} is unknown; allowed: {', '.join(PRECISIONS)}")
        if self.cell_mode not in (1, 2):
            raise InputError(f"[sph] cell_mode = {self.cell_mode!r}: 1 (cells of size 2hs) or 2 (size hs)")
        check_range("[sph] checkpoint_every", self.checkpoint_every, lo=0.0, lo_inclusive=False, unit="s")
        if self.vtk_every is not None:
            check_range("[sph] vtk_every", self.vtk_every, lo=0.0, lo_inclusive=False, unit="s")
        if self.threads is not None:
            check_int("[sph] threads", self.threads, lo=1, hi=1024)

    # ---- derived -------------------------------------------------------------
    @property
    def hs(self) -> float:
        """Smoothing length hs = coefh·sqrt(3 dp²) (m), DualSPHysics' 3-D convention."""
        return self.coefh * math.sqrt(3.0 * self.dp**2)

    @property
    def t_avg_start(self) -> float:
        """Start of the averaging window (s): t_end − window, or settle_time when converging."""
        if self.until_converged is not None:
            return self.settle_time
        return self.t_end - self.window

    def with_(self, **changes: Any) -> SphSettings:
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict of every setting."""
        d = asdict(self)
        d["box"] = list(self.box)
        d["x0"] = list(self.x0)
        d["hs"] = self.hs
        d.pop("extra", None)
        return d




def _floats(section: str, key: str, value: list[Any], allow_none: bool = False) -> tuple[Any, ...]:
    out = []
    for v in value:
        if v is None and allow_none:
            out.append(None)
        elif isinstance(v, bool) or not isinstance(v, (int, float)):
            raise InputError(f"[{section}] {key} = {value!r} must be a list of numbers (m)")
        else:
            out.append(float(v))
    if len(out) != 3:
        raise InputError(f"[{section}] {key} = {value!r} must hold three numbers (m)")
    return tuple(out)


def parse_sph(raw: dict[str, Any], section: str = "sph") -> SphSettings:
    """Parse the ``[sph]`` section of a case file into :class:`SphSettings` (rejects unknown keys)."""
    from hyparshield.config import spec_of, take

    d = take(section, raw, spec_of(SphSettings, exclude=("extra",)))  # keys, types, defaults: the fields
    d["box"] = _floats(section, "box", d["box"], allow_none=True)
    d["x0"] = _floats(section, "x0", d["x0"])
    return SphSettings(**d)
