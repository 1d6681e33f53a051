"""The SPH driver: the validation tank from a case to CellForces (METHOD §4.2, §4.3).

:func:`run_tank` validates everything, builds the tank, initialises Taichi
(once per process), steps the solver with a progress bar, samples the panel
particles' forces every ``force_every`` steps and averages them over the window
(weighted by time); with ``loads = "pressure"`` (the default) it also samples the
pressure on the shield every ``probe_every`` s of the window
(:mod:`~hyparshield.fluid.sph.loads.probes`) and makes the cell forces from that. It
writes checkpoints every ``checkpoint_every`` s of wall time and on
Ctrl-C/SIGTERM, optionally VTK snapshots, and can stop early once the
running average of the particles' forces is steady (``until_converged``). It
returns an :class:`SphResult`; with ``out`` it also writes cell_forces.csv,
forces_timeseries.csv (the particles' sums), fluid_timeseries.csv (the fluid's
kinetic energy and largest speed: spurious motion of a tank that should be at
rest), panel_bins.npz, shield_pressure.npz (the pressure loads' points and mean
pressures) and summary.json there.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hyparshield import __version__
from hyparshield._io import atomic_path, write_text_atomic
from hyparshield.cells import CellForces
from hyparshield.errors import InputError, Interrupted
from hyparshield.fluid.sph.loads.forces import BinMap, cell_forces
from hyparshield.fluid.sph.loads.probes import DRY, MIN_FIT, ShieldProbes, fluid_moment_now, shield_probes
from hyparshield.fluid.sph.loads.probes import PressureLoads as _Loads
from hyparshield.fluid.sph.loop.checkpoint import CHECKPOINT_NAME
from hyparshield.fluid.sph.loop.drive import Checkpoints, drive, resume_from
from hyparshield.fluid.sph.loop.folder import set_aside_previous_run
from hyparshield.fluid.sph.settings import SphSettings
from hyparshield.geometry import Panel

_RESUMABLE = ("t_end", "until_converged", "converge_every", "checkpoint_every", "vtk_every", "arch", "threads")


#: A fluid speed above this fraction of sqrt(g·hw) in the averaging window of a tank that starts at rest marks
#: the run as unstable (measured here: calm runs stay below 0.15, an unstable one passed 0.7 within 0.25 s).
SPURIOUS_SPEED = 0.5


#: the tank's name for the one :class:`~hyparshield.errors.Interrupted` (for code that imports it from here)
SphInterrupted = Interrupted


@dataclass(frozen=True)
class SphSummary:
    """What a run did and how it ended (SI units); :meth:`to_dict` is its summary.json."""

    version: str
    status: str  # "finished" or "converged"
    particles: int
    fluid: int
    wall: int
    panel: int
    panel_layers: int
    bins: int
    floor_bins: int
    loads: str  # "pressure" (the cells' forces integrate the pressure on the shield) or "particles" (bin sums)
    probe_points: int  # points on the shield where the pressure is sampled (0 with "particles")
    probe_samples: int  # samples of the pressure in the window
    traction_factor: float  # M: the force per point is M·p·A (probes.lattice_moment; 1 with "particles")
    fluid_moment: float | None  # the same moment on the fluid particles at the end (probes.fluid_moment)
    steps: int
    steps_this_run: int
    physical_time: float  # s
    wall_time: float  # s, all the runs of a resumed run
    wall_time_this_run: float  # s
    particle_steps_per_s: float
    bytes_per_particle: float
    runaway: int  # particles removed (out of the domain or the density range)
    arch: str
    precision: str
    hw: float  # m above the shield base
    hw_particles: float  # the particles' free surface above the shield base (m)
    panel_shift: float  # m
    c0: float  # m/s
    hs: float  # m
    nu: float  # m²/s, the laminar viscosity between fluid particles (SphSettings.laminar_nu)
    mass: float  # kg per particle
    averaged_from: float  # s
    averaged_to: float  # s
    converged_at: float | None  # s
    convergence: list[list[float]]  # (t s, relative change of the running average)
    total_force: list[float]  # N, the shield's averaged force (from the loads)
    total_force_particles: list[float]  # N, the same from the panel particles' sums (METHOD §4.2)
    fluid_kinetic_energy: float | None  # J at the end
    fluid_max_speed: float | None  # m/s at the end
    fluid_max_speed_in_window: float | None  # m/s, the largest in the averaging window
    spurious_flow_limit: float  # m/s
    spurious_flow: bool
    settings: dict[str, Any]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict (summary.json)."""
        from dataclasses import asdict

        return asdict(self)


