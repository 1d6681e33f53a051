"""SPH solver (METHOD §4.1–§4.3): kernel, hydrostatics, dam break, conservation, tank, resume, bad input.

One Taichi initialisation is shared by the whole file (ti.init is per process).
The arch comes from HYPARSHIELD_TEST_SPH_ARCH (default cpu); the GPU script
benchmarks/gpu_check.sh runs this file again with it set to cuda.
"""

from __future__ import annotations

import json
import math
import os

import numpy as np
import pytest

from hyparshield.app.verification import cases_sph
from hyparshield.fluid.sph.settings import SphSettings, parse_sph
from hyparshield.geometry import Panel

ARCH = os.environ.get("HYPARSHIELD_TEST_SPH_ARCH", "cpu")
SMALL = Panel(b1=0.4, b2=0.4, c=0.4, r=0.192, h=0.3, tpv=0.0089, tpe=0.0089)  # validation panel / 10
SMALL_BOX = (1.0, None, 1.0)


def _arch_param(arch: str) -> None:
    from hyparshield.fluid.sph.solver import _ti

    if arch == "cuda" and not _ti.cuda_available():
        pytest.skip("no CUDA device visible to Taichi")
    if arch != ARCH:
        pytest.skip(f"this process runs Taichi on {ARCH}; set HYPARSHIELD_TEST_SPH_ARCH={arch} (ti.init is global)")


def _solver(parts, s: SphSettings, g: float, hswl: float, nbins: int = 0):
    from dataclasses import replace

    from hyparshield.fluid.sph.setups.lattice import physics_from
    from hyparshield.fluid.sph.solver.wcsph import Solver

    return Solver(parts, replace(physics_from(s, 1000.0, 9.81, hswl), gravity=(0.0, 0.0, -g)), nbins)


# ---- kernel -------------------------------------------------------------------
def test_wendland_normalisation_and_gradient(ti_cfg):
    from hyparshield.fluid.sph.solver.kernels import evaluate, w_numpy

    hs = 0.15
    # ∫ W dV = 4π ∫ W(r) r² dr = 1 (Gauss–Legendre on [0, 2hs] of the Taichi kernel)
    x, w = np.polynomial.legendre.leggauss(40)
    r = hs * (x + 1.0)
    wk, _ = evaluate(np.stack([r, 0 * r, 0 * r], axis=1), hs)
    assert 4 * math.pi * np.sum(w * hs * wk * r**2) == pytest.approx(1.0, rel=1e-5)
    np.testing.assert_allclose(wk, w_numpy(r, hs), rtol=1e-5, atol=1e-6 * wk.max())
    # gradient against central differences of W, at random offsets inside the support
    rng = np.random.default_rng(1)
    dr = rng.uniform(-1.9 * hs / math.sqrt(3), 1.9 * hs / math.sqrt(3), (50, 3))
    _, grad = evaluate(dr, hs)
    eps = 1e-6
    fd = np.stack([(w_numpy(np.linalg.norm(dr + eps * e, axis=1), hs)
                    - w_numpy(np.linalg.norm(dr - eps * e, axis=1), hs)) / (2 * eps) for e in np.eye(3)], axis=1)
    np.testing.assert_allclose(grad, fd, rtol=2e-3, atol=1e-3 * np.abs(fd).max())
    # beyond the support the kernel vanishes
    w_out, g_out = evaluate(np.array([[2.01 * hs, 0, 0]]), hs)
    assert w_out[0] == 0 and not g_out.any()


def test_cell_sort_is_a_stable_sort_by_cell(ti_cfg):
    """The counting sort puts the particles in the order of numpy's stable argsort of their cell keys
    (boundary keys before fluid keys), from a shuffled start; on the CPU exactly that order (the ground
    of the bitwise reproducibility), on CUDA the same particles in each cell."""
    from hyparshield.fluid.sph.setups.lattice import physics_from, water_box
    from hyparshield.fluid.sph.solver.wcsph import ParticleSet, Solver

    s = SphSettings(dp=0.05, t_end=1.0, window=0.5)
    base = water_box((0.6, 0.3, 0.5), (0.3, 0.3, 0.4), s)
    perm = np.random.default_rng(3).permutation(base.n)
    parts = ParticleSet(base.pos[perm], base.vel[perm], base.rho[perm], base.code[perm], base.lo, base.hi)
    solver = Solver(parts, physics_from(s, 1000.0, 9.81, 0.4))
    before = solver.get_state()
    solver.sort()
    keys = solver.cells.hashes.to_numpy()
    after = solver.get_state()
    st = solver.cells.starts.to_numpy()
    assert np.array_equal(np.sort(keys), np.repeat(np.arange(len(st) - 1), np.diff(st)))
    if ti_cfg.arch == "cpu":
        order = np.argsort(keys, kind="stable")
        assert np.array_equal(after["idp"], before["idp"][order])
        assert np.array_equal(after["posp"], before["posp"][order])
    else:
        assert np.array_equal(np.sort(after["idp"]), np.sort(before["idp"]))


# ---- still water -------------------------------------------------------------------
@pytest.mark.parametrize("arch", ["cpu", "cuda"])
def test_still_water_column_is_hydrostatic(ti_cfg, arch):
    _arch_param(arch)
    from hyparshield.fluid.sph.setups.lattice import water_box
    from hyparshield.fluid.sph.solver.neighbours import FLUID

    s = SphSettings(dp=0.04, t_end=1.0, window=0.5)
    size, fluid = (0.4, 0.24, 0.6), (0.4, 0.24, 0.48)
    parts = water_box(size, fluid, s)
    solver = _solver(parts, s, 9.81, 0.48)
    while solver.t < 0.15:
        solver.step()
    p = solver.particles()
    f = p["code"] == FLUID
    z, press, pos = p["pos"][f, 2], p["press"][f], p["pos"][f]
    assert solver.runaway == 0 and f.sum() == parts.n_fluid
    # no fluid particle has crossed a wall face
    assert pos[:, 0].min() > 0 and pos[:, 0].max() < size[0] and pos[:, 1].min() > 0
    assert pos[:, 1].max() < size[1] and z.min() > 0
    # layer-mean pressure against ρ g (H − z), away from the surface (depth ≥ 25 % of H)
    H = 0.48
    layers = np.round((z - 0.02) / 0.04).astype(int)
    for k in np.unique(layers):
        sel = layers == k
        zk = z[sel].mean()
        if H - zk < 0.25 * H:
            continue
        exact = 1000.0 * 9.81 * (H - zk)
        assert press[sel].mean() == pytest.approx(exact, rel=0.04), f"layer at z = {zk:.3f} m"
    # the flow diagnostic: kinetic energy and largest speed of the fluid, against the particles
    ke, vmax = solver.flow()
    speed2 = (p["vel"][f] ** 2).sum(axis=1)
    assert ke == pytest.approx(0.5 * solver.phys.mass * speed2.sum(), rel=1e-5)
    assert vmax == pytest.approx(math.sqrt(speed2.max()), rel=1e-5)
    assert vmax < 0.05 * math.sqrt(9.81 * H)  # still water stays (nearly) still


