"""Independent FEM models in worker processes (``--threads`` for the FEM): the same results as in-process,
in the order given, errors raised as the loop would raise them, and a bad count refused."""

from __future__ import annotations

import numpy as np
import pytest

from hyparshield._parallel import map_processes
from hyparshield.config import Material
from hyparshield.errors import InputError
from hyparshield.fluid.exact import exact_cell_forces
from hyparshield.geometry import Panel
from hyparshield.structure.fem import run_fem

PANEL = Panel(b1=4.0, b2=4.0, c=4.0, r=1.92, h=3.0, tpv=0.089, tpe=0.089)  # METHOD §2.5
MATERIAL = Material(rho=2400.0, E=30e9, nu=0.15)


def _reactions(base: str, cells: int) -> np.ndarray:
    loads = exact_cell_forces(PANEL, 7.4, cells, 1000.0, 9.81)
    r = run_fem(PANEL, loads, MATERIAL, cells=cells, layers=1, base=base, rho_g=2400.0 * 9.81)
    return np.array([r.forces.base_x, r.forces.base_z, r.forces.vertex_z, r.forces.half_y])


def _fails(x: float) -> float:
    if x < 0:
        raise InputError(f"x = {x:g} must be ≥ 0")
    return x


def test_fem_models_in_worker_processes_equal_the_loop():
    jobs = [("pin", 2), ("all", 2), ("plate", 3)]
    serial = map_processes(_reactions, jobs, workers=1)
    parallel = map_processes(_reactions, jobs, workers=2)
    for a, b in zip(serial, parallel, strict=True):
        np.testing.assert_array_equal(a, b)  # the same computation, bit for bit
    assert not np.allclose(serial[0], serial[1])  # the jobs are distinct: the order is kept


def test_an_error_in_a_worker_is_raised_here():
    with pytest.raises(InputError, match="x = -1 must be"):
        map_processes(_fails, [(1.0,), (-1.0,)], workers=2)


@pytest.mark.parametrize("threads", [0, -2, 2.5])
def test_a_bad_process_count_is_refused(threads):
    with pytest.raises(InputError, match="threads"):
        map_processes(_fails, [(1.0,), (2.0,)], workers=threads)

