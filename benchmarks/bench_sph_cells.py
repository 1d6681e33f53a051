"""How many candidates a cell layout makes the SPH's neighbour search test (issue 37), by sampling.

    .venv/bin/python benchmarks/bench_sph_cells.py [--samples 20000] [--seed 0]

The pair passes scan, for each (y, z) row of cells within reach of a particle, the x cells that the row's
nearest (y, z) distance d leaves within the kernel's reach 2hs (half-width sqrt(4hs² − d²), rounded out to whole
x cells; ``fluid/sph/solver/neighbours.py`` ``row_range``). For a particle placed uniformly at random in its cell,
this script adds up the volume of those x cells over the full stencil's rows and divides it by the kernel
sphere's, 4/3 π (2hs)³: the candidates tested per neighbour found. It also counts the rows that reach the sphere
(each is a range to set up and scan). Lengths are in hs; the layouts are (y, z, x) cell sizes.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

LAYOUTS = {
    "2hs x 2hs, x hs/2 (cell_mode 1, xsplit 4: the default)": (2.0, 2.0, 0.5),
    "2hs x 2hs, x hs/4 (xsplit 8)": (2.0, 2.0, 0.25),
    "2hs x hs, x hs/2": (2.0, 1.0, 0.5),
    "2hs x hs, x hs/4": (2.0, 1.0, 0.25),
    "hs x hs, x hs/2 (cell_mode 2, xsplit 2)": (1.0, 1.0, 0.5),
}


def stencil(csy: float, csz: float, csx: float, samples: int, rng: np.random.Generator) -> tuple[float, float]:
    """(candidates over the kernel sphere's volume, rows within reach) for cells of csy × csz × csx (in hs)."""
    reach = 2.0
    p = rng.random((samples, 3)) * np.array([csy, csz, csx])
    ndy, ndz = math.ceil(reach / csy), math.ceil(reach / csz)
    volume = np.zeros(samples)
    rows = np.zeros(samples)
    for dy in range(-ndy, ndy + 1):
        for dz in range(-ndz, ndz + 1):
            ddy = np.maximum(np.maximum(dy * csy - p[:, 0], p[:, 0] - (dy + 1) * csy), 0.0)
            ddz = np.maximum(np.maximum(dz * csz - p[:, 1], p[:, 1] - (dz + 1) * csz), 0.0)
            d2 = ddy * ddy + ddz * ddz
            inside = d2 < reach * reach
            w = np.sqrt(np.maximum(reach * reach - d2, 0.0))
            cells = np.floor((p[:, 2] + w) / csx) - np.floor((p[:, 2] - w) / csx) + 1
            volume += np.where(inside, cells * csx * csy * csz, 0.0)
            rows += inside
    return float(volume.mean() / (4.0 / 3.0 * math.pi * reach**3)), float(rows.mean())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--samples", type=int, default=20000)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    print(f"{'cells (y x z, x)':<58}{'candidates / sphere':>20}{'rows':>8}")
    for name, (csy, csz, csx) in LAYOUTS.items():
        ratio, rows = stencil(csy, csz, csx, args.samples, rng)
        print(f"{name:<58}{ratio:>20.2f}{rows:>8.1f}")


if __name__ == "__main__":
    main()