# ---- dam break ----------------------------------------------------------------------
#: Martin & Moyce (1952), Phil. Trans. R. Soc. A 244, 312–324, Fig. 3, n² = 2, a = 2.25 in: front
#: position Z = x/a against T = t·sqrt(2g/a), as digitised in PySPH's examples/db_exp_data.py (written once, in
#: the verification registry)
MARTIN_MOYCE = np.array(cases_sph.MARTIN_MOYCE)


def test_dam_break_front_follows_martin_moyce(ti_cfg):
    """Published: Martin & Moyce (1952) Fig. 3, the verification registry's data and set-up (cases_sph), run here
    on the test's arch; the registry's cases bound the lead at 20 %, this test holds it to ±0.5 % of the data."""
    from hyparshield.app.verification.cases_sph import dam_break_fronts

    got, runaway = dam_break_fronts(ARCH)
    # A coarse column (a/dp = 8) in a 4-particle-wide slab against data digitised from a figure of an
    # experiment whose front lags an ideal dam break (its gate takes a finite time to open; walls and the bed
    # hold the water back), so an inviscid model leads it, and leads it more as it is refined. Measured with the
    # defaults (coefh 0.8, the laminar ν): positions +12.7, +16.5, +12.5, +9.7 %, front speed dZ/dT (free of
    # the early offset) +7.7 %; the same to 0.001 % with 1 or 2 threads and in f64, within 0.17 % with the
    # start moved by dp/250 (3 runs). The lead is held from both sides to ±0.5 % of the data, 3 × that spread
    # and below what a change of the scheme moves it: the artificial viscosity α ×2 +12, +15, +10, +8 %, speed
    # +5.0 %; coefh 0.866025 +12, +15, +11, +9 %, speed +6.4 %; ν = 0 (the default when the old ±20 % was
    # set) +15, +19, +16, +13 %, speed +11.8 % (refined to a/dp = 12 and 16 then, the speed's lead grew to +17
    # and +18.5 %). A solver that loses momentum fails: α ×10 (+8, +8, −1, −5 %, speed −14 %) passed the old
    # ±20 % on the positions and ±15 % on the speed.
    got = np.array(got)
    np.testing.assert_allclose(got / MARTIN_MOYCE[:, 1] - 1.0, [0.127, 0.165, 0.125, 0.097], atol=0.005)
    speed = lambda z: (z[-1] - z[0]) / (MARTIN_MOYCE[-1, 0] - MARTIN_MOYCE[0, 0])  # noqa: E731
    assert speed(got) / speed(MARTIN_MOYCE[:, 1]) - 1.0 == pytest.approx(0.077, abs=0.005)
    assert runaway == 0


# ---- the two interaction passes -------------------------------------------------------
def _random_state(seed: int, dp: float):
    """A disordered state no run would reach: fluid at random positions (a dense cluster included), random
    velocities and densities, walls of random density, a third of the wall particles in 5 force bins."""
    from hyparshield.fluid.sph.setups.lattice import box_walls
    from hyparshield.fluid.sph.solver.neighbours import FLUID, WALL
    from hyparshield.fluid.sph.solver.wcsph import ParticleSet

    rng = np.random.default_rng(seed)
    size = np.array([0.5, 0.3, 0.4])
    walls = box_walls(tuple(size), dp)
    fluid = np.concatenate([rng.uniform(0.0, 1.0, (2500, 3)) * size, rng.uniform(0.05, 0.15, (600, 3))])
    pos = np.concatenate([fluid, walls])
    vel = np.concatenate([rng.normal(0.0, 1.0, fluid.shape), np.zeros_like(walls)])
    rho = np.concatenate([rng.uniform(950.0, 1050.0, len(fluid)), rng.uniform(1000.0, 1040.0, len(walls))])
    wcode = np.where(rng.uniform(size=len(walls)) < 0.3, rng.integers(0, 5, len(walls)), WALL)
    code = np.concatenate([np.full(len(fluid), FLUID), wcode]).astype(np.int32)
    return ParticleSet(pos, vel, rho, code, pos.min(axis=0) - 2 * dp, pos.max(axis=0) + 2 * dp)


@pytest.mark.parametrize("ddt", ["molteni", "fourtakas"])
@pytest.mark.parametrize("state", ["dam break", "random"])
def test_pair_once_pass_matches_gather_pass(ti_cfg, state, ddt):
    """Each pair once (coloured cells, the CPU default) and each pair from both sides (the CUDA default)
    give the same dv/dt and dρ/dt, on a dam break in motion near walls and on a random disordered state
    (clusters, particles on cell faces, δ-SPH of either form and the near-boundary flag); and the pair-once pass, which
    writes to both particles of a pair from parallel threads, gives bitwise the same sums every time
    (a write conflict between units of one colour would show here as a run-to-run difference).

    cell_mode 1 only: cell_mode 2 unrolls 25 rows and takes over a minute to compile.
    """
    from dataclasses import replace

    from hyparshield.fluid.sph.setups.lattice import physics_from, water_box
    from hyparshield.fluid.sph.solver.wcsph import Solver

    s = SphSettings(dp=0.04, t_end=1.0, window=0.5, delta=0.1, ddt=ddt, cell_mode=1)
    phys = replace(physics_from(s, 1000.0, 9.81, 0.24), gravity=(0.0, 0.0, -9.81))
    if state == "dam break":
        parts = water_box((0.6, 0.2, 0.4), (0.24, 0.2, 0.24), s)
        once, both = Solver(parts, phys, symmetric=True), Solver(parts, phys, symmetric=False)
        for _ in range(30):
            once.step()
    else:
        parts = _random_state(3, s.dp)
        once, both = Solver(parts, phys, 5, symmetric=True), Solver(parts, phys, 5, symmetric=False)
        # the cluster gives particles more pairs than one batch of the pair-once pass holds, so the
        # batch is evaluated and emptied mid-scan there
        from scipy.spatial import cKDTree

        from hyparshield.fluid.sph.solver.symmetric import BATCH

        pairs = cKDTree(parts.pos).query_ball_point(parts.pos, 2 * phys.hs, return_length=True)
        assert pairs.max() > 2 * BATCH + 1
    state0 = once.get_state()
    both.set_state(state0)
    st1, st2 = once.interact(), both.interact()
    np.testing.assert_allclose(st1[:2], st2[:2], rtol=1e-5)
    assert st1[2] == st2[2]
    a1, a2 = once.particles(), both.particles()
    o1, o2 = np.argsort(a1["idp"]), np.argsort(a2["idp"])
    ace1, ace2 = a1["ace"][o1], a2["ace"][o2]
    # float32 round-off of sums over ~100 neighbours in another order, relative to each column's largest value
    err = np.abs(ace1 - ace2).max(axis=0) / np.abs(ace2).max(axis=0)
    print(f"{state}: pair-once vs gather, max error / max |value| per column:", err)
    assert err.max() < 5e-6
    if once.nbins:  # the force bins: sums of the same boundary particles' m·dv/dt
        f1, f2 = once.panel_forces(), both.panel_forces()
        np.testing.assert_allclose(f1, f2, rtol=0.0, atol=1e-5 * np.abs(f2).max())
    first = once.acerho.to_numpy()
    for _ in range(5):
        once.set_state(state0)
        once.interact()
        assert np.array_equal(once.acerho.to_numpy(), first)