@dataclass(frozen=True)
class SphResult:
    """Outcome of a run: averaged cell forces (N), bin forces, time series and its :class:`SphSummary`."""

    cell_forces: CellForces
    bin_force: np.ndarray  # (B, 3) N, time average over the window
    bins: BinMap
    series: np.ndarray  # rows: t (s), total fx, fy, fz (N), then each cell's fx, fy, fz
    series_header: list[str]
    summary: SphSummary
    flow: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))  # t (s), fluid KE (J), max speed (m/s)
    probes: ShieldProbes | None = None  # the pressure loads' points (loads = "pressure")
    probe_pressure: np.ndarray | None = None  # (K,) Pa, their mean pressure over the window
    traction_factor: float = 1.0

    def cells_for(self, panel: Panel, n: int) -> CellForces:
        """CellForces for another grid of n × n cells per quadrant, from the same run (and the same loads)."""
        cf = self.cell_forces
        keep = {k: v for k, v in cf.settings.items() if k != "cells"}
        if self.probes is not None and self.probe_pressure is not None:
            return self.probes.cell_forces(self.probe_pressure, self.traction_factor, panel, n, cf.x0, keep)
        return cell_forces(self.bins, self.bin_force, panel, n, cf.x0, keep)


class _Accum:
    """Time-weighted averages of the panel bin forces, the series and the convergence monitor."""

    def __init__(self, nbins: int, ncell: int, s: SphSettings) -> None:
        self.s = s
        self.sum_f = np.zeros((nbins, 3))
        self.sum_w = 0.0
        self.t_last = 0.0
        self.ser_f = np.zeros((ncell, 3))
        self.ser_w = 0.0
        self.ser_t0 = 0.0
        self.rows: list[np.ndarray] = []
        self.prev_avg = np.zeros((ncell, 3))
        self.has_prev = False
        self.next_check = s.t_avg_start + s.converge_every
        self.n_ok = 0
        self.converged_at = math.nan
        self.changes: list[tuple[float, float]] = []
        self.flow: list[tuple[float, float, float]] = []  # t (s), fluid kinetic energy (J), max speed (m/s)

    def state(self) -> dict[str, Any]:
        rows = np.array(self.rows) if self.rows else np.zeros((0, 4 + 3 * len(self.ser_f)))
        return {"sum_f": self.sum_f, "sum_w": self.sum_w, "t_last": self.t_last, "ser_f": self.ser_f,
                "ser_w": self.ser_w, "ser_t0": self.ser_t0, "rows": rows, "prev_avg": self.prev_avg,
                "has_prev": self.has_prev, "next_check": self.next_check, "n_ok": self.n_ok,
                "converged_at": self.converged_at,
                "changes": np.array(self.changes) if self.changes else np.zeros((0, 2)),
                "flow": np.array(self.flow) if self.flow else np.zeros((0, 3))}

    def load(self, a: dict[str, Any]) -> None:
        self.sum_f, self.sum_w, self.t_last = np.array(a["sum_f"]), float(a["sum_w"]), float(a["t_last"])
        self.ser_f, self.ser_w, self.ser_t0 = np.array(a["ser_f"]), float(a["ser_w"]), float(a["ser_t0"])
        self.rows = [r for r in np.asarray(a["rows"])]
        self.prev_avg, self.has_prev = np.array(a["prev_avg"]), bool(a["has_prev"])
        self.next_check, self.n_ok = float(a["next_check"]), int(a["n_ok"])
        self.converged_at = float(a["converged_at"])
        self.changes = [tuple(r) for r in np.asarray(a["changes"])]
        self.flow = [tuple(r) for r in np.asarray(a.get("flow", np.zeros((0, 3))))]

    def sample(self, t: float, f_bins: np.ndarray, f_cells: np.ndarray) -> None:
        """Add the forces at time t (s); each sample weighs the time since the previous one."""
        w_all = t - self.t_last
        w_avg = t - max(self.t_last, self.s.t_avg_start)
        if w_avg > 0:
            self.sum_f += w_avg * f_bins
            self.sum_w += w_avg
        self.ser_f += w_all * f_cells
        self.ser_w += w_all
        self.t_last = t
        if t - self.ser_t0 >= self.s.series_every and self.ser_w > 0:
            avg = self.ser_f / self.ser_w
            self.rows.append(np.concatenate([[0.5 * (self.ser_t0 + t)], avg.sum(axis=0), avg.ravel()]))
            self.ser_f[:] = 0.0
            self.ser_w = 0.0
            self.ser_t0 = t

    def average(self) -> np.ndarray:
        """The time average of the bin forces so far (N)."""
        return self.sum_f / self.sum_w if self.sum_w > 0 else np.zeros_like(self.sum_f)

    def check(self, t: float, to_cells: Any) -> bool:
        """Convergence monitor: True once the running cell average changed < tol twice in a row."""
        tol = self.s.until_converged
        if tol is None or t < self.next_check or self.sum_w <= 0:
            return False
        avg = to_cells(self.average())
        if self.has_prev:
            change = float(np.linalg.norm(avg - self.prev_avg) / max(np.linalg.norm(avg), 1e-300))
            self.changes.append((t, change))
            self.n_ok = self.n_ok + 1 if change < tol else 0
        self.prev_avg, self.has_prev = avg, True
        self.next_check += self.s.converge_every
        if self.n_ok >= 2:
            self.converged_at = t
            return True
        return False


