"""The OpenSees adapter: the only module of hyparshield that calls OpenSeesPy.

:func:`solve` takes a plain :class:`BrickModel` (numpy arrays, SI units),
builds the OpenSees model (``basic``, 3 DOF per node, SSPbrick elements,
ElasticIsotropic material, nodal loads, fixities, zeroLength springs), runs a
linear static analysis, reads displacements, reactions, spring forces and
element stresses, and always ``wipe()``s the model in ``finally``. OpenSees'
own messages go to a temporary log file whose tail is attached to the
:class:`AnalysisError` when the analysis fails.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

#: linear-equation solvers of OpenSees that suit this symmetric, sparse system
SYSTEMS = ("BandSPD", "UmfPack", "SparseSYM", "BandGeneral", "ProfileSPD", "SuperLU")
#: DOF numberers; "Plain" keeps the mesh's own banded order (k fastest, then i, then j)
NUMBERERS = ("Plain", "RCM", "AMD")


class AnalysisError(RuntimeError):
    """OpenSees failed to build or solve the model."""


@dataclass(frozen=True)
class BrickModel:
    """A linear-elastic brick model, ready for OpenSees (SI units).

    ``nodes`` (N, 3) m; ``bricks`` (E, 8) 0-based node indices in hexahedron
    order; ``fixity`` (N, 3) bool; ``loads`` (N, 3) N; ``springs`` rows of
    (node, dof 0|1|2, k in N/m) grounded at the node's position; ``E`` (Pa),
    ``nu``, ``rho`` (kg/m³, carried for completeness: the analysis is static).
    """

    nodes: np.ndarray
    bricks: np.ndarray
    fixity: np.ndarray
    loads: np.ndarray
    E: float
    nu: float
    rho: float = 0.0
    springs: tuple[tuple[int, int, float], ...] = field(default_factory=tuple)
    brick_modulus: np.ndarray | None = None  # (E,) Pa, per-brick modulus overriding E (e.g. a stiff column head)


@dataclass(frozen=True)
class Solution:
    """What OpenSees returned (SI units)."""

    displacement: np.ndarray  # (N, 3) m
    reaction: np.ndarray  # (N, 3) N, force of the supports on the structure
    spring_force: np.ndarray  # (S,) N, force each spring exerts on its node (along its dof)
    stress: np.ndarray  # (E, 6) Pa: σxx, σyy, σzz, σxy, σyz, σxz at the single integration point
    build_s: float
    solve_s: float


def _log_tail(path: str, n: int = 600) -> str:
    with contextlib.suppress(OSError), open(path, encoding="utf-8", errors="replace") as fh:
        return fh.read()[-n:].strip()
    return ""


@contextlib.contextmanager
def opensees_session(what: str = "") -> Iterator[tuple[Any, str]]:
    """An OpenSees session: a clean model whose messages go to a temporary log; yields (ops, log path).

    Any OpenSees exception becomes an :class:`AnalysisError` (chained) with the
    log's tail; the model is ``wipe()``d and the log removed in every case.
    ``what`` names the model in the messages (e.g. " on the shell model").
    """
    import openseespy.opensees as ops

    fd, log = tempfile.mkstemp(prefix="hyparshield-opensees-", suffix=".log")
    os.close(fd)
    try:
        ops.wipe()
        ops.logFile(log, "-noEcho")
        yield ops, log
    except AnalysisError:
        raise
    except Exception as exc:  # openseespy raises its own OpenSeesError (a plain Exception)
        raise AnalysisError(f"OpenSees failed{what}: {exc}; {_log_tail(log)}") from exc
    finally:
        ops.wipe()
        with contextlib.suppress(Exception):
            ops.logFile(os.devnull, "-noEcho")
        with contextlib.suppress(OSError):
            os.unlink(log)


def analyse_static(ops: Any, log: str, system: str, numberer: str, constraints: str, what: str = "") -> None:
    """One linear static step with the given solver, numberer and constraints handler; AnalysisError if it fails."""
    ops.system(system)
    ops.numberer(numberer)
    ops.constraints(constraints)
    ops.integrator("LoadControl", 1.0)
    ops.algorithm("Linear")
    ops.analysis("Static")
    if ops.analyze(1) != 0:
        raise AnalysisError(f"OpenSees static analysis{what} failed: {_log_tail(log) or 'no message'}")
    ops.reactions()


def _build(ops, model: BrickModel) -> None:
    ops.model("basic", "-ndm", 3, "-ndf", 3)
    for tag, (x, y, z) in enumerate(model.nodes.tolist(), start=1):
        ops.node(tag, x, y, z)
    moduli = np.full(len(model.bricks), float(model.E)) if model.brick_modulus is None \
        else np.asarray(model.brick_modulus, float)
    values, mat = np.unique(moduli, return_inverse=True)
    for m, e in enumerate(values.tolist(), start=1):
        ops.nDMaterial("ElasticIsotropic", m, e, float(model.nu), float(model.rho))
    for tag, (conn, m) in enumerate(zip((model.bricks + 1).tolist(), (mat + 1).tolist(), strict=True), start=1):
        ops.element("SSPbrick", tag, *conn, m)
    for idx in np.flatnonzero(model.fixity.any(axis=1)):
        ops.fix(int(idx) + 1, *(int(v) for v in model.fixity[idx]))
    n_nodes, n_el = len(model.nodes), len(model.bricks)
    for s, (node, dof, k) in enumerate(model.springs):
        ground = n_nodes + 1 + s
        ops.node(ground, *model.nodes[node].tolist())
        ops.fix(ground, 1, 1, 1)
        ops.uniaxialMaterial("Elastic", 100 + s, float(k))
        ops.element("zeroLength", n_el + 1 + s, ground, int(node) + 1, "-mat", 100 + s, "-dir", int(dof) + 1)
    ops.timeSeries("Linear", 1)
    ops.pattern("Plain", 1, 1)
    for idx in np.flatnonzero(np.any(model.loads != 0.0, axis=1)):
        ops.load(int(idx) + 1, *(float(v) for v in model.loads[idx]))


def solve(model: BrickModel, system: str = "BandSPD", numberer: str = "Plain", stresses: bool = True) -> Solution:
    """Build and solve ``model`` (linear static) in OpenSees; return displacements, reactions, stresses.

    ``system`` picks OpenSees' linear solver (one of :data:`SYSTEMS`), ``numberer``
    the DOF ordering (:data:`NUMBERERS`). The default, a banded Cholesky solver
    on the mesh's own node order, was the fastest measured here (see
    benchmarks/RESULTS.md, "FEM"). Raises :class:`AnalysisError` (chained) when
    OpenSees fails.
    """
    if system not in SYSTEMS:
        raise ValueError(f"system = {system!r}: allowed values are {', '.join(SYSTEMS)}")
    if numberer not in NUMBERERS:
        raise ValueError(f"numberer = {numberer!r}: allowed values are {', '.join(NUMBERERS)}")
    with opensees_session() as (ops, log):
        t0 = time.perf_counter()
        _build(ops, model)
        t1 = time.perf_counter()
        analyse_static(ops, log, system, numberer, "Plain")
        n, s0 = len(model.nodes), len(model.nodes) + 1
        disp = np.array([ops.nodeDisp(t) for t in range(1, n + 1)], float).reshape(n, 3)
        reac = np.array([ops.nodeReaction(t) for t in range(1, n + 1)], float).reshape(n, 3)
        # the spring is a two-force member: the reaction at its ground node is the force it puts on the panel
        spring = np.array([ops.nodeReaction(s0 + s)[dof] for s, (_, dof, _) in enumerate(model.springs)], float)
        if stresses:
            stress = np.array([ops.eleResponse(t, "stress") for t in range(1, len(model.bricks) + 1)], float)
        else:
            stress = np.zeros((len(model.bricks), 6))
        t2 = time.perf_counter()
        if not (np.all(np.isfinite(disp)) and np.all(np.isfinite(stress))):
            raise AnalysisError("OpenSees returned non-finite displacements or stresses (singular model?)")
        return Solution(disp, reac, spring, stress.reshape(-1, 6), t1 - t0, t2 - t1)
