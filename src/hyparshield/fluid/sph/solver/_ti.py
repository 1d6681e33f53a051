"""Process-wide Taichi initialisation (``ti.init`` is global: once per process).

:func:`ensure_init` initialises Taichi with the requested backend and
precision the first time and checks later requests against it, raising a
``ValueError`` that says what was asked and what is running. Nothing outside
``hyparshield.fluid.sph`` imports Taichi.
"""

from __future__ import annotations

import contextlib
import io
import os
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from hyparshield.errors import InputError
from hyparshield.fluid.sph.settings import ARCHES, PRECISIONS

os.environ.setdefault("ENABLE_TAICHI_HEADER_PRINT", "0")
os.environ.setdefault("TI_LOG_LEVEL", "error")


@dataclass(frozen=True)
class TiConfig:
    """The running Taichi configuration: resolved ``arch`` ("cpu" | "cuda"), ``precision`` and the CPU
    threads Taichi runs its parallel loops on."""

    arch: str
    precision: str
    requested_arch: str
    cpu_threads: int = 1

    @property
    def np_dtype(self) -> Any:
        """The numpy float dtype matching the precision."""
        import numpy as np

        return np.float32 if self.precision == "f32" else np.float64


_CONFIG: TiConfig | None = None


def cuda_available() -> bool:
    """True when Taichi can see a CUDA device (probed without initialising Taichi for good)."""
    try:  # Taichi offers no public probe that does not initialise it for the process; its core module does
        from taichi._lib import core as _ti_core

        return bool(_ti_core.with_cuda()) and _has_cuda_driver()
    except Exception:  # pragma: no cover - depends on the installation
        return False


def _has_cuda_driver() -> bool:
    import ctypes

    for name in ("libcuda.so", "libcuda.so.1"):
        try:
            lib = ctypes.CDLL(name)
        except OSError:
            continue
        count = ctypes.c_int(0)
        if lib.cuInit(0) == 0 and lib.cuDeviceGetCount(ctypes.byref(count)) == 0:
            return count.value > 0
    return False


def check_arch(arch: str) -> str:
    """Validate an arch name and resolve ``auto`` (CUDA when present, else CPU)."""
    if arch not in ARCHES:
        raise InputError(f"arch = {arch!r} is unknown; allowed: {', '.join(ARCHES)}")
    if arch == "auto":
        return "cuda" if cuda_available() else "cpu"
    if arch == "cuda" and not cuda_available():
        raise InputError("arch = 'cuda' was asked for, but no CUDA device is visible to Taichi; "
                         "use arch = 'cpu' or 'auto'")
    return arch


def ensure_init(arch: str = "auto", precision: str = "f32", threads: int | None = None) -> TiConfig:
    """Initialise Taichi once per process; raise ``InputError`` if a later call asks for another setup.

    ``threads``: CPU threads for the parallel loops (None: every core). It is fixed for the process at the
    first call; a later call with another count keeps the first (the results do not depend on it).
    """
    global _CONFIG
    if precision not in PRECISIONS:
        raise InputError(f"precision = {precision!r} is unknown; allowed: {', '.join(PRECISIONS)}")
    resolved = check_arch(arch)
    if _CONFIG is not None:
        if (resolved, precision) != (_CONFIG.arch, _CONFIG.precision):
            raise InputError(
                f"Taichi already runs with arch = {_CONFIG.arch!r}, precision = {_CONFIG.precision!r} in this "
                f"process; arch = {arch!r}, precision = {precision!r} needs a new process (ti.init is global)")
        return _CONFIG
    import taichi as ti

    fp = ti.f32 if precision == "f32" else ti.f64
    threads = int(threads) if threads is not None else (os.cpu_count() or 1)
    with contextlib.redirect_stdout(io.StringIO()):  # ti.init prints its arch unconditionally
        ti.init(arch=ti.cuda if resolved == "cuda" else ti.cpu, default_fp=fp, default_ip=ti.i32,
                cpu_max_num_threads=threads, log_level=ti.ERROR, offline_cache=True, enable_fallback=False)
    _CONFIG = TiConfig(resolved, precision, arch, threads)
    return _CONFIG


def current() -> TiConfig | None:
    """The running configuration, or ``None`` before :func:`ensure_init`."""
    return _CONFIG


@contextlib.contextmanager
def vector_types() -> Iterator[None]:
    """Kernels compiled inside this block keep Taichi's vectors as LLVM vector types, on the CPU (issue 37).

    Taichi optimises a CPU kernel for the host CPU by its name, and LLVM 15 names the AMD Zen 5 "generic": its
    loop vectoriser then plans 4 float32 lanes, a quarter of the AVX-512 the code generator itself is given.
    Arithmetic written on Taichi vectors and compiled with ``real_matrix_scalarize`` off reaches the code
    generator as vector types, which it lowers to the widest registers the CPU has
    (``benchmarks/bench_ti_vector.py``). Taichi reads the setting when it compiles a kernel (a compute graph:
    each of its kernels, at its first run), so the block sets it in the running configuration and restores it
    after. The kernels' results do not depend on it, only their speed. On CUDA, and before :func:`ensure_init`,
    the block changes nothing.

    Taichi 1.7.4 in this mode (measured; the kernels run in it avoid these): ``-v``, ``abs(v)`` and ``a -= v`` of
    a float vector are compiled as integer operations (an LLVM assertion ends the process), ``ti.bit_cast`` of
    an element of a vector is refused, an ndarray of 3-vectors is addressed with the stride of 4-vectors, an
    explicit ``ti.cast`` of a vector fails an LLVM assertion (a product with a float converts), and so does a
    whole vector stored into an ndarray of vectors (element by element works).
    """
    from taichi.lang import impl

    cfg = impl.current_cfg() if _CONFIG is not None and _CONFIG.arch == "cpu" else None
    if cfg is None or not hasattr(cfg, "real_matrix_scalarize"):
        yield  # CUDA, no Taichi yet, or a Taichi without the setting: its default (the same results)
        return
    old = cfg.real_matrix_scalarize
    cfg.real_matrix_scalarize = False
    try:
        yield
    finally:
        cfg.real_matrix_scalarize = old