def _meta(s: SphSettings, n: int, panel: Panel, hw: float) -> dict[str, Any]:
    d = {k: v for k, v in s.to_dict().items() if k not in _RESUMABLE}
    return {"settings": d, "particles": n, "panel": panel.to_dict(), "hw": hw}


def _check_resume_window(old: dict[str, Any], t: float, s: SphSettings) -> None:
    """Refuse a resume whose averaging window no longer matches the averages the checkpoint holds.

    ``t_end`` may change on a resume (to run longer), but the window starts at t_end − window: once the
    checkpoint's time ``t`` (s) is past the start of either window, its running averages belong to its own.
    """
    start = old.get("t_avg_start")
    if start is None:  # a checkpoint from before 0.4.0 does not say; its settings were checked already
        return
    if abs(float(start) - s.t_avg_start) > 1e-9 and t > min(float(start), s.t_avg_start):
        raise InputError(f"--t-end = {s.t_end:g} s averages from t = {s.t_avg_start:g} s, but the checkpoint (at "
                         f"t = {t:.4g} s) has averaged since t = {float(start):g} s (t_end = {old.get('t_end'):g} "
                         f"s): resume with --t-end {old.get('t_end'):g}, or start a new run")
    if t > s.t_end and float(old.get("t_end", s.t_end)) > s.t_end:
        raise InputError(f"--t-end = {s.t_end:g} s is before the checkpoint's time t = {t:.4g} s: a resume "
                         "continues a run, it cannot shorten it")


