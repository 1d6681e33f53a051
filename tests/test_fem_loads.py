"""Cell forces → nodal loads: at the centre node (the paper) or at the centre of pressure."""

from __future__ import annotations

import numpy as np
import pytest

from hyparshield.fluid.exact import _cell_integrals, exact_cell_forces
from hyparshield.geometry import Panel
from hyparshield.structure.fem import build_mesh, nodal_cell_loads


@pytest.mark.parametrize("n", [2, 5])
def test_nodal_loads_keep_the_force_and_put_it_where_it_acts(validation_panel: Panel, n: int) -> None:
    p, hw = validation_panel, 6.0
    cf = exact_cell_forces(p, hw, n)
    mesh = build_mesh(p, n, 1)
    half = cf.grid.side == 1
    _, moment, _ = _cell_integrals(p, cf.grid, hw, 1000 * 9.81, (0.0, 0.0, 0.0), 8)
    hinge = np.array([p.base_hinge_x(), 0.0, 0.0])
    errs = {}
    for mode in ("centre", "pressure"):
        f = nodal_cell_loads(mesh, cf, mode)
        np.testing.assert_allclose(f.sum(axis=0), cf.force[half].sum(axis=0), rtol=1e-12, atol=1e-6)
        r = mesh.nodes - hinge
        m = float((r[:, 2] * f[:, 0] - r[:, 0] * f[:, 2]).sum())
        errs[mode] = abs(m / moment[half].sum() - 1)
    # the centre of pressure removes most of the lumping error of the tipping moment
    assert errs["pressure"] < 1e-3 < errs["centre"]
    assert errs["pressure"] < 0.05 * errs["centre"]


def test_bad_load_point(validation_panel: Panel) -> None:
    mesh = build_mesh(validation_panel, 2, 1)
    with pytest.raises(ValueError, match="load_point"):
        nodal_cell_loads(mesh, exact_cell_forces(validation_panel, 3.0, 2), "middle")
