"""The pressure loads (fluid/sph/probes.py): the shield's points and their quadrature, the moving-least-squares
pressure, the lattice's traction factor, the running mean, and the tank's loads against the exact
hydrostatic cell forces (METHOD §2.4) next to the boundary particles' sums (METHOD §4.2)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hyparshield.errors import InputError
from hyparshield.fluid.exact import exact_cell_forces
from hyparshield.fluid.sph.loads.forces import cell_forces
from hyparshield.fluid.sph.loads.probes import ProbeAverage, fluid_moment, lattice_moment, mls_pressure, shield_probes
from hyparshield.fluid.sph.settings import SphSettings
from hyparshield.geometry import Panel
from test_sph import SMALL, _small_settings  # the small tank (pytest puts tests/ on the path)

VALIDATION = Panel(b1=4.0, b2=4.0, c=4.0, r=1.92, h=3.0, tpv=0.089, tpe=0.089)


def test_lattice_moment_is_the_kernel_gradients_first_moment():
    """M = −Σ V x² F over the lattice: below 1 at coefh = 0.8 (the SPH pressure at rest is ρg·depth/M there),
    about 1 at DualSPHysics' 0.866, and it tends to 1 as the kernel spans more neighbours. The values are
    this lattice sum's own (no published value); the tank test below measures what they mean."""
    m08, m0866 = lattice_moment(0.8), lattice_moment(0.866025)
    assert m08 == pytest.approx(0.98934, abs=2e-5)
    assert m0866 == pytest.approx(1.00062, abs=2e-5)
    assert abs(lattice_moment(1.5) - 1.0) < 1e-3
    # the same sum by brute force with the numpy kernel's finite-difference gradient
    from hyparshield.fluid.sph.solver.kernels import w_numpy

    hs = 0.8 * math.sqrt(3.0)
    ax = np.arange(-4, 5, dtype=float)
    g = np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), -1).reshape(-1, 3)
    r = np.linalg.norm(g, axis=1)
    e = 1e-6
    dw = (w_numpy(r + e, hs) - w_numpy(np.clip(r - e, 0, None), hs)) / (2 * e)
    m = r > 0
    assert -(g[m, 0] ** 2 / r[m] * dw[m]).sum() == pytest.approx(m08, rel=1e-6)


def test_the_fluid_moment_is_the_lattices_and_stays_so_when_jittered():
    """fluid_moment on the core of a 24³ block (its outer 2hs given as boundary) is lattice_moment exactly; with
    the particles moved by random offsets of 0.02 to 0.3 dp it stays within 0.5 % of it (measured −0.05 to
    +0.49 %; not toward 1)."""
    dp, hs = 0.1, 0.8 * math.sqrt(3.0) * 0.1
    pos = _block(dp, 24)
    vol = np.full(len(pos), dp**3)
    core = np.all((pos > 2 * hs + 0.05) & (pos < 2.4 - 2 * hs - 0.05), axis=1)
    m = lattice_moment(0.8)
    assert fluid_moment(pos, vol, pos[~core], hs) == pytest.approx(m, rel=1e-9)
    rng = np.random.default_rng(1)
    for a in (0.02, 0.1, 0.3):
        p = pos + rng.normal(0.0, a * dp, pos.shape)
        assert fluid_moment(p, vol, p[~core], hs) == pytest.approx(m, rel=6e-3)
    assert math.isnan(fluid_moment(pos[:0], vol[:0], pos, hs))


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_the_points_integrate_the_exact_pressure_to_the_exact_cell_forces(n):
    """The points' area vectors and shares: the hydrostatic pressure at the points, as forces p·A, made into
    n × n cells gives the exact cell forces (true area vector, waterline resolved) within the midpoint
    rule's error, and the same direction into the panel."""
    x0 = (0.5, 0.0, 0.0)
    hw = 7.4
    pr = shield_probes(VALIDATION, x0, 0.05)
    zw = x0[2] + VALIDATION.tpe * math.cos(VALIDATION.theta_star) + hw
    p = 1000.0 * 9.81 * np.clip(zw - pr.pos[:, 2], 0.0, None)
    got = np.asarray(cell_forces(pr.bins, pr.forces(p, 1.0), VALIDATION, n, x0, {}).force)
    ex = np.asarray(exact_cell_forces(VALIDATION, hw, n, x0=x0).force)
    np.testing.assert_allclose(got.sum(axis=0)[[0, 2]], ex.sum(axis=0)[[0, 2]], rtol=2e-4)
    wet = np.linalg.norm(ex, axis=1) > 0.05 * np.linalg.norm(ex, axis=1).max()
    rel = np.linalg.norm(got - ex, axis=1)[wet] / np.linalg.norm(ex, axis=1)[wet]
    assert rel.max() < 0.01
    assert pr.size == sum(m1 * m2 for m1, m2 in [(80, 89)] * 4)  # 4 m / 0.05 and k = 4.437 m / 0.05, rounded up


