"""The SPH's faster paths against the paths they replace (issue 37): the laminar viscosity summed inside the
pair-once pass (``Solver(fused=True)``, :mod:`hyparshield.fluid.sph.solver.fused`) against its own gather pass,
and the pair-once pass compiled with Taichi's vector types against the same kernels scalarised.

The scheme is the same, the sums come in another order (each pair once): the figures agree to float32
round-off, and each path is bitwise the same from run to run.
"""

from __future__ import annotations

import numpy as np
import pytest

from hyparshield.fluid.sph.settings import SphSettings


def _box(periodic: bool = False):
    from hyparshield.fluid.sph.setups.lattice import physics_from, water_box

    s = SphSettings(dp=0.05, t_end=1.0, window=0.5)
    parts = water_box((0.6, 0.45, 0.6), (0.4, 0.45, 0.5), s, noise=0.05, periodic_y=periodic)
    return parts, physics_from(s, 1000.0, 9.81, 0.5)


def _run(parts, phys, fused: bool, steps: int, scheme: str = "verlet") -> dict:
    from dataclasses import replace

    from hyparshield.fluid.sph.solver.wcsph import Solver

    sol = Solver(parts, replace(phys, scheme=scheme), fused=fused)
    assert sol.fused is fused
    for _ in range(steps):
        sol.step()
    s = sol.get_state()
    order = np.argsort(s["idp"])
    return {"pos": s["posd"][order], "vel": s["velrho"][order, :3].astype(float), "t": sol.t}


def test_fused_laminar_sum_is_the_gather_pass_one(ti_cfg):
    """One interaction with the laminar sums: ν Δt · lam equals the separate pass's Δv (Solver.laminar_change)
    on the same state to float32 round-off, for the fluid particles; boundary particles get none."""
    from hyparshield.fluid.sph.solver.neighbours import FLUID
    from hyparshield.fluid.sph.solver.wcsph import Solver

    parts, phys = _box()
    sol = Solver(parts, phys, fused=True)
    for _ in range(5):
        sol.step()
    sol.interact(lam=True)
    coef = phys.nu * 1e-3
    lam = sol.lam_buf.to_numpy()[:, :3].astype(float) * coef
    idp, code = sol.a[4].to_numpy(), sol.a[3].to_numpy()
    mine = np.zeros((sol.ntot, 3))
    mine[idp] = lam
    theirs = sol.laminar_change(phys.nu, 1e-3)
    fluid = np.zeros(sol.ntot, bool)
    fluid[idp] = code == FLUID
    scale = np.abs(theirs[fluid]).max()
    assert scale > 0
    np.testing.assert_allclose(mine[fluid], theirs[fluid], rtol=0, atol=2e-5 * scale)
    assert not mine[~fluid].any()


@pytest.mark.parametrize(("scheme", "periodic"), [("verlet", False), ("symplectic", False), ("verlet", True)])
def test_fused_path_follows_the_separate_pass(ti_cfg, scheme, periodic):
    """30 steps (the laminar viscosity applied three times) of seeded water in a box (or periodic in y): positions
    and velocities of both paths agree to round-off, and the fused path repeats itself bitwise."""
    parts, phys = _box(periodic)
    old = _run(parts, phys, False, 30, scheme)
    new = _run(parts, phys, True, 30, scheme)
    again = _run(parts, phys, True, 30, scheme)
    assert old["t"] == pytest.approx(new["t"], rel=1e-5)
    # measured: under 1e-9 m apart, the velocities within 2e-6 of the largest speed
    np.testing.assert_allclose(new["pos"], old["pos"], rtol=0, atol=1e-7)
    vmax = np.abs(old["vel"]).max()
    np.testing.assert_allclose(new["vel"], old["vel"], rtol=0, atol=5e-5 * vmax)
    assert np.array_equal(new["pos"], again["pos"]) and np.array_equal(new["vel"], again["vel"])