@pytest.mark.parametrize("symmetric", [True, False])
def test_compute_graph_equals_launch_by_launch(ti_cfg, symmetric):
    """The sort and interaction run as one Taichi compute graph (the CPU default) or launch by launch
    (as on CUDA): ten steps of a dam break give bitwise the same state either way, for both passes."""
    from hyparshield.fluid.sph.setups.lattice import physics_from, water_box
    from hyparshield.fluid.sph.solver.launch import LaunchPlan
    from hyparshield.fluid.sph.solver.wcsph import Solver

    s = SphSettings(dp=0.04, t_end=1.0, window=0.5, delta=0.1)
    parts = water_box((0.6, 0.2, 0.4), (0.24, 0.2, 0.24), s)
    phys = physics_from(s, 1000.0, 9.81, 0.24)
    runs = []
    for graph in (True, False):
        sol = Solver(parts, phys, symmetric=symmetric, graph=graph)
        assert (sol.interact_plan.graph is not None) == graph
        for _ in range(10):
            sol.step()
        runs.append(sol.get_state())
    if ti_cfg.arch == "cpu":
        assert runs[0]["t"] == runs[1]["t"]
        for k in ("posp", "velrho", "velrhom1", "code", "idp"):
            assert np.array_equal(runs[0][k], runs[1][k]), k
    else:  # CUDA's scatter uses atomics: the order inside a cell, and so the round-off, varies run to run
        o0, o1 = np.argsort(runs[0]["idp"]), np.argsort(runs[1]["idp"])
        for k in ("posp", "velrho"):
            a, b = runs[0][k][o0], runs[1][k][o1]
            np.testing.assert_allclose(a, b, rtol=1e-4, atol=1e-5 * np.abs(b).max(), err_msg=k)
    with pytest.raises(ValueError, match="no sample value for nx"):
        LaunchPlan([(sol.interact_plan.steps[0][0], ("nx",))], {}, np.float32)


# ---- conservation --------------------------------------------------------------------
@pytest.mark.parametrize("scheme", ["verlet", "symplectic"])
def test_closed_box_without_gravity_conserves_mass_and_momentum(ti_cfg, scheme):
    from hyparshield.fluid.sph.setups.lattice import box_walls, lattice
    from hyparshield.fluid.sph.solver.neighbours import FLUID, WALL
    from hyparshield.fluid.sph.solver.wcsph import ParticleSet

    dp = 0.03
    s = SphSettings(dp=dp, t_end=1.0, window=0.5, scheme=scheme)
    # a free blob in the middle of a closed box and one in a corner against the walls; random
    # velocities, no gravity
    mid = lattice((0.12, 0.12, 0.12), (5, 5, 5), dp)
    corner = lattice((0.0, 0.0, 0.0), (3, 3, 3), dp)
    walls = box_walls((0.36, 0.36, 0.36), dp, lid=True)
    rng = np.random.default_rng(7)
    nf = len(mid) + len(corner)
    vel = np.zeros((nf + len(walls), 3))
    vel[:nf] = rng.normal(0, 0.05, (nf, 3))
    pos = np.concatenate([mid, corner, walls])
    code = np.concatenate([np.full(nf, FLUID), np.full(len(walls), WALL)]).astype(np.int32)
    parts = ParticleSet(pos, vel, np.full(len(pos), 1000.0), code, pos.min(0) - 0.1, pos.max(0) + 0.1)
    solver = _solver(parts, s, 0.0, 0.3)
    m = solver.phys.mass
    p0 = m * vel[: len(mid)].sum(axis=0)
    scale = m * np.abs(vel[: len(mid)]).sum()
    for _ in range(30):
        solver.step()
        p = solver.particles()
        # action = reaction: Σ m dv/dt over fluid and walls vanishes to round-off
        ace = m * p["ace"][:, :3]
        assert np.abs(ace.sum(axis=0)).max() <= 1e-5 * np.abs(ace).sum()
    f = p["code"] == FLUID
    assert f.sum() == nf and solver.runaway == 0  # mass: every particle (of fixed mass) kept
    free = p["idp"] < len(mid)
    assert p["pos"][free].min() > 0.06  # the free blob never touched a wall
    np.testing.assert_allclose(m * p["vel"][free].sum(axis=0), p0, atol=1e-5 * scale)


# ---- the tank, resume, outputs ---------------------------------------------------------
def _small_settings(**kw) -> SphSettings:
    base = dict(dp=0.05, cells=2, t_end=0.012, window=0.006, series_every=0.002, box=SMALL_BOX,
                x0=(0.1, 0.0, 0.0), arch=ARCH)
    return SphSettings(**{**base, **kw})