def _block(dp: float = 0.1, size: int = 12) -> np.ndarray:
    ax = (np.arange(size) + 0.5) * dp
    return np.stack(np.meshgrid(ax, ax, ax, indexing="ij"), -1).reshape(-1, 3)


def test_mls_pressure_is_exact_for_a_linear_field_on_a_face_where_shepard_is_not():
    """On the face of a block of particles (half the kernel outside), the linear fit gives a linear pressure
    field exactly; the Shepard average gives the field half a kernel into the block."""
    dp, hs = 0.1, 0.8 * math.sqrt(3.0) * 0.1
    pos = _block(dp)
    press = 5e4 + 9810.0 * (1.2 - pos[:, 2]) + 300.0 * pos[:, 0]
    vol = np.full(len(pos), dp**3)
    pts = np.array([[0.6, 0.6, 0.0], [0.0, 0.6, 0.6], [0.6, 0.0, 0.4], [0.6, 0.6, 0.6]])  # three faces, inside
    exact = 5e4 + 9810.0 * (1.2 - pts[:, 2]) + 300.0 * pts[:, 0]
    np.testing.assert_allclose(mls_pressure(pts, pos, press, vol, hs), exact, rtol=1e-9)
    from hyparshield.fluid.sph.solver.kernels import w_numpy as w

    d = np.linalg.norm(pos - pts[0], axis=1)
    shepard = (w(d, hs) * press).sum() / w(d, hs).sum()
    assert exact[0] - shepard > 0.2 * 9810.0 * hs  # the pressure a quarter of hs (0.26 hs) into the block


def test_mls_pressure_is_zero_where_dry_and_never_negative():
    """Above the water (no particle within 2 hs) the pressure is 0; just above the free surface the fit would
    extrapolate a suction and is held at 0; few particles in reach fall back to their Shepard average."""
    dp, hs = 0.1, 0.8 * math.sqrt(3.0) * 0.1
    pos = _block(dp)
    press = 9810.0 * (1.2 - pos[:, 2])
    vol = np.full(len(pos), dp**3)
    got = mls_pressure(np.array([[0.6, 0.6, 2.0], [0.6, 0.6, 1.25], [0.6, 0.6, 1.1]]), pos, press, vol, hs)
    assert got[0] == 0.0
    assert got[1] == 0.0  # the fit gives −490 Pa there
    assert got[2] == pytest.approx(9810.0 * 0.1, rel=1e-6)
    one = mls_pressure(np.array([[0.0, 0.0, 0.0]]), pos[:3], np.array([1.0, 2.0, 3.0]), vol[:3], hs)
    # three particles: their Shepard average Σ pj Vj W / Σ Vj W, computed here (1.1496; measured equal to
    # round-off): the nearest particle's 1, the plain mean 2 or a kernel of 1.1 hs (1.2020) all fail
    from hyparshield.fluid.sph.solver.kernels import w_numpy as w

    wj = w(np.linalg.norm(pos[:3], axis=1), hs)
    assert one[0] == pytest.approx((wj * [1.0, 2.0, 3.0]).sum() / wj.sum(), rel=1e-12)
    assert mls_pressure(np.zeros((0, 3)), pos, press, vol, hs).shape == (0,)


def test_probe_average_weighs_time_and_survives_a_checkpoint():
    """Each sample weighs the time since the one before it in the window; a sample is due every ``every``
    s from the window's start; state() and load() give the same mean after more samples."""
    a = ProbeAverage(2, t_start=1.0, every=0.5)
    assert not a.due(0.9) and a.due(1.0)
    a.add(1.0, np.array([9.0, 9.0]))  # at the window's start: no weight
    assert not a.due(1.2) and a.due(1.5)
    a.add(1.5, np.array([1.0, 2.0]))
    a.add(2.5, np.array([4.0, 5.0]))
    np.testing.assert_allclose(a.mean(), [(0.5 * 1 + 1.0 * 4) / 1.5, (0.5 * 2 + 1.0 * 5) / 1.5])
    b = ProbeAverage(2, t_start=1.0, every=0.5)
    b.load(a.state())
    for x in (a, b):
        x.add(3.0, np.array([0.0, 1.0]))
    np.testing.assert_array_equal(a.mean(), b.mean())
    assert b.samples == 4


