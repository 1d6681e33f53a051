"""Moment–curvature timing: hyparshield.structure.section's stepping vs concreteproperties' own driver, and the
design command.

Same section, same materials, same library integration in both routes; only the
curvature stepping differs. Prints the times, the peak moments and the ratio, then
times ``hyparshield design examples/proof_of_concept.toml`` (6 cells, 10 layers,
column spring) end to end. Run: ``.venv/bin/python benchmarks/bench_section.py``.
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from hyparshield.structure.section import ColumnSection, StripSection, moment_curvature
from hyparshield.structure.section.analysis import _build

ROOT = Path(__file__).resolve().parents[1]
CLI = str(Path(sys.executable).parent / "hyparshield")


def peer(section, axial: float) -> tuple[float, float, int]:
    """concreteproperties' moment_curvature_analysis (its default stepping) on the same built section."""
    sec, _, _ = _build(section)
    t = time.perf_counter()
    mk = sec.moment_curvature_analysis(n=axial, progress_bar=False)
    return time.perf_counter() - t, max(mk.m_xy) * 1e-3, len(mk.kappa)  # s, N·m, points


def main() -> None:
    print(f"python {platform.python_version()}, {os.cpu_count()} CPUs")
    rows = []
    for name, section, axial in [("column, N = 930 kN", ColumnSection(), 930e3),
                                 ("panel strip, N = 0", StripSection(thickness=0.1047), 0.0)]:
        ours = min((moment_curvature(section, axial) for _ in range(3)), key=lambda r: r.runtime_s)
        t_peer, m_peer, n_peer = peer(section, axial)
        rows.append((name, ours.runtime_s, ours.peak_moment, len(ours.kappa), ours.solves, t_peer, m_peer, n_peer))
    print(f"{'section':<22}{'ours s':>8}{'peak kN·m':>11}{'pts':>5}{'solves':>8}{'peer s':>9}{'peak kN·m':>11}"
          f"{'pts':>5}{'ratio':>7}")
    for name, t, m, n, s, tp, mp, npts in rows:
        print(f"{name:<22}{t:>8.2f}{m / 1e3:>11.2f}{n:>5}{s:>8}{tp:>9.2f}{mp / 1e3:>11.2f}{npts:>5}{tp / t:>7.1f}")
    with tempfile.TemporaryDirectory() as d:
        t = time.perf_counter()
        subprocess.run([CLI, "design", str(ROOT / "examples/proof_of_concept.toml"),
                        "--out", d, "--quiet", "--waves", "2,10"], check=True, capture_output=True)
        t_full = time.perf_counter() - t
        t = time.perf_counter()
        subprocess.run([CLI, "design", str(ROOT / "examples/proof_of_concept.toml"),
                        "--out", d, "--quiet"], check=True, capture_output=True)
        t_plain = time.perf_counter() - t
    print(f"hyparshield design proof_of_concept.toml: {t_plain:.1f} s; with --waves 2,10: {t_full:.1f} s")


if __name__ == "__main__":
    main()
