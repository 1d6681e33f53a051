"""The full default uplift study (paper Table 1) on one core: the 2,304-case grid, then the nine lines.

Ours: :func:`hyparshield.checks.uplift.study.evaluate_grid` (one broadcast closed-form call)
and :func:`hyparshield.checks.uplift.study.critical_lines` (every bracket of the study solved
at once by scipy's vectorised Chandrupatla, ``scipy.optimize.elementwise.find_root``).

Peers in the same run:
- the grid by the dense M × N midpoint form, ``closed_form(..., dense=True)``;
- the lines by a plain per-geometry loop: for each bracket of the grid,
  ``scipy.optimize.brentq`` over ``analytic.reactions`` of a validated ``Panel``
  (``Panel.from_theta``) — what one writes without vectorising.
Both routes' roots are compared.

    .venv/bin/python benchmarks/bench_uplift.py [--repeat 5]
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[_v] = "1"

import argparse  # noqa: E402
import math  # noqa: E402
import platform  # noqa: E402

import numpy as np  # noqa: E402
import scipy  # noqa: E402
from scipy.optimize import brentq  # noqa: E402
from scipy.optimize import elementwise as _elementwise  # noqa: E402, F401  (import cost outside the timing)

from _bench import best_of, cpu_name  # noqa: E402
from hyparshield.analytic import closed_form, reactions  # noqa: E402
from hyparshield.checks.uplift.study import UpliftStudy, critical_lines, evaluate_grid  # noqa: E402
from hyparshield.geometry import Panel, h_from_theta  # noqa: E402


def dense_grid(s: UpliftStudy) -> np.ndarray:
    """The same grid by the dense M × N midpoint form (peer)."""
    th = np.radians(np.asarray(s.theta_deg))[:, None, None, None]
    ratio = np.asarray(s.hw_ratio)[None, :, None, None]
    b1 = s.b1[None, None, :, None]
    r = np.asarray(s.r)[None, None, None, :]
    h = h_from_theta(b1, r, th, s.tpv, s.tpe)
    hw = ratio * s.length * np.sin(th)
    return closed_form(b1, s.length - b1, s.c, r, h, s.tpv, s.tpe, hw, s.rho_w, 0.0, s.g, s.M, s.N,
                       dense=True).base_z


def loop_lines(s: UpliftStudy, base_z: np.ndarray) -> tuple[list[float], int]:
    """Peer: a brentq per bracket, each evaluation one validated Panel and one analytic.reactions call."""
    roots, calls = [], 0
    sgn = base_z >= 0.0
    for i, j, b, k in np.argwhere(sgn[..., :-1] != sgn[..., 1:]):
        th, q, b1 = math.radians(s.theta_deg[i]), s.hw_ratio[j], float(s.b1[b])
        hw = q * s.length * math.sin(th)

        def f(r: float, th=th, b1=b1, hw=hw) -> float:
            nonlocal calls
            calls += 1
            p = Panel.from_theta(b1, s.length - b1, s.c, r, th, s.tpv, s.tpe)
            return reactions(p, hw, s.rho_w, 0.0, s.g, s.M, s.N).base_z

        roots.append(brentq(f, s.r[k], s.r[k + 1], xtol=1e-13 * s.r[-1], rtol=4 * np.finfo(float).eps))
    return roots, calls


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    s = UpliftStudy()
    evaluate_grid(s)  # warm-up (first numpy allocations)
    t_grid, grid = best_of(lambda: evaluate_grid(s), args.repeat)
    t_lines, lines = best_of(lambda: critical_lines(grid=grid), args.repeat)
    t_dense, dense = best_of(lambda: dense_grid(s), max(1, args.repeat // 2))
    t_loop, (loop_roots, calls) = best_of(lambda: loop_lines(s, grid.base_z), max(1, args.repeat // 2))
    ours = [p.r for ln in lines.lines for p in ln.points if p.r is not None]
    diff = max(abs(a - b) for a, b in zip(sorted(ours), sorted(loop_roots), strict=True))
    worst = max(abs(p.residual) / p.load for ln in lines.lines for p in ln.points if p.r is not None)
    grid_agree = float(np.max(np.abs(grid.base_z - dense) / np.maximum(grid.load, 1.0)))
    print(f"machine: {cpu_name()}, {os.cpu_count()} cores, one thread used; Python {platform.python_version()}, "
          f"numpy {np.__version__}, scipy {scipy.__version__}")
    print(f"study: {int(np.prod(s.shape))} cases (θ1* × hw/h* × b1 × r = {s.shape}), M = N = {s.M}; "
          f"{len(ours)} roots on {len(lines.lines)} lines, best of {args.repeat}")
    print(f"grid, one broadcast call:                 {t_grid * 1e3:8.1f} ms  (target < 500 ms)")
    print(f"  peer: dense M×N midpoint grid:          {t_dense * 1e3:8.1f} ms  ratio {t_dense / t_grid:5.1f}×  "
          f"(agree to {grid_agree:.1e} of the load)")
    print(f"lines, vectorised Chandrupatla:           {t_lines * 1e3:8.1f} ms  (target < 2000 ms; "
          f"{lines.iterations} iterations, {lines.evaluations} broadcast evaluations)")
    print(f"  peer: per-geometry brentq loop:         {t_loop * 1e3:8.1f} ms  ratio {t_loop / t_lines:5.1f}×  "
          f"({calls} reactions calls)")
    print(f"whole study (grid + lines):               {(t_grid + t_lines) * 1e3:8.1f} ms")
    print(f"roots: largest |fb·z| / load = {worst:.1e}; largest |r − r_brentq| = {diff:.1e} m")


if __name__ == "__main__":
    main()