def test_tank_bins_cells_and_hydrostatic_start():
    """The tank is one lattice (GenCase's layout): no two particles closer than dp, the panel's particles
    behind the shield in a layer at least 2hs deep, the water in front; every bin's force splits over
    the cells with weights that add up to one, and every cell gets some."""
    from scipy.spatial import cKDTree

    from hyparshield.cells import QUADRANTS
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver.neighbours import FLUID
    from hyparshield.geometry import shield_points

    s = _small_settings()
    t = build_tank(SMALL, 0.6, s)
    assert t.panel_layers * s.dp >= 2 * s.hs  # the backing layer is at least the kernel support
    pos, code = t.parts.pos, t.parts.code
    dist, _ = cKDTree(pos).query(pos, k=2)
    assert dist[:, 1].min() == pytest.approx(s.dp, rel=1e-9)
    # against an independent dense sample of the shield: panel particles within the layer, water off it
    g = np.linspace(0.0, 1.0, 121)
    l1, l2 = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
    surf = np.concatenate([shield_points(SMALL, l1, l2, beta=b, side=sd, x0=s.x0) for sd, b in QUADRANTS])
    d_panel, _ = cKDTree(surf).query(pos[code >= 0])
    assert d_panel.max() <= (t.panel_layers + 1) * s.dp  # the layer, and the wedge behind a seam
    d_water, _ = cKDTree(pos[code >= 0]).query(pos[code == FLUID])
    assert d_water.min() >= s.dp * (1 - 1e-9) and t.n_fluid > 0
    assert t.bins.size == t.n_panel + t.n_floor_bins and t.n_floor_bins > 0
    for n in (1, 2):
        idx, w = t.bins.weights(n)
        np.testing.assert_allclose(w.sum(axis=1), 1.0)
        assert np.all(w >= 0) and set(np.unique(idx[w > 0])) == set(range(4 * n * n))
    assert t.hw_particles == pytest.approx(0.6, abs=1e-12)  # the free surface exactly hw above the shield base
    rho = t.parts.rho
    assert rho.min() >= 1000.0 and rho[t.parts.pos[:, 2].argmin()] > 1000.0


def test_tank_side_walls_stand_at_the_panel_edges_whatever_dp():
    """dp = 0.06 m does not divide the 0.8 m width: the side walls still stand at y = ±c (their first
    layer dp/2 beyond), the water lattice is centred between them, and no gap opens beside the panel.
    (Before, the lattice ran round(W/dp)·dp = 0.84 m and left the panel 4 cm short of one wall.)"""
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver.neighbours import FLUID, WALL

    s = _small_settings(dp=0.06)
    t = build_tank(SMALL, 0.6, s)
    pos, code = t.parts.pos, t.parts.code
    y_wall = np.abs(pos[code == WALL, 1])
    inner = y_wall[y_wall > SMALL.c - 1e-9]
    assert inner.min() == pytest.approx(SMALL.c + s.dp / 2)
    yf = pos[code == FLUID, 1]
    assert yf.min() == pytest.approx(-yf.max()) and yf.max() < SMALL.c - s.dp / 2 + 1e-9
    yp = pos[code >= 0, 1]
    assert yp.max() > SMALL.c - s.dp  # the panel's particles reach the wall's first layer within dp


def test_tank_first_step_forces_match_exact_hydrostatics(ti_cfg):
    """At rest, the first step's panel forces summed per cell follow the exact hydrostatic cell forces
    (METHOD §2.4) for the particles' water level (now hw itself). Measured on the small panel at dp = 0.05 m
    (8 spacings per half width): totals −7.6 % (x) and −10.2 % (z), the worst of the loaded cells of 2 × 2
    per quadrant 18 % off. Dynamic boundaries carry a little less than the hydrostatic force at coarse
    spacings, and which lattice points fall behind the shield matters at this resolution: with the panel
    standing on the floor and the water 3.3 mm low (before the level fix) the same totals were −6.6 % and
    −6.8 %. The validation panel at dp = 0.25 m gives −2.6 %. The panel laid on the shield with the fluid's
    mass, as in version 0.1.0 (before the lattice layout of 0.2.0), gave +56 %."""
    from hyparshield.fluid.exact import exact_cell_forces
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver.wcsph import Solver

    s = _small_settings()
    t = build_tank(SMALL, 0.6, s)
    solver = Solver(t.parts, t.phys, t.bins.size)
    solver.step()
    fb = solver.panel_forces()
    ex = exact_cell_forces(SMALL, t.hw_particles, 2, x0=s.x0).force
    got = t.bins.to_cells(fb, 2)
    np.testing.assert_allclose(got.sum(axis=0), ex.sum(axis=0), rtol=0.12, atol=1e-6 * np.abs(ex).max())
    big = np.linalg.norm(ex, axis=1) > 0.2 * np.linalg.norm(ex, axis=1).max()
    rel = np.linalg.norm(got - ex, axis=1)[big] / np.linalg.norm(ex, axis=1)[big]
    print("first step: totals", got.sum(axis=0), "exact", ex.sum(axis=0), "per-cell error max", rel.max())
    assert rel.max() < 0.25