def _result(tank: Any, solver: Any, acc: _Accum, s: SphSettings, cfg: Any, panel: Panel, hw: float, status: str,
            wall: float, wall_before: float, steps_before: int, loads: _Loads | None) -> SphResult:
    """The run's result: the averaged cell forces, the series and the summary (what a run folder holds)."""
    g = -tank.phys.gravity[2]
    n_main = s.cells
    ncell = 4 * n_main * n_main
    if not acc.flow or acc.flow[-1][0] != solver.t:
        acc.flow.append((solver.t, *solver.flow()))  # the state at the end, whatever the series interval
    avg = acc.average()
    cf_settings = {**s.to_dict(), "hw": hw, "hw_particles": tank.hw_particles,
                   "arch": cfg.arch, "precision": cfg.precision, "averaged_from": s.t_avg_start,
                   "averaged_to": solver.t, "status": status}
    cf_particles = cell_forces(tank.bins, avg, panel, n_main, s.x0, cf_settings)
    cf = cf_particles
    pmean = None
    moment = None
    if loads is not None:
        pmean = loads.average.mean()
        moment = fluid_moment_now(solver)
        cf = loads.probes.cell_forces(pmean, loads.factor, panel, n_main, s.x0, cf_settings)
    series = np.array(acc.rows) if acc.rows else np.zeros((0, 4 + 3 * ncell))
    header = ["t", "fx", "fy", "fz"] + [f"c{i}_{a}" for i in range(ncell) for a in ("fx", "fy", "fz")]
    steps = solver.nstep - steps_before
    flow = np.array(acc.flow) if acc.flow else np.zeros((0, 3))
    in_window = flow[flow[:, 0] >= s.t_avg_start] if len(flow) else flow
    peak = float(in_window[:, 2].max()) if len(in_window) else None
    limit = SPURIOUS_SPEED * math.sqrt(g * tank.hw_particles)
    summary = SphSummary(**{
        "version": __version__, "status": status, "particles": tank.parts.n, "fluid": tank.n_fluid,
        "wall": tank.n_wall, "panel": tank.n_panel, "panel_layers": tank.panel_layers, "bins": tank.bins.size,
        "floor_bins": tank.n_floor_bins, "loads": s.loads, "probe_points": loads.probes.size if loads else 0,
        "probe_samples": loads.average.samples if loads else 0, "traction_factor": loads.factor if loads else 1.0,
        "fluid_moment": moment,
        "steps": solver.nstep, "steps_this_run": steps,
        "physical_time": solver.t,
        "wall_time": wall_before + wall, "wall_time_this_run": wall,
        "particle_steps_per_s": tank.parts.n * steps / wall if wall > 0 else math.nan,
        "bytes_per_particle": solver.nbytes / tank.parts.n, "runaway": solver.runaway,
        "arch": cfg.arch, "precision": cfg.precision, "hw": hw, "hw_particles": tank.hw_particles,
        "panel_shift": tank.panel_shift, "c0": tank.phys.c0, "hs": tank.phys.hs, "nu": tank.phys.nu,
        "mass": tank.phys.mass,
        "averaged_from": s.t_avg_start,
        "averaged_to": solver.t, "converged_at": acc.converged_at if math.isfinite(acc.converged_at) else None,
        "convergence": [list(c) for c in acc.changes], "total_force": cf.total().tolist(),
        "total_force_particles": cf_particles.total().tolist(),
        "fluid_kinetic_energy": float(flow[-1, 1]) if len(flow) else None,
        "fluid_max_speed": float(flow[-1, 2]) if len(flow) else None,
        "fluid_max_speed_in_window": peak,
        "spurious_flow_limit": limit, "spurious_flow": bool(peak is not None and peak > limit),
        "settings": s.to_dict(),
    })
    return SphResult(cf, avg, tank.bins, series, header, summary, flow,
                     loads.probes if loads else None, pmean, loads.factor if loads else 1.0)