def test_fused_only_with_the_pair_once_pass_and_a_laminar_viscosity(ti_cfg):
    from dataclasses import replace

    from hyparshield.fluid.sph.solver.wcsph import Solver

    parts, phys = _box()
    assert not Solver(parts, phys, symmetric=False, fused=True).fused
    assert not Solver(parts, replace(phys, nu=0.0), fused=True).fused


def test_vector_types_are_set_for_the_pass_and_restored(ti_cfg):
    """On the CPU the plans holding the pair-once pass run with Taichi's vector types (issue 37, 0.17.0), and
    the setting is back to Taichi's default once a plan has run."""
    from taichi.lang import impl

    from hyparshield.fluid.sph.solver._ti import vector_types
    from hyparshield.fluid.sph.solver.wcsph import Solver

    parts, phys = _box()
    sol = Solver(parts, phys, symmetric=True)  # the CPU default; on CUDA asked for
    assert sol.interact_plan.vector and not sol._sort_plan.vector
    cfg = impl.current_cfg()
    assert cfg.real_matrix_scalarize
    with vector_types():
        assert cfg.real_matrix_scalarize is (ti_cfg.arch != "cpu")
    assert cfg.real_matrix_scalarize
    sol.step()
    assert cfg.real_matrix_scalarize


def test_vector_types_leave_the_pass_bitwise_the_same(ti_cfg):
    """The pair-once pass compiled with Taichi's vector types (the CPU default) against the same kernels
    compiled scalarised, on one state: the accelerations and density rates are bitwise the same (the vector
    types change how the lanes are laid out in registers, not one operation)."""
    from hyparshield.fluid.sph.solver.wcsph import Solver

    parts, phys = _box()
    out = []
    for vector in (True, False):
        sol = Solver(parts, phys, symmetric=True)
        sol.interact_plan.vector = vector
        for _ in range(3):
            sol.step()
        if not out:
            state = sol.get_state()
        sol.set_state(state)
        sol.interact()
        out.append(sol.acerho.to_numpy()[:sol.ntot])
    assert np.array_equal(out[0], out[1])


def test_all_colours_in_one_launch_are_the_per_colour_launches_bitwise(ti_cfg):
    """On the CPU the pair-once pass runs its four colours in one launch, each unit waiting for its neighbours of
    earlier colours (0.17.3): against one launch a colour (as on CUDA), 20 steps of seeded water in a box of 5 x
    blocks × 7 z rows (every unit has neighbours of each other colour) are bitwise the same, the laminar
    viscosity's fused steps among them, and every unit's flag is set once (one launch a colour sets the last
    colour's). What this pins is the hand-out: one launch covers every unit once, colour by colour; the waits
    themselves seldom hold a thread on two cores (a colour's last unit and the next's first lie apart)."""
    from hyparshield.fluid.sph.solver.symmetric import colours, n_units
    from hyparshield.fluid.sph.solver.wcsph import Solver

    if ti_cfg.arch != "cpu":
        pytest.skip("CUDA launches one colour at a time")

    class PerColour(Solver):
        def _colour_launches(self) -> list[tuple[int, int]]:
            return [(c, c + 1) for c in range(len(colours(self.grid.nd)))]

    parts, phys = _box()
    runs = []
    for kind in (Solver, PerColour):
        sol = kind(parts, phys)
        assert sol.fused and len(sol._colour_launches()) == (1 if kind is Solver else 4)
        for _ in range(20):
            sol.step()
        s = sol.get_state()
        runs.append((s, sol.acerho.to_numpy()[:sol.ntot], sol.done.to_numpy()))
    g = sol.grid
    assert n_units(g.nx, g.nz, g.ndx) == 5 * 7 == runs[0][2].size
    for k in ("posd", "velrho", "idp"):
        assert np.array_equal(runs[0][0][k], runs[1][0][k])
    assert np.array_equal(runs[0][1], runs[1][1])
    assert (runs[0][2] == 1).all()  # one launch: every unit done once
    iz, bx = np.divmod(np.arange(runs[1][2].size), 5)
    assert np.array_equal(runs[1][2], (2 * (iz % 2) + bx % 2 == 3).astype(np.int32))  # a launch a colour: the last's