@pytest.mark.parametrize("kw, match", [({"loads": "bins"}, "loads = 'bins' is unknown; allowed: pressure, "
                                                           "particles"),
                                        ({"probe_every": 0.0}, "probe_every"),
                                        ({"probe_every": 20.0}, "probe_every")])
def test_bad_loads_settings_name_the_field(kw, match):
    with pytest.raises(InputError, match=match):
        SphSettings(**kw)


def test_the_tank_start_gives_the_exact_loads_by_pressure_but_not_by_particles(ti_cfg):
    """The tank at its start holds the exact hydrostatic pressure on its particles. Integrated over the shield
    (factor 1: the particles have not yet settled to ρg·depth/M) that gives the exact cell forces within 0.3 %
    in total (0.01 % measured) and 4 % per cell (2.8 %) on the small validation panel at dp = 0.05 m (4 particles
    across a cell); the boundary particles' sums miss the total by 10 % (z) and single cells by 70 %."""
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver.wcsph import Solver

    s = _small_settings()
    t = build_tank(SMALL, 0.6, s)
    solver = Solver(t.parts, t.phys, t.bins.size)
    solver.step()
    pr = shield_probes(SMALL, (s.x0[0], s.x0[1], s.x0[2] + t.panel_shift), 0.5 * s.dp)
    p = mls_pressure(pr.pos, *solver.fluid_state(), s.hs)
    ex = np.asarray(exact_cell_forces(SMALL, t.hw_particles, 2, x0=s.x0).force)
    got = np.asarray(cell_forces(pr.bins, pr.forces(p, 1.0), SMALL, 2, s.x0, {}).force)
    part = np.asarray(t.bins.to_cells(solver.panel_forces(), 2))
    rel = np.linalg.norm(got - ex, axis=1) / np.linalg.norm(ex, axis=1)
    rel_part = np.linalg.norm(part - ex, axis=1) / np.linalg.norm(ex, axis=1)
    print("pressure: total", got.sum(0) / ex.sum(0), "cell", rel.max(), "| particles:", part.sum(0) / ex.sum(0),
          rel_part.max())
    np.testing.assert_allclose(got.sum(axis=0)[[0, 2]], ex.sum(axis=0)[[0, 2]], rtol=3e-3)
    assert rel.max() < 0.04
    assert rel_part.max() > 0.3 and abs(part.sum(0)[2] / ex.sum(0)[2] - 1) > 0.05


def test_the_device_fit_is_the_numpy_fit(ti_cfg):
    """Solver.mls_pressures (the MLS fit on the solver's cell list, which the tank's pressure loads use since 0.17.3)
    against mls_pressure (numpy and a k-d tree) on the small tank after 20 steps, at the shield's points and at
    random points above the water, at its surface and inside it: the same pressures to 1e-10 of the largest (the
    shield's points to 1e-13: 8.5e-15 measured at the validation tank's 28,480; a random point near the free surface,
    whose fit is ill-conditioned, came to 1.05e-12), the same dry points. After a resume (set_state) the particles are
    sorted first."""
    from hyparshield.fluid.sph.loads.probes import DRY, MIN_FIT
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver.wcsph import Solver

    s = _small_settings()
    t = build_tank(SMALL, 0.6, s)
    solver = Solver(t.parts, t.phys, t.bins.size)
    for _ in range(20):
        solver.step()
    pr = shield_probes(SMALL, (s.x0[0], s.x0[1], s.x0[2] + t.panel_shift), 0.5 * s.dp)
    rng = np.random.default_rng(3)
    lo, hi = t.parts.pos.min(axis=0), t.parts.pos.max(axis=0)
    pts = np.concatenate([pr.pos, lo + rng.random((400, 3)) * (hi - lo)])
    ref = mls_pressure(pts, *solver.fluid_state(), s.hs)
    got = solver.mls_pressures(pts, DRY, MIN_FIT)
    assert (ref == 0).sum() > 20 and (ref > 0).sum() > 1000  # dry points above the water, and wet ones
    np.testing.assert_array_equal(got == 0, ref == 0)
    n = pr.size
    np.testing.assert_allclose(got[:n], ref[:n], rtol=0, atol=1e-13 * ref.max())
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-10 * ref.max())
    state = solver.get_state()
    again = Solver(t.parts, t.phys, t.bins.size)
    again.set_state(state)
    np.testing.assert_allclose(again.mls_pressures(pts, DRY, MIN_FIT), ref, rtol=0, atol=1e-10 * ref.max())