def run_tank(panel: Panel, hw: float, settings: SphSettings | None = None, rho0: float = 1000.0, g: float = 9.81,
             out: str | Path | None = None, quiet: bool = False, resume: str | Path | None = None,
             stop_after_steps: int | None = None) -> SphResult:
    """Run the validation tank for ``panel`` and water height ``hw`` (m above the shield base).

    ``out``: folder for the outputs and checkpoints; ``resume``: a folder (or
    checkpoint file) to continue from; ``stop_after_steps``: write a checkpoint
    and raise :class:`~hyparshield.errors.Interrupted` after that many steps (as a kill would).
    Bad input raises ``ValueError`` before Taichi starts. The time loop is
    :func:`~hyparshield.fluid.sph.loop.drive.drive`.
    """
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver import _ti

    s = settings or SphSettings()
    tank = build_tank(panel, hw, s, rho0, g)  # validates the case first
    _ti.check_arch(s.arch)
    cfg = _ti.ensure_init(s.arch, s.precision, s.threads)
    from hyparshield.fluid.sph.solver.wcsph import Solver

    out = Path(out) if out is not None else None
    solver = Solver(tank.parts, tank.phys, tank.bins.size)
    acc = _Accum(tank.bins.size, 4 * s.cells * s.cells, s)
    forces = _ForceRecorder(acc, s.force_every, tank.bins.cell_sum(s.cells))
    loads = None
    recorders: list[Any] = [forces]
    if s.loads == "pressure":
        where = (s.x0[0], s.x0[1], s.x0[2] + tank.panel_shift)  # the shield in the particles' frame
        loads = _Loads(shield_probes(panel, where, 0.5 * s.dp), s.t_avg_start, s.probe_every, s.coefh, s.hs)
        recorders.append(_PressureRecorder(loads))
    if s.vtk_every and out is not None:
        recorders.append(_VtkRecorder(out, s.vtk_every, solver))
    meta = _meta(s, tank.parts.n, panel, hw)
    checks = Checkpoints((out / CHECKPOINT_NAME) if out is not None else None, meta,
                         {"t_end": s.t_end, "t_avg_start": s.t_avg_start}, s.checkpoint_every)
    before = None
    if resume is not None:
        before = resume_from(resume, solver, checks, recorders, lambda old, t: _check_resume_window(old, t, s))
    if out is not None and resume is None:
        set_aside_previous_run(out, RUN_OUTPUTS, quiet)
    if s.vtk_every and out is not None and solver.nstep == 0:
        _vtk(out, solver, 0)

    def step(sol: Any) -> None:
        sol.step(s.settle_damping * (1.0 - sol.t / s.settle_time) if sol.t < s.settle_time else 0.0)

    run = drive(solver, s.t_end, step, recorders, checks, before, quiet, "SPH", stop_after_steps,
                str(out) if out is not None else None)
    if loads is not None:
        loads.sample(solver.t, _pressure_at(solver), force=True)  # the window's end
    result = _result(tank, solver, acc, s, cfg, panel, hw, run.status, run.wall, run.before.wall, run.before.steps,
                     loads)
    if out is not None:
        write_outputs(out, result)
        checks.save(solver, recorders, run.before.wall + run.wall)
        from hyparshield import _rundir

        _rundir.discard_aside(out)
    return result


class _ForceRecorder:
    """The panel particles' forces every ``every`` steps into the averages, the series and the convergence
    monitor of :class:`_Accum`, with the fluid's motion beside each series row; ends the run once converged."""

    def __init__(self, acc: _Accum, every: int, to_cells: Any) -> None:
        self.acc, self.every, self.to_cells = acc, every, to_cells

    def sample(self, solver: Any) -> bool:
        if solver.nstep % self.every:
            return False
        fb = solver.panel_forces()
        nrows = len(self.acc.rows)
        self.acc.sample(solver.t, fb, self.to_cells(fb))
        if len(self.acc.rows) > nrows:
            self.acc.flow.append((solver.t, *solver.flow()))
        return self.acc.check(solver.t, self.to_cells)

    def state(self) -> dict[str, Any]:
        return self.acc.state()

    def load(self, a: dict[str, Any]) -> None:
        self.acc.load(a)

    def save(self, out: Path) -> None:
        """Nothing of its own: :func:`write_outputs` writes the averages and the series."""


def _pressure_at(solver: Any) -> Any:
    """The shield points' pressure (Pa) by the MLS fit on the solver's device (``Solver.mls_pressures``: the
    numpy fit's rules, 6.8x faster at the validation tank's 28,480 points at dp = 0.1 m)."""
    return lambda pts: solver.mls_pressures(pts, DRY, MIN_FIT)


class _PressureRecorder:
    """The pressure on the shield's points in the window
    (:class:`~hyparshield.fluid.sph.loads.probes.PressureLoads`)."""

    def __init__(self, loads: _Loads) -> None:
        self.loads = loads

    def sample(self, solver: Any) -> bool:
        self.loads.sample(solver.t, _pressure_at(solver))
        return False

    def state(self) -> dict[str, Any]:
        return self.loads.average.state()

    def load(self, a: dict[str, Any]) -> None:
        if "p_sum" in a:
            self.loads.average.load(a)

    def save(self, out: Path) -> None:
        """Nothing of its own: :func:`write_outputs` writes shield_pressure.npz."""


class _VtkRecorder:
    """A VTK snapshot of the particles every ``every`` s of physical time into ``out``/vtk/."""

    def __init__(self, out: Path, every: float, solver: Any) -> None:
        self.out, self.every, self.solver = out, every, solver
        self.next = self._after(solver.t)

    def _after(self, t: float) -> float:
        return (math.floor(t / self.every) + 1) * self.every

    def sample(self, solver: Any) -> bool:
        if solver.t >= self.next:
            _vtk(self.out, solver, round(self.next / self.every))
            self.next += self.every
        return False

    def state(self) -> dict[str, Any]:
        return {}

    def load(self, a: dict[str, Any]) -> None:
        self.next = self._after(self.solver.t)

    def save(self, out: Path) -> None:
        """Nothing at the end: the snapshots are written as the run goes."""


