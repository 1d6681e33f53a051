"""A fixed sequence of kernel launches with named arguments, run as one Taichi compute graph.

Each launch of a Taichi kernel from Python costs about 0.2–0.6 ms on the 2-core
machine (the arguments are checked and packed in Python, then the worker
threads are woken), with both cores idle meanwhile: ten launches are several
per cent of an SPH step. A :class:`LaunchPlan` lists the launches once, as
(kernel, argument names), and compiles them into a ``ti.graph`` whose launches
are made from C++; :meth:`LaunchPlan.run` takes the values by name (the
particle buffers swap every sort, so they are bound per run). The same plan
runs launch by launch with ``graph=False``, which the tests compare against
(bitwise). Kernels in a plan take no template arguments (a graph cannot bind
them): their compile-time constants come from closures (see
:func:`hyparshield.fluid.sph.solver.symmetric.colour_pass`). A plan holding a
kernel written for vector types (its attribute ``vector_types`` true) runs
inside :func:`~hyparshield.fluid.sph.solver._ti.vector_types`, so that all its
kernels are compiled with them (a graph compiles its kernels alike).
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import taichi as ti
from taichi.lang._ndarray import Ndarray

from hyparshield.fluid.sph.solver._ti import vector_types


def _graph_arg(name: str, value: Any, fp: Any) -> Any:
    """A symbolic graph argument of the type of ``value`` (an ndarray, an int → i32, a float → fp)."""
    kind = ti.graph.ArgKind
    if isinstance(value, Ndarray):
        n = getattr(value, "n", None)
        dtype = value.dtype if n is None else ti.types.vector(n, value.dtype)
        return ti.graph.Arg(kind.NDARRAY, name, dtype=dtype, ndim=len(value.shape))
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TypeError(f"launch argument {name!r} must be an ndarray, an int or a float, not {type(value).__name__}")
    return ti.graph.Arg(kind.SCALAR, name, dtype=ti.i32 if isinstance(value, int) else fp)


class LaunchPlan:
    """Launches ``steps`` = [(kernel, (argument name, …)), …] in order, as one compute graph or one by one.

    ``sample`` gives a value of every argument name, from which the graph's argument types are taken
    (ints are i32, floats the precision ``fp``); :meth:`run` needs values of the same types.
    """

    def __init__(self, steps: Sequence[tuple[Callable, Sequence[str]]], sample: Mapping[str, Any], fp: Any,
                 graph: bool = True) -> None:
        self.steps = [(k, tuple(names)) for k, names in steps]
        self.vector = any(getattr(k, "vector_types", False) for k, _ in self.steps)
        self.names = sorted({n for _, names in self.steps for n in names})
        missing = [n for n in self.names if n not in sample]
        if missing:
            raise ValueError(f"launch plan: no sample value for {', '.join(missing)}")
        self.graph = None
        if graph:
            args = {n: _graph_arg(n, sample[n], fp) for n in self.names}
            gb = ti.graph.GraphBuilder()
            for kernel, names in self.steps:
                gb.dispatch(kernel, *(args[n] for n in names))
            self.graph = gb.compile()

    def run(self, values: Mapping[str, Any]) -> None:
        """Launch every step with these argument values (by name)."""
        with vector_types() if self.vector else contextlib.nullcontext():
            if self.graph is not None:
                self.graph.run({n: values[n] for n in self.names})
                return
            for kernel, names in self.steps:
                kernel(*(values[n] for n in names))