@pytest.mark.parametrize("arch, scheme", [("cpu", "verlet"), ("cpu", "symplectic"), ("cuda", "verlet")])
def test_resume_equals_uninterrupted(ti_cfg, tmp_path, arch, scheme):
    _arch_param(arch)
    from hyparshield.cells import load_cell_forces
    from hyparshield.fluid.sph.tank.run import SphInterrupted, run_tank

    s = _small_settings(scheme=scheme)
    full = run_tank(SMALL, 0.6, s, out=tmp_path / "full", quiet=True)
    with pytest.raises(SphInterrupted):
        run_tank(SMALL, 0.6, s, out=tmp_path / "cut", quiet=True, stop_after_steps=full.summary.steps // 2)
    resumed = run_tank(SMALL, 0.6, s, out=tmp_path / "cut", quiet=True, resume=tmp_path / "cut")
    assert resumed.summary.steps == full.summary.steps
    if arch == "cpu":  # stable counting sort: bitwise
        np.testing.assert_array_equal(resumed.cell_forces.force, full.cell_forces.force)
    else:
        np.testing.assert_allclose(resumed.cell_forces.force, full.cell_forces.force, rtol=1e-4)
    cf = load_cell_forces(tmp_path / "cut" / "cell_forces.csv")
    assert cf.model == "sph" and cf.n == 2
    np.testing.assert_allclose(cf.force, resumed.cell_forces.force)
    sm = json.loads((tmp_path / "cut" / "summary.json").read_text())
    for key in ("particles", "steps", "physical_time", "wall_time", "particle_steps_per_s",
                "bytes_per_particle", "runaway", "settings", "version"):
        assert key in sm
    for key in ("fluid_kinetic_energy", "fluid_max_speed", "fluid_max_speed_in_window"):
        assert sm[key] >= 0.0
    # a calm run is not flagged: the limit is half the shallow-water wave speed sqrt(g hw)
    assert sm["spurious_flow"] is False
    assert sm["spurious_flow_limit"] == pytest.approx(0.5 * math.sqrt(9.81 * sm["hw_particles"]))
    flow = np.loadtxt(tmp_path / "cut" / "fluid_timeseries.csv", delimiter=",", skiprows=1, ndmin=2)
    assert flow.shape == (len(full.flow), 3)
    if arch == "cpu":  # the flow samples taken before the cut come back from the checkpoint
        np.testing.assert_array_equal(flow, full.flow)
    ts = np.loadtxt(tmp_path / "full" / "forces_timeseries.csv", delimiter=",", skiprows=1, ndmin=2)
    assert ts.shape[1] == 4 + 3 * 16 and len(ts) >= 1
    # the water pushes the shield toward +x
    assert full.cell_forces.total()[0] > 0


# ---- bad input --------------------------------------------------------------------------
@pytest.mark.parametrize("kw, hw, match", [
    ({"dp": 0.25}, 0.6, "larger than a cell"),
    ({"dp": 0.12, "cells": 1}, 0.6, "cannot resolve"),
    ({}, 0.0, "must be > 0"),
    ({}, 0.76, "above the top of the panel"),
    ({"box": (1.0, None, 0.6)}, 0.6, "above the tank height"),
    ({"box": (0.5, None, 1.0)}, 0.6, "does not contain the panel"),
    ({"box": (1.0, 0.5, 1.0)}, 0.6, "must equal the panel width"),
])
def test_bad_tank_input_fails_before_the_run(kw, hw, match):
    from hyparshield.fluid.sph.tank.run import run_tank

    with pytest.raises(ValueError, match=match):
        run_tank(SMALL, hw, _small_settings(**kw), quiet=True)


def test_bad_settings():
    with pytest.raises(ValueError, match="must exceed the averaging window"):
        SphSettings(t_end=5.0, window=7.5)
    with pytest.raises(ValueError, match="arch = 'tpu' is unknown"):
        SphSettings(arch="tpu")
    with pytest.raises(ValueError, match="scheme = 'euler' is unknown; allowed: verlet, symplectic"):
        parse_sph({"scheme": "euler"})
    with pytest.raises(ValueError, match=r"\[sph\] has unknown key"):
        parse_sph({"dq": 0.1})
    assert parse_sph({"dp": 0.2, "box": [6, 8, 10]}).box == (6.0, 8.0, 10.0)


def test_cli_sph_bad_input_and_run(tmp_path):
    from typer.testing import CliRunner

    from hyparshield.cli import app

    case = tmp_path / "small.toml"
    case.write_text(
        "[panel]\nb1 = 0.4\nb2 = 0.4\nc = 0.4\nr = 0.192\nh = 0.3\ntpv = 0.0089\ntpe = 0.0089\n"
        "[water]\nhw = 0.6\n"
        f"[sph]\ndp = 0.05\ncells = 2\nt_end = 0.006\nwindow = 0.003\nbox = [1.0, 0.8, 1.0]\n"
        f"x0 = [0.1, 0.0, 0.0]\narch = \"{ARCH}\"\n")
    runner = CliRunner()
    r = runner.invoke(app, ["sph", str(case), "--out", str(tmp_path / "o"), "--arch", "tpu"])
    assert r.exit_code == 2 and "arch" in r.output
    r = runner.invoke(app, ["sph", str(case), "--out", str(tmp_path / "o"), "--t-end", "0.001"])
    assert r.exit_code == 2 and "window" in r.output
    r = runner.invoke(app, ["sph", str(case), "--out", str(tmp_path / "o"), "--settle", "-1"])
    assert r.exit_code == 2 and "settle" in r.output
    r = runner.invoke(app, ["sph", str(case), "--out", str(tmp_path / "o"), "--threads", "0"])
    assert r.exit_code == 2 and "[sph] threads = 0" in r.output
    r = runner.invoke(app, ["sph", str(case), "--out", str(tmp_path / "o"), "--t-end", "0.002", "--window", "0.003"])
    assert r.exit_code == 2 and "must exceed the averaging window = 0.003 s" in r.output
    r = runner.invoke(app, ["sph", str(case), "--out", str(tmp_path / "o"), "--quiet", "--settle", "0.003",
                            "--window", "0.002", "--threads", "1", "--vtk-every", "0.003"])
    assert r.exit_code == 0, r.output
    assert (tmp_path / "o" / "cell_forces.csv").exists() and (tmp_path / "o" / "summary.json").exists()
    assert (tmp_path / "o" / "fluid_timeseries.csv").exists() and "largest speed" in r.output
    settings = json.loads((tmp_path / "o" / "summary.json").read_text())["settings"]
    assert settings["settle_time"] == 0.003 and settings["window"] == 0.002 and settings["threads"] == 1
    import meshio

    snaps = sorted((tmp_path / "o" / "vtk").glob("particles_*.vtu"))
    assert len(snaps) >= 2
    m = meshio.read(snaps[-1])  # the particle fields are point data, as ParaView's particle filters expect
    assert m.point_data["velocity"].shape == m.points.shape and set(m.point_data) >= {"density", "pressure", "type"}
    pvd = (tmp_path / "o" / "vtk" / "particles.pvd").read_text()
    assert pvd.count("<DataSet ") == len(snaps) and all(f'file="{s.name}"' in pvd for s in snaps)


def test_spurious_flow_warning_names_the_speed_and_the_limit():
    from hyparshield.fluid.sph.tank.run import spurious_flow_warning

    calm = {"spurious_flow": False, "fluid_max_speed_in_window": 1.2, "spurious_flow_limit": 4.3}
    assert spurious_flow_warning(calm) is None and spurious_flow_warning({}) is None
    msg = spurious_flow_warning({**calm, "spurious_flow": True, "fluid_max_speed_in_window": 40.1})
    assert "40.1 m/s" in msg and "limit 4.3 m/s" in msg and "unstable" in msg and "until-converged" in msg
    assert "verlet_steps = 200" in msg and 'scheme = "symplectic"' in msg
    assert "delta = 0" not in msg
    msg = spurious_flow_warning({**calm, "spurious_flow": True, "settings": {"delta": 0.1}})
    assert "until-converged" in msg and "try delta = 0" in msg


_F64_CHECK = """
import json
import numpy as np
from hyparshield.fluid.sph.solver import _ti
_ti.ensure_init("cpu", "f64")
from hyparshield.fluid.sph.settings import SphSettings
from hyparshield.fluid.sph.solver.wcsph import Solver
from hyparshield.fluid.sph.setups.lattice import physics_from, water_box
s = SphSettings(dp=0.04, t_end=1.0, window=0.5, delta=0.1, precision="f64")
parts = water_box((0.6, 0.2, 0.4), (0.24, 0.2, 0.24), s)
phys = physics_from(s, 1000.0, 9.81, 0.24)
out = {}
for sym in (True, False):
    for graph in (True, False):
        sol = Solver(parts, phys, symmetric=sym, graph=graph)
        for _ in range(10):
            sol.step()
        st = sol.get_state()
        out[(sym, graph)] = st["velrho"][np.argsort(st["idp"])]
        dtype = str(st["posp"].dtype)
rel = np.abs(out[(True, True)] - out[(False, True)]).max(0) / np.abs(out[(False, True)]).max(0)
print(json.dumps({"dtype": dtype, "graph_once": bool(np.array_equal(out[(True, True)], out[(True, False)])),
                  "graph_gather": bool(np.array_equal(out[(False, True)], out[(False, False)])),
                  "once_vs_gather": float(rel.max())}))
"""


def test_float64_runs_both_passes_with_and_without_the_graph():
    """The float64 option (a process of its own: ti.init is global): ten steps of a dam break with δ-SPH give
    the same state with the compute graph and launch by launch (bitwise), and the pair-once and gather
    passes agree to f64 round-off."""
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", _F64_CHECK], capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-3000:]
    r = json.loads(out.stdout.strip().splitlines()[-1])
    assert r["dtype"] == "float64"
    assert r["graph_once"] and r["graph_gather"]
    assert r["once_vs_gather"] < 1e-12


@pytest.mark.parametrize("dp", [0.25, 0.2, 0.1, 0.3])
def test_free_surface_stands_at_hw_for_every_dp(dp):
    """Issue 15: the validation tank (METHOD §4.2, hw = 7.4 m) puts its free surface hw above the shield
    base at every dp (before: rounded to whole layers from the floor, 7.367 m at dp = 0.1 m): the top water
    layer lies dp/2 below the surface, the shield base stands 0 ≤ zb < dp above the floor face (on it where
    dp divides hw, with the corner's floor bins), and the tank is still one lattice (no two particles
    closer than dp)."""
    from scipy.spatial import cKDTree

    from hyparshield.fluid.sph.settings import SphSettings
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver.neighbours import FLUID
    from hyparshield.geometry import Panel

    panel = Panel(b1=4.0, b2=4.0, c=4.0, r=1.92, h=3.0, tpv=0.089, tpe=0.089)
    s = SphSettings(dp=dp)
    t = build_tank(panel, 7.4, s)
    assert t.hw_particles == pytest.approx(7.4, abs=1e-9)
    zf = t.parts.pos[t.parts.code == FLUID, 2]
    assert zf.max() == pytest.approx(t.z_surface - dp / 2, abs=1e-9)
    zb = s.x0[2] + t.panel_shift + panel.tpe * math.cos(panel.theta_star)
    assert t.z_surface - zb == pytest.approx(7.4, abs=1e-9)
    assert -1e-12 <= zb < dp  # never below the floor face (0.5 let it sink up to dp/2 − 33 mm)
    if abs(7.4 / dp - round(7.4 / dp)) < 1e-9:
        assert zb == pytest.approx(0.0, abs=1e-12) and t.n_floor_bins > 0  # on the floor: the corner's bins
    else:
        assert t.n_floor_bins == 0  # on a plinth
    if dp >= 0.2:  # the lattice test is cheap only at the coarse spacings
        dist, _ = cKDTree(t.parts.pos).query(t.parts.pos, k=2)
        assert dist[:, 1].min() == pytest.approx(dp, rel=1e-9)


def test_floor_bins_stand_behind_the_shield_and_give_it_their_horizontal_force_only():
    """Issue 15: the floor particles behind the shield's plane at its base are force bins (the water in the
    corner pushes them toward the shield); they lie below the floor face, behind the plane, within the
    kernel's reach (2hs) of the base edge, in the bottom row of β = 1 cells, and only their horizontal
    force is the shield's. (dp = 0.2 m divides hw = 7.4 m, so the shield base stands on the floor face.)"""
    from hyparshield.fluid.sph.settings import SphSettings
    from hyparshield.fluid.sph.setups.tank import _base_distance, _shield_foot, build_tank
    from hyparshield.geometry import Panel

    panel = Panel(b1=4.0, b2=4.0, c=4.0, r=1.92, h=3.0, tpv=0.089, tpe=0.089)
    s = SphSettings(dp=0.2, cells=6)
    t = build_tank(panel, 7.4, s)
    b = t.bins
    fl = b.on_floor
    assert fl.sum() == t.n_floor_bins > 0 and not fl[: t.n_panel].any()
    pos = np.empty((b.size, 3))
    m = t.parts.code >= 0
    pos[t.parts.code[m]] = t.parts.pos[m]
    assert pos[fl, 2].max() < 0.0 and pos[~fl, 2].min() > 0.0
    from dataclasses import replace

    s2 = replace(s, x0=(s.x0[0], 0.0, t.panel_shift))
    d = _shield_foot(panel, s2, pos[fl])[1].d
    assert d.min() >= 0.0 and _base_distance(panel, s2, pos[fl]).max() < 2.0 * s.hs  # within the kernel's reach
    assert set(b.quadrant[fl]) <= {0, 2}  # β = 1: the quadrants with the base edge
    idx, w = b.weights(6)
    assert np.all(idx[fl][w[fl] > 0] % 6 == 0)  # i2 = 0: the bottom row
    f = np.tile([1.0, 2.0, 3.0], (b.size, 1))
    sf = b.shield_force(f)
    np.testing.assert_array_equal(sf[~fl], f[~fl])
    np.testing.assert_array_equal(sf[fl], np.tile([1.0, 0.0, 0.0], (fl.sum(), 1)))


def test_cell_sum_is_to_cells_bitwise_with_floor_bins():
    """Issue 37: the force recorder's per-step cell sum (BinMap.cell_sum: the matrices built once, the floor bins'
    columns left out of y and z) gives the bits of BinMap.to_cells (the shield's part taken, then one sparse
    product), on a tank with floor bins, for several cell counts."""
    from hyparshield.fluid.sph.settings import SphSettings
    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.geometry import Panel

    panel = Panel(b1=4.0, b2=4.0, c=4.0, r=1.92, h=3.0, tpv=0.089, tpe=0.089)
    b = build_tank(panel, 7.4, SphSettings(dp=0.2, cells=6)).bins
    assert b.on_floor.any()
    f = np.random.default_rng(3).normal(size=(b.size, 3))
    for n in (1, 3, 6):
        got = b.cell_sum(n)(f)
        want = b.to_cells(f, n)
        assert got.shape == want.shape == (4 * n * n, 3)
        np.testing.assert_array_equal(got, want)
    # the floor bins' vertical force is not the shield's: it moves no cell's y or z
    g = np.zeros_like(f)
    g[b.on_floor] = [0.0, 5.0, 7.0]
    assert not b.cell_sum(6)(g).any()


def test_panel_forces_assigned_in_parallel_equal_the_serial_sum(ti_cfg):
    """Issue 37: every panel particle is its own bin, so the solver assigns the bins' forces in parallel (mode 0)
    instead of summing them in one serial loop (mode 1, kept for a set whose bins hold several particles); on the
    tank after a few steps the two give the same bits."""
    from dataclasses import replace

    from hyparshield.fluid.sph.setups.tank import build_tank
    from hyparshield.fluid.sph.solver.wcsph import Solver

    t = build_tank(SMALL, 0.6, _small_settings())
    solver = Solver(t.parts, t.phys, t.bins.size)
    assert solver._bin_mode == 0
    for _ in range(3):
        solver.step()
    par = solver.panel_forces()
    solver._bin_mode = 1
    ser = solver.panel_forces()
    assert np.abs(par).max() > 0
    np.testing.assert_array_equal(par, ser)
    shared = t.parts.code.copy()
    shared[shared == 1] = 0  # two particles in bin 0
    assert Solver(replace(t.parts, code=shared), t.phys, t.bins.size)._bin_mode == 1


def test_resume_refuses_a_changed_averaging_window(ti_cfg, tmp_path):
    """Issue 16 defect 2: a resume with another --t-end moved the averaging window (t_end − window) under the
    checkpoint's running averages (single cells then differed by up to 310 %, exit 0). Once the checkpoint has
    started averaging, a resume whose window starts elsewhere is refused in one line naming t_end; so is a
    resume that would end before the checkpoint's time."""
    from hyparshield.fluid.sph.loop.checkpoint import load_checkpoint
    from hyparshield.fluid.sph.tank.run import SphInterrupted, run_tank

    s = _small_settings()
    full = run_tank(SMALL, 0.6, s, quiet=True)
    with pytest.raises(SphInterrupted):
        run_tank(SMALL, 0.6, s, out=tmp_path / "cut", quiet=True, stop_after_steps=3 * full.summary.steps // 4)
    state, _, meta = load_checkpoint(tmp_path / "cut")
    t_cut = float(state["t"])
    assert meta["t_avg_start"] == pytest.approx(s.t_avg_start) and t_cut > s.t_avg_start  # averaging began
    with pytest.raises(ValueError, match=r"--t-end = .* averages from t = .* resume with --t-end"):
        run_tank(SMALL, 0.6, s.with_(t_end=s.t_end + 0.004), out=tmp_path / "cut", quiet=True,
                 resume=tmp_path / "cut")
    with pytest.raises(ValueError, match=r"cannot shorten it|averages from"):
        run_tank(SMALL, 0.6, s.with_(t_end=0.9 * t_cut), out=tmp_path / "cut", quiet=True, resume=tmp_path / "cut")
    # a changed setting is named, not two settings dictionaries dumped (issue 16 defect 6)
    with pytest.raises(ValueError, match=r"was made with window = 0.006, this run has window = 0.004"):
        run_tank(SMALL, 0.6, s.with_(window=0.004), out=tmp_path / "cut", quiet=True, resume=tmp_path / "cut")


@pytest.mark.parametrize("kind", ["garbage", "truncated", "foreign"])
def test_resume_from_a_broken_or_foreign_checkpoint_is_one_line(tmp_path, kind):
    """Issue 16 defects 4 and 6: a truncated or foreign .npz gave numpy's "allow_pickle" advice (or a traceback);
    it is now one ValueError naming the file, before Taichi starts stepping."""
    import numpy as _np

    from hyparshield.fluid.sph.loop.checkpoint import load_checkpoint, save_checkpoint

    path = tmp_path / "checkpoint.npz"
    if kind == "garbage":
        path.write_text("not a checkpoint")
    elif kind == "truncated":
        save_checkpoint(path, {"nstep": 3, "t": 0.1, "pos": _np.zeros((100, 3))}, {"n": 1}, {"settings": {}})
        path.write_bytes(path.read_bytes()[:200])
    else:
        _np.savez(path, x=_np.arange(3))
    with pytest.raises(ValueError, match=r"checkpoint .*(cannot be read|is not a hyparshield SPH checkpoint)"):
        load_checkpoint(path)


def _sound_in_a_closed_box(t_end: float, **settings) -> list[tuple[float, float]]:
    """(t s, fluid kinetic energy J) of a closed 2 m box of water (dp 0.25 m, a lid, no gravity, no free surface)
    started with random velocities of 0.01 m/s, every 0.8 s: sound noise and nothing to feed it."""
    from dataclasses import replace

    from hyparshield.fluid.sph.settings import SphSettings
    from hyparshield.fluid.sph.setups.lattice import physics_from, water_box
    from hyparshield.fluid.sph.solver.wcsph import Solver

    s = SphSettings(dp=0.25, **settings)
    parts = water_box((2.0, 2.0, 2.0), (2.0, 2.0, 2.0), s, g=0.0, lid=True, noise=0.01)
    sol = Solver(parts, replace(physics_from(s, 1000.0, 9.81, 7.5), gravity=(0.0, 0.0, 0.0)))  # the tank's c0
    out, nxt = [], 0.8
    while sol.t < t_end:
        sol.step()
        if sol.t >= nxt:
            out.append((sol.t, sol.flow()[0]))
            nxt += 0.8
    return out


def test_sound_noise_decays_with_the_defaults(ti_cfg):
    """Issue 15: with the default scheme the kinetic energy of sound in a closed box only decays (no energy is fed
    in). Measured on this box: the defaults since 0.5.0 (Euler every 200 steps, no tensile term) 0.0132 J at 1.6 s
    → 0.00127 J at 5.6 s; the default before (every 40 steps, tensile term) 0.0198 → 0.0418 J, and every 40 steps
    without the tensile term 0.0207 → 0.0362 J: they grow, so this test fails on the old default. Tested:
    KE(5.6 s) < 0.3 · KE(1.6 s) and still falling. The default laminar viscosity (since 0.10) is left out
    (``nu = 0``): it takes the random part of the noise out within a second (5.1e-4 J at 0.8 s) and would hide
    whether the time scheme feeds the sound."""
    if ARCH != "cpu":
        pytest.skip("the CPU run is the reference")
    ke = dict(_sound_in_a_closed_box(5.7, nu=0.0))
    t = sorted(ke)
    at = lambda x: ke[min(t, key=lambda v: abs(v - x))]  # noqa: E731
    assert at(5.6) < 0.3 * at(1.6), ke
    assert at(5.6) < at(4.0) < at(2.4), ke


@pytest.mark.parametrize("scheme", ["verlet", "symplectic"])
def test_a_slow_particle_far_from_the_origin_moves_at_its_speed(ti_cfg, scheme):
    """Issue 15's cause: positions are summed in float64. A lone fluid particle (no neighbours, no gravity) at
    z = 7 m moving at 0.1 mm/s covers v·t to 1e-6. Each step moves it about 1e-8 m, under half the spacing of
    float32 numbers at 7 m (4.8e-7 m): summed in float32, as before 0.9, it did not move at all."""
    from dataclasses import replace

    from hyparshield.fluid.sph.setups.lattice import physics_from
    from hyparshield.fluid.sph.solver.neighbours import FLUID
    from hyparshield.fluid.sph.solver.wcsph import ParticleSet, Solver

    s = SphSettings(dp=0.1, scheme=scheme)
    v = np.array([[1e-4, -2e-4, 1e-4]])
    parts = ParticleSet(np.array([[0.5, 0.5, 7.0]]), v, np.array([1000.0]), np.array([FLUID], np.int32),
                        np.array([0.0, 0.0, 0.0]), np.array([1.0, 1.0, 8.0]))
    sol = Solver(parts, replace(physics_from(s, 1000.0, 9.81, 7.4), gravity=(0.0, 0.0, 0.0)))
    steps = [sol.step() for _ in range(200)]
    moved = sol.particles()["pos"][0] - parts.pos[0]
    assert max(st.dt for st in steps) * v[0, 2] < 0.05 * 4.8e-7  # each step far below float32's spacing at 7 m
    np.testing.assert_allclose(moved, v[0] * sol.t, rtol=1e-6)
    assert np.all(np.abs(moved) > 4 * 4.8e-7)  # several float32 spacings: rounded each step it stays put


def test_lattice_start_stays_at_rest_under_gravity_with_the_defaults(ti_cfg):
    """Issue 15: a water column started from the lattice at rest (hydrostatic density) stays at rest with the
    default smoothing length. With DualSPHysics' hs = 1.5 dp (coefh 0.866025) the lattice grows a disturbance
    under gravity, bottom first (benchmarks/RESULTS.md "SPH — the start lattice"); on this column (dp 0.05 m,
    0.4 m × 0.4 m, 3.7 m deep, 4,736 fluid particles) measured at 1.5 s: coefh 0.866025 kinetic energy 0.075 J,
    largest speed 0.037 m/s and growing about 60-fold per 0.5 s; the default coefh 0.8 0.0007 J, 0.003 m/s. So
    this test fails with the old default. Tested: largest speed < 0.01 m/s and kinetic energy < 0.01 J."""
    from hyparshield.fluid.sph.setups.lattice import physics_from, water_box
    from hyparshield.fluid.sph.solver.neighbours import FLUID
    from hyparshield.fluid.sph.solver.wcsph import Solver

    if ARCH != "cpu":
        pytest.skip("the CPU run is the reference")
    s = SphSettings(dp=0.05, t_end=2.0, window=1.0)
    assert s.coefh == 0.8
    parts = water_box((0.4, 0.4, 4.2), (0.4, 0.4, 3.7), s)
    sol = Solver(parts, physics_from(s, 1000.0, 9.81, 3.7))
    while sol.t < 1.5:
        sol.step()
    p = sol.particles()
    v = np.linalg.norm(p["vel"][p["code"] == FLUID], axis=1)
    ke = 0.5 * sol.phys.mass * float((v * v).sum())
    assert v.max() < 0.01 and ke < 0.01, (v.max(), ke)


def test_a_new_run_sets_the_old_runs_outputs_aside_first(ti_cfg, tmp_path):
    """Issue 16 (defect 3) and issue 36: a new run in a folder that holds a finished run moves that run's outputs
    into previous_run/ before its first step, so a new run killed half-way never sits beside an old summary.json
    that says 'finished', and the finished run is not lost before the new one has replaced it; the new run's end
    removes previous_run/."""
    from hyparshield.fluid.sph.tank.run import RUN_OUTPUTS, SphInterrupted, run_tank

    s = _small_settings()
    out = tmp_path / "o"
    run_tank(SMALL, 0.6, s, out=out, quiet=True)
    assert all((out / name).is_file() for name in RUN_OUTPUTS)
    old = {name: (out / name).read_bytes() for name in RUN_OUTPUTS}
    (out / "notes.txt").write_text("mine\n")
    with pytest.raises(SphInterrupted):
        run_tank(SMALL, 0.6, s, out=out, quiet=True, stop_after_steps=5)
    assert not any((out / name).exists() for name in RUN_OUTPUTS)
    assert {name: (out / "previous_run" / name).read_bytes() for name in RUN_OUTPUTS} == old
    assert (out / "checkpoint.npz").is_file() and (out / "notes.txt").read_text() == "mine\n"
    run_tank(SMALL, 0.6, s, out=out, quiet=True)
    assert all((out / name).is_file() for name in RUN_OUTPUTS) and not (out / "previous_run").exists()


def test_kernel_parameter_slots_are_named_and_filled(ti_cfg):
    """Issue 17, item 6: the kernels read their constants through named slots (sph/params.py), each
    I_<NAME> the index of its name, and the solver fills every slot from its physics."""
    from hyparshield.fluid.sph.setups.lattice import physics_from, water_box
    from hyparshield.fluid.sph.solver import params as pm
    from hyparshield.fluid.sph.solver.wcsph import Solver

    assert len(set(pm.NAMES)) == len(pm.NAMES) == 37
    for name, i in pm.INDEX.items():
        assert getattr(pm, f"I_{name.upper()}") == i
    s = _small_settings()
    parts = water_box((0.4, 0.4, 0.4), (0.2, 0.4, 0.2), s)
    phys = physics_from(s, 1000.0, 9.81, 0.2)
    vals = Solver(parts, phys, 0)._params()
    assert vals.shape == (len(pm.NAMES),)
    assert vals[pm.I_MASS] == pytest.approx(phys.mass, rel=1e-6)
    assert vals[pm.I_GZ] == pytest.approx(-9.81, rel=1e-6)
    assert vals[pm.I_INV_RHO0] == pytest.approx(1e-3, rel=1e-6)
    assert vals[pm.I_H] == pytest.approx(phys.hs, rel=1e-6)


def test_sph_model_runs_the_tank_through_the_fluid_interface(ti_cfg, tmp_path):
    """Issue 17, item 2: the SPH tank is a fluid model like the others (a few steps of the small tank)."""
    from hyparshield.config import Water
    from hyparshield.fluid.models import Sph

    s = _small_settings(t_end=0.004, window=0.002)
    cf = Sph(s, out=str(tmp_path / "run")).cell_forces(SMALL, Water(hw=0.6), 2)
    assert cf.model == "sph" and cf.grid.n == 2 and np.abs(cf.force).sum() > 0
    assert (tmp_path / "run" / "summary.json").is_file()