def spurious_flow_warning(summary: dict[str, Any]) -> str | None:
    """The warning for a run flagged ``spurious_flow`` in its summary dict (summary.json, or
    :meth:`SphSummary.to_dict`; None for a calm run)."""
    if not summary.get("spurious_flow"):
        return None
    hint = ("; for water at rest set scheme = \"symplectic\" in [sph], or verlet_steps = 200 if it was lowered "
            "(the Verlet scheme's Euler steps feed the noise), or use --settle 1 --until-converged 0.002 to end the "
            "run before it grows")
    if float(summary.get("settings", {}).get("delta", 0.0)) > 0:
        hint = "; delta-SPH makes water at rest less stable under the Verlet scheme: try delta = 0" + hint
    return (f"the fluid reached {summary['fluid_max_speed_in_window']:.3g} m/s in the averaging window (limit "
            f"{summary['spurious_flow_limit']:.3g} m/s): the SPH run went unstable{hint}")


#: the files a finished run leaves in its folder (summary.json, written last, says it finished)
RUN_OUTPUTS = ("summary.json", "cell_forces.csv", "cell_forces.meta.json", "forces_timeseries.csv",
               "fluid_timeseries.csv", "panel_bins.npz", "shield_pressure.npz")


def write_outputs(out: str | Path, r: SphResult) -> None:
    """Write cell_forces.csv, forces_timeseries.csv, fluid_timeseries.csv (t, fluid kinetic energy in J,
    largest fluid speed in m/s: a tank at rest should stay near zero), panel_bins.npz and summary.json."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    r.cell_forces.save(out / "cell_forces.csv")
    lines = [",".join(r.series_header)] + [",".join(repr(float(v)) for v in row) for row in r.series]
    write_text_atomic(out / "forces_timeseries.csv", "\n".join(lines) + "\n")
    lines = ["t,kinetic_energy,max_speed"] + [",".join(repr(float(v)) for v in row) for row in r.flow]
    write_text_atomic(out / "fluid_timeseries.csv", "\n".join(lines) + "\n")
    with atomic_path(out / "panel_bins.npz") as tmp, open(tmp, "wb") as fh:
        np.savez(fh, **r.bins.arrays(), force=r.bin_force)
    if r.probes is not None and r.probe_pressure is not None:
        with atomic_path(out / "shield_pressure.npz") as tmp, open(tmp, "wb") as fh:
            np.savez(fh, **r.probes.arrays(r.probe_pressure, r.traction_factor))
    write_text_atomic(out / "summary.json", json.dumps(r.summary.to_dict(), indent=1))


def cell_forces_from_run(out: str | Path, panel: Panel, n: int) -> CellForces:
    """CellForces for any n from a finished run folder (its cell_forces.csv, and shield_pressure.npz where the run's
    loads were "pressure", else panel_bins.npz)."""
    from hyparshield.cells import load_cell_forces

    out = Path(out)
    base = load_cell_forces(out / "cell_forces.csv")
    base.check_panel(panel)
    keep = {k: v for k, v in base.settings.items() if k != "cells"}
    if base.settings.get("loads", "particles") == "pressure":
        with np.load(out / "shield_pressure.npz") as z:
            pts = ShieldProbes(z["pos"], z["area"], BinMap.from_arrays(z))
            return pts.cell_forces(z["pressure"], float(z["factor"]), panel, n, base.x0, keep)
    with np.load(out / "panel_bins.npz") as z:
        bins = BinMap.from_arrays(z)
        force = z["force"]
    return cell_forces(bins, force, panel, n, base.x0, keep)


def _vtk(out: Path, solver: Any, k: int) -> None:
    from hyparshield.fluid.sph.loop.vtk import write_collection, write_particles

    write_particles(out / "vtk" / f"particles_{k:05d}.vtu", solver.particles(), solver.t)
    write_collection(out / "vtk")