def test_a_settled_tank_loads_the_shield_within_a_percent_by_pressure(ti_cfg, tmp_path):
    """The small tank run to 0.4 s (settling ramp 0.1 s, averaged over the last 0.2 s) at dp = 0.05 m: the
    pressure loads' totals within 1 % of the exact hydrostatic forces (+0.7 % and +0.4 % in x and z measured;
    +0.3 % at dp = 0.025 m), the particles' sums (kept in the summary) 2 % and 8 % low; the run folder gives
    the same cells for any n; loads = "particles" gives the sums."""
    import json

    from hyparshield.fluid.sph.tank.run import cell_forces_from_run, run_tank

    s = _small_settings(t_end=0.4, window=0.2, settle_time=0.1, series_every=0.01, probe_every=0.01)
    r = run_tank(SMALL, 0.6, s, out=tmp_path / "p", quiet=True)
    ex = np.asarray(exact_cell_forces(SMALL, r.summary.hw_particles, 2, x0=s.x0).force).sum(axis=0)
    tot = r.cell_forces.total()
    part = np.asarray(r.summary.total_force_particles)
    print("pressure", tot / ex, "particles", part / ex, "samples", r.summary.probe_samples)
    np.testing.assert_allclose(tot[[0, 2]], ex[[0, 2]], rtol=1e-2)
    assert abs(part[2] / ex[2] - 1.0) > 0.04  # the sums: 8 % low in z
    assert r.summary.probe_samples == 21 and r.summary.traction_factor == pytest.approx(lattice_moment(0.8))
    assert r.summary.fluid_moment == pytest.approx(lattice_moment(0.8), rel=5e-3)  # the tank kept its lattice
    sm = json.loads((tmp_path / "p" / "summary.json").read_text())
    assert sm["loads"] == "pressure" and sm["probe_points"] > 0
    for n in (2, 3):
        np.testing.assert_allclose(cell_forces_from_run(tmp_path / "p", SMALL, n).force, r.cells_for(SMALL, n).force)
    np.testing.assert_allclose(cell_forces_from_run(tmp_path / "p", SMALL, 2).force, r.cell_forces.force)
    q = run_tank(SMALL, 0.6, s.with_(loads="particles", t_end=0.02, window=0.01, settle_time=0.0),
                 out=tmp_path / "q", quiet=True)
    np.testing.assert_allclose(q.cell_forces.force, q.bins.to_cells(q.bin_force, 2))
    assert not (tmp_path / "q" / "shield_pressure.npz").exists() and q.summary.probe_points == 0
    np.testing.assert_allclose(cell_forces_from_run(tmp_path / "q", SMALL, 2).force, q.cell_forces.force)


def test_a_run_resumed_inside_the_window_gives_the_same_pressure_loads(ti_cfg, tmp_path):
    """Cut three quarters of the way through (the window half over, pressure samples on both sides of the cut),
    resumed from the checkpoint: the same samples and, on the CPU, bitwise the same cell forces."""
    from hyparshield.fluid.sph.tank.run import SphInterrupted, run_tank

    s = _small_settings(probe_every=0.0005)
    full = run_tank(SMALL, 0.6, s, out=tmp_path / "full", quiet=True)
    with pytest.raises(SphInterrupted):
        run_tank(SMALL, 0.6, s, out=tmp_path / "cut", quiet=True, stop_after_steps=3 * full.summary.steps // 4)
    resumed = run_tank(SMALL, 0.6, s, out=tmp_path / "cut", quiet=True, resume=tmp_path / "cut")
    assert full.summary.probe_samples >= 8 and resumed.summary.probe_samples == full.summary.probe_samples
    if s.arch == "cpu":
        np.testing.assert_array_equal(resumed.cell_forces.force, full.cell_forces.force)
    else:
        np.testing.assert_allclose(resumed.cell_forces.force, full.cell_forces.force, rtol=1e-4)
